#!/usr/bin/env bash
# H100 baseline of the landed main (binary 3b1970a) on 2026-12-14, before the library redesign and the
# performance work: one bench process per technique and mode, 30 frames after 3 of warm-up (fixed radius 1.16 m at 1k..1M; constant
# coverage for the two fastest), then render --verbose steps of visibility-compute at 100k and 1M.
# Run through the device tool with .gl and .devpkg carried; results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
U=.devpkg/${UNILIGHT_BIN:-unilight-3b1970a}
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader
mkdir -p /tmp/h
for t in visibility-compute deferred visibility tiled clustered; do
  counts=1000,10000,100000,1000000
  [ $t = clustered ] && counts=1000,10000,100000
  timeout 90 $U bench --modes fixed --techniques $t --light-counts $counts --sizes 1920x1080 \
    --frames 30 --warmup 3 --out-dir "$OUT/fixed-$t" 2>&1 | grep -E "^fixed " | tee -a $OUT/summary.txt
done
timeout 60 $U bench --modes fixed --techniques unified --light-counts 1000,10000 --sizes 1920x1080 \
  --frames 10 --warmup 2 --out-dir "$OUT/fixed-unified" 2>&1 | grep -E "^fixed " | tee -a $OUT/summary.txt
for t in visibility-compute deferred; do
  timeout 90 $U bench --modes coverage --techniques $t --light-counts 1000,10000,100000,1000000 --sizes 1920x1080 \
    --frames 30 --warmup 3 --out-dir "$OUT/coverage-$t" 2>&1 | grep -E "^coverage " | tee -a $OUT/summary.txt
done
for n in 100000 1000000; do
  $U render --technique visibility-compute --lights $n --radius 1.16 --size 1920x1080 --frames 50 --verbose \
    --out /tmp/h/v.png 2>&1 | grep -vE "^(device|scene):" | tee -a $OUT/steps.txt
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader
