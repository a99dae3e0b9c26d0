#!/usr/bin/env bash
# H100, 2026-12-15 (21:00 UTC): where deferred's lighting at 1M went from 3b1970a's 2.93 ms to
# 3.53-3.58 (the 20:55 run: not the 80-byte GpuLightParams, whose probe lit 1.5% faster only).
# The 11:00 run had 68ba23e at 3.12; the 15:34 run 437a953 at 3.79 (3.57 without the subgroup
# skip, which GPUs have had off since b711811). One process per case and binary, 1920x1080,
# courtyard, lights moving, 20 frames:
#  1. deferred 1M: 3b1970a, main (ad65d34: 07a17ad plus host work) and probes on 30b848b:
#     unilight-rowpix: the tile's pixels in rows again; unilight-hoist: rowpix with the covered
#     test outside the light loop and the subgroup box only where the skip is on;
#     unilight-oldbody: hoist whose loop for point lights of the article's falloff and Lambert
#     shading is 3b1970a's body written out over the staged arrays (a probe).
#     unilight-dsq: oldbody testing the squared distance against the squared range (no square
#     root for a light out of range; a probe).
#     unilight-nobranch: oldbody evaluating every staged light and selecting its term (no branch).
#     (probes, not builds to keep), each twice.
#  2. visibility-compute 1M, main and the probes; whether their deferred images are main's (md5
#     at 100k); deferred 1M at 68ba23e and 437a953 (between them d73a778's subgroup skip, off on
#     GPUs since b711811, and 6f3d20b's tile pixels in 8x4 blocks).
#  3. unilight-chunk (30b848b with 6b44aa2's cull_lists.comp applied again: fine culling reads a
#     coarse tile's segments as one list; reverted after lavapipe, never run on a GPU; a probe)
#     beside main: visibility-compute at 100k and 1M.
#  4. Issue 9's "nothing slower": the other techniques and counts, 3b1970a beside main.
#  5. What the driver compiled for deferred at 68ba23e, main and oldbody (registers, shared memory)
#     before part 4. Most wanted first: a short lease keeps what ran.
# Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in 3b1970a ad65d34 rowpix hoist oldbody dsq nobranch 3b1970a ad65d34 rowpix hoist oldbody dsq nobranch; do
  render unilight-$b deferred 1000000 1.16
done
for n in 1000000 100000; do
  for b in ad65d34 chunk ad65d34 chunk; do render unilight-$b visibility-compute $n 1.16; done
done
for b in ad65d34 rowpix hoist oldbody dsq nobranch chunk; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img-$b.png >/dev/null 2>&1; md5sum /tmp/img-$b.png
done
for b in ad65d34 rowpix hoist oldbody dsq nobranch; do render unilight-$b visibility-compute 1000000 1.16; done
for b in 68ba23e 437a953; do render unilight-$b deferred 1000000 1.16; done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
for b in ad65d34 oldbody 68ba23e; do
  echo "== $b"; BIN=unilight-$b TECHNIQUES=deferred LIGHTS=1000000 bash bench/h100-pipeline-stats.sh 2>&1 | grep -i "deferred_lighting" | head -4
done 2>&1 | tee "$OUT/stats.txt"
for c in "tiled 1000 1.16" "tiled 100000 1.16" "clustered 10000 1.16" "clustered 100000 1.16" \
         "visibility 100000 1.16" "visibility 1000000 1.16" "deferred 100000 1.16" "visibility-compute 1000 1.16" \
         "visibility-compute 10000 1.16" "visibility-compute 1000 5.37" "visibility-compute 1000000 0.54" "unified 1000 1.16"; do
  for b in 3b1970a ad65d34; do render unilight-$b $c; done
done 2>&1 | tee "$OUT/others.txt"
