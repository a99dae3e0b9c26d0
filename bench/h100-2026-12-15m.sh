#!/usr/bin/env bash
# H100, 2026-12-15 (ready 19:00 UTC), one process per case and binary, 1920x1080, courtyard,
# lights moving, 20 frames:
#  1. b65802e beside a1d0925 (visibility-compute's setup: big pieces' block entries written by the
#     workgroup, 6e14627, and the visibility buffer cleared by setup's extra workgroups, no fill)
#     and 8633960 (coarse lists hold the lights' view spheres; fine culling reads them in order):
#     visibility-compute at 100k twice in turn, 1M and 1k of constant coverage (r 5.37);
#     deferred at 1M, tiled and clustered at 10k.
#  2. deferred at 1M along main's first parent 3b1970a..b65802e: where its lighting pass went from
#     2.933 ms (3b1970a) to 3.56.
#     6b44aa2 (fine culling reads its coarse tile's segments as one list; reverted in e0958c7
#     after lavapipe) is the one build off main's line: its cull.lists against 7064b71's.
#     unilight-noparams: 8633960 whose lights' colour and attenuation are constants, not read
#     from the 80-byte GpuLightParams (an image probe, not a build to keep): what reading them
#     costs deferred's and visibility-compute's lighting at 1M (3b1970a's params were 32 bytes).
#  3. What the driver compiled for deferred and visibility-compute at b65802e (registers, spills).
# Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for round in 1 2; do
  for b in b65802e a1d0925 8633960; do render unilight-$b visibility-compute 100000 1.16; done
done
for c in "visibility-compute 1000000 1.16" "visibility-compute 1000 5.37" "deferred 1000000 1.16" \
         "tiled 10000 1.16" "clustered 10000 1.16"; do
  for b in b65802e a1d0925 8633960; do render unilight-$b $c; done
done
} 2>&1 | tee "$OUT/summary.txt"
{
for c in "deferred 1000000 1.16" "visibility-compute 1000000 1.16"; do
  for b in 8633960 noparams 8633960 noparams; do render unilight-$b $c; done
done
for b in 3b1970a 2ef26f2 fbd60f6 bd83825 d600743 68ba23e 7064b71 d73a778 6f3d20b 437a953 b65802e; do
  render unilight-$b deferred 1000000 1.16
done
for b in 7064b71 6b44aa2 7064b71 6b44aa2; do render unilight-$b visibility-compute 100000 1.16; done
} 2>&1 | tee "$OUT/deferred.txt"
BIN=unilight-b65802e TECHNIQUES="deferred visibility-compute" LIGHTS=1000000 bash bench/h100-pipeline-stats.sh 2>&1 | tee "$OUT/stats.txt"
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
