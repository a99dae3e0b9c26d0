#!/usr/bin/env bash
# The H100 follow-up of 2026-12-15 (ready 17:15 UTC), one process per case and binary, 1920x1080,
# courtyard, lights moving, 20 frames; in the order 2, 3, 1 (what the docs need first):
#  1. unified at 1,000 lights inside the span bench/h100-2026-12-15h.sh found (6c22ad3 60 ms,
#     a287c00 252 ms): main's first-parent 6c22ad3, 2ef26f2 (lights animated on the GPU), 9691ae3,
#     fbd60f6 (the merge of spot and directional lights), a287c00; then b711811 beside three
#     builds of it: unilight-nodiscard (surface_fragment.glsl without alphaMode MASK's discard),
#     unilight-oldloop (unified.frag's loop body as 3b1970a's), unilight-alphamask (the discard
#     compiled out where the scene has no MASK material, as d2b7414 has it), and b65802e.
#  2. b65802e beside b711811 at the counts docs/benchmarks.md quotes. b65802e holds d2b7414 (a
#     draw's material in its push constants; the MASK discard and the unused texture slots compiled
#     out; unified's unrolled loop, CPU-only), d0607cb (the compute raster's MASK test compiled
#     out) and b65802e (visibility's shading pass skips the unused texture slots).
#  3. The GPU suite's test_library_api (EngineLifetime: keepDriversLoaded, 3e1b79c) from build-lite
#     (test_library_api and the CLI of f20aed0, packed by tests/device/run-gpu-suite.sh pack).
# Carry .gl, .devpkg and build-lite.
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for c in "visibility-compute 100000 1.16" "visibility-compute 1000000 1.16" "deferred 1000000 1.16" \
         "visibility-compute 1000 5.37" "deferred 1000 1.16" "tiled 10000 1.16" "visibility 10000 1.16"; do
  for b in b711811 b65802e; do render unilight-$b $c; done
done
} 2>&1 | tee "$OUT/summary.txt"
mkdir -p "$OUT/suite"
OUT="$OUT/suite" GTEST_FILTER='*EngineLifetime*' tests/device/run-gpu-suite.sh run build-lite
{
for b in b65802e b711811 alphamask nodiscard oldloop 6c22ad3 2ef26f2 9691ae3 fbd60f6 a287c00; do
  render unilight-$b unified 1000 1.16
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/unified.txt"
