#!/usr/bin/env bash
# The second follow-up (2026-12-15, 16:00 UTC), one process per case and binary, 1920x1080,
# courtyard, lights moving, 20 frames:
#  1. unified at 1,000 lights inside the span bench/h100-2026-12-15h.sh found (6c22ad3 60 ms,
#     a287c00 252 ms): main's first-parent 6c22ad3, 2ef26f2 (lights animated on the GPU), 9691ae3,
#     fbd60f6 (the merge of spot and directional lights), a287c00.
#  2. b711811 (the subgroup skip off on GPUs) beside the build without the skip (unilight-noskip,
#     bench/h100-2026-12-15h.sh) and 437a953 (the skip on).
#  3. What keeps unified at 1k 43% slower than 3b1970a after the light-kinds pipelines: b711811
#     beside two uncommitted builds of it, unilight-nodiscard (surface_fragment.glsl without the
#     alphaMode MASK discard, so the fragment stage may test and write depth early) and
#     unilight-oldloop (unified.frag's loop body as 3b1970a's: Lambert point lights, position,
#     colour and attenuation read inline). Both give b711811's courtyard image to the byte.
# Carry .gl and .devpkg (stripped Release builds of those commits).
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in 6c22ad3 2ef26f2 9691ae3 fbd60f6 a287c00; do render unilight-$b unified 1000 1.16; done
for c in "deferred 1000000 1.16" "visibility-compute 1000000 1.16" "visibility-compute 100000 1.16" \
         "visibility-compute 1000 5.37"; do
  for b in unilight-437a953 unilight-noskip unilight-b711811; do render $b $c; done
done
for b in b711811 nodiscard oldloop b711811; do render unilight-$b unified 1000 1.16; done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
