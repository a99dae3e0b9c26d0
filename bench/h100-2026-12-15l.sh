#!/usr/bin/env bash
# The short form of bench/h100-2026-12-15k.sh for a lease with little device time left
# (2026-12-15, 17:45 UTC): visibility-compute at 100k (issue 13's 1.0 ms) and deferred at 1M,
# b711811 beside b65802e; unified at 1k, b711811 beside b65802e and its three probe builds; then
# EngineLifetime. One process per case and binary, 1920x1080, courtyard, lights moving, 20 frames.
# Carry .gl, .devpkg and build-lite.
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in b711811 b65802e b711811 b65802e; do render unilight-$b visibility-compute 100000 1.16; done
for b in b711811 b65802e alphamask nodiscard oldloop; do render unilight-$b unified 1000 1.16; done
for b in b711811 b65802e; do render unilight-$b deferred 1000000 1.16; done
} 2>&1 | tee "$OUT/summary.txt"
mkdir -p "$OUT/suite"
OUT="$OUT/suite" GTEST_FILTER='*EngineLifetime*' tests/device/run-gpu-suite.sh run build-lite
