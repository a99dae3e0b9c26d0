#!/usr/bin/env bash
# H100, 2026-12-15 (21:00 UTC): where deferred's lighting at 1M went from 3b1970a's 2.93 ms to
# 3.53-3.58 (the 20:55 run: not the 80-byte GpuLightParams, whose probe lit 1.5% faster only).
# The 11:00 run had 68ba23e at 3.12; the 15:34 run 437a953 at 3.79 (3.57 without the subgroup
# skip, which GPUs have had off since b711811). One process per case and binary, 1920x1080,
# courtyard, lights moving, 20 frames:
#  1. deferred 1M along main 68ba23e..437a953 (7064b71, d73a778: the skip, 6f3d20b: the tile's
#     pixels in 8x4 blocks), main (07a17ad), and unilight-rowpix: 30b848b with the tile's pixels
#     in rows again (a probe, not a build to keep); then 3b1970a, main and rowpix again.
#  2. visibility-compute 1M, main and rowpix.
#  3. 6b44aa2 (fine culling reads a coarse tile's segments as one list; reverted after lavapipe)
#     beside its parent 7064b71: visibility-compute at 100k and 1M.
#  4. What the driver compiled for deferred at 68ba23e and main (registers, shared memory).
# Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in 3b1970a 68ba23e 7064b71 d73a778 6f3d20b 437a953 07a17ad rowpix 3b1970a 07a17ad rowpix; do
  render unilight-$b deferred 1000000 1.16
done
for b in 07a17ad rowpix 07a17ad rowpix; do render unilight-$b visibility-compute 1000000 1.16; done
for n in 100000 1000000; do
  for b in 7064b71 6b44aa2 7064b71 6b44aa2; do render unilight-$b visibility-compute $n 1.16; done
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
for b in 68ba23e 07a17ad rowpix; do
  echo "== $b"; BIN=unilight-$b TECHNIQUES=deferred LIGHTS=1000000 bash bench/h100-pipeline-stats.sh 2>&1 | grep -i "deferred_lighting\|tile_depth\|cull_lists" | head -12
done 2>&1 | tee "$OUT/stats.txt"
