#!/usr/bin/env bash
# One H100 run (2026-12-15, afternoon): the landed 3b1970a, d600743 (global scratch, fixed K) and the
# newest binary (scratch grown to the longest list), one bench process per technique and binary,
# 1920x1080, courtyard, radius 1.16 m, lights moving, 20 frames after 3 of warm-up; the coverage
# sweep of visibility-compute; the newest's cull steps at 100k and 1M; then the GPU test suite.
# Carry .gl, .devpkg and build-device (tests/device/run-gpu-suite.sh pack build).
#   BINS="unilight-3b1970a unilight-d600743 unilight-<new>" bench/h100-2026-12-15e.sh
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
bins=${BINS:?set BINS}; new=${bins##* }
run() { # binary technique counts mode
  printf "%s %s %s " $1 $2 $4
  timeout 90 .devpkg/$1 bench --modes $4 --techniques $2 --light-counts $3 --sizes 1920x1080 --frames 20 \
    --warmup 3 --out-dir "/tmp/bench/$2-$1-$4" 2>&1 | grep -E "^(fixed|coverage) |rror" | tr -s ' ' | tr '\n' '|'; echo
}
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in $bins; do
  run $b visibility-compute 1000,100000,1000000 fixed
  run $b deferred 100000,1000000 fixed
  run $b visibility-compute 1000,1000000 coverage
done
for n in 100000 1000000; do
  echo "== render --verbose $new visibility-compute $n"
  timeout 60 .devpkg/$new render --technique visibility-compute --lights $n --radius 1.16 --size 1920x1080 \
    --frames 20 --verbose --out /tmp/v.png 2>&1 | grep -E "frame|passes|steps|list"
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
mkdir -p "$OUT/suite"
OUT="$OUT/suite" tests/device/run-gpu-suite.sh run > /dev/null 2>&1
grep -E "exit|FAILED|RESULT|subgroup" "$OUT/suite/summary.txt" | tee -a "$OUT/summary.txt"
