#!/usr/bin/env bash
# The short form of bench/h100-2026-12-15m.sh for a lease with about 6 minutes of device time left
# (2026-12-15, 19:45 UTC), most wanted first. One process per case and binary, 1920x1080,
# courtyard, lights moving, 20 frames:
#  1. visibility-compute at 100k and 1M: b65802e, a1d0925 (setup: big pieces' block entries written
#     by the workgroup, the visibility buffer cleared in setup on GPUs) and 8633960 (coarse lists
#     hold the lights' view spheres), and main at 07a17ad (6e14627's block entries without the clearing
#     groups or the spheres: what main has of the three).
#  2. deferred at 1M: 8633960 beside unilight-noparams (its lights' colour and attenuation constants,
#     not read from the 80-byte GpuLightParams: a probe, not a build to keep).
#  3. deferred at 1M along main: 3b1970a, fbd60f6 (merge of spot and directional lights), bd83825.
# Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in b65802e a1d0925 8633960 07a17ad b65802e 8633960 07a17ad; do render unilight-$b visibility-compute 100000 1.16; done
for b in b65802e a1d0925 8633960 07a17ad; do render unilight-$b visibility-compute 1000000 1.16; done
for b in 8633960 noparams 8633960 noparams; do render unilight-$b deferred 1000000 1.16; done
for b in 3b1970a fbd60f6 bd83825; do render unilight-$b deferred 1000000 1.16; done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
