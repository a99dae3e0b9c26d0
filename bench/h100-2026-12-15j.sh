#!/usr/bin/env bash
# The third follow-up (2026-12-15, 16:50 UTC): bench/h100-2026-12-15i.sh, then the forward and
# G-buffer fragment shaders without alphaMode MASK's discard where the scene has no MASK material
# (UL_SPEC_ALPHA_MASK, unilight-alphamask) beside b711811, interleaved, then the GPU suite's
# EngineLifetime (keepDriversLoaded, 3e1b79c) from build-lite (test_library_api and the CLI only,
# packed by tests/device/run-gpu-suite.sh pack from a build of f20aed0).
# Carry .gl, .devpkg and build-lite.
set -u
bash bench/h100-2026-12-15i.sh
. bench/h100-lib.sh  # the loader, render and bench
{
for b in b711811 alphamask b711811 alphamask; do render unilight-$b unified 1000 1.16; done
for b in b711811 alphamask; do
  render unilight-$b deferred 1000000 1.16
  render unilight-$b deferred 1000 1.16
  render unilight-$b tiled 10000 1.16
done
} 2>&1 | tee "$OUT/alphamask.txt"
mkdir -p "$OUT/suite"
OUT="$OUT/suite" tests/device/run-gpu-suite.sh run build-lite
