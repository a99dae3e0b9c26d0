#!/usr/bin/env bash
# H100, 2026-12-25: main 9d8ce79 (fine culling at 4 lights a lane on GPUs; the tile loop's covered
# test hoisted, rows of pixels; the squared-distance range cut-off) beside 3b1970a (issue 13's
# figures) and e871cae (before this day's changes). One process per case and binary, 1920x1080,
# courtyard, lights moving, 20 frames (bench/h100-lib.sh's render):
#  1. visibility-compute and deferred at 100k and 1M, the three binaries interleaved, twice;
#  2. issue 9's "nothing slower": the cases where ee8c861 was slower than 3b1970a in the 09:02 run
#     (and visibility-compute at 1k), 3b1970a beside 9d8ce79;
#  3. the deferred image at 100k: md5 of 9d8ce79's against e871cae's (the range cut-off moved from
#     d < range to d^2 < range^2, which can flip a light at the edge of its range).
# Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh
N=9d8ce79
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for r in 1 2; do
  for c in "visibility-compute 1000000" "visibility-compute 100000" "deferred 1000000" "deferred 100000"; do
    for b in 3b1970a $N e871cae; do render unilight-$b $c 1.16; done
  done
done
} 2>&1 | tee "$OUT/summary.txt"
for c in "tiled 100000 1.16" "clustered 100000 1.16" "visibility 1000000 1.16" "visibility-compute 1000000 0.54" \
         "deferred 1000000 0.54" "visibility-compute 1000 1.16"; do
  for b in 3b1970a $N; do render unilight-$b $c; done
done 2>&1 | tee "$OUT/others.txt"
for b in e871cae $N; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img-$b.png >/dev/null 2>&1; echo "$b $(md5sum < /tmp/img-$b.png)"
done 2>&1 | tee "$OUT/md5.txt"
.devpkg/unilight-$N compare /tmp/img-e871cae.png /tmp/img-$N.png --tolerance 0 2>&1 | tail -2 | tee -a "$OUT/md5.txt"
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader | tee -a "$OUT/md5.txt"
