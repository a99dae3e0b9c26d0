#!/usr/bin/env bash
# H100 run of 2026-12-15 (second): the landed binary 3b1970a, main before the packed lists (a287c00)
# and main with them (last of BINS), each technique in its own bench process, all binaries in the
# same run; fixed radius 1.16 m, 1920x1080, courtyard, lights moving, 30 frames after 3 of warm-up;
# then constant coverage, the steps of the newest binary, and the GPU test suite if time is left.
# Carry .gl, .devpkg and build-device; results land in $OUT.
#   BINS="unilight-3b1970a unilight-a287c00 unilight-<new>" bench/h100-2026-12-15c.sh
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader | tee $OUT/summary.txt
bins=${BINS:?set BINS}; new=${bins##* }
bench() { # technique counts [mode]
  for b in $bins; do
    printf "%s %s " $b $1
    timeout 90 .devpkg/$b bench --modes ${3:-fixed} --techniques $1 --light-counts $2 --sizes 1920x1080 \
      --frames 30 --warmup 3 --out-dir "$OUT/${3:-fixed}-$1-$b" 2>&1 | grep -E "^(fixed|coverage) |rror" | tr -s ' ' | tr '\n' '|'; echo
  done
}
{
bench visibility-compute 1000,10000,100000,1000000
bench deferred 1000,10000,100000,1000000
bench clustered 1000,10000,100000,1000000
bench tiled 1000,10000,100000
bench visibility 1000,100000,1000000
bench visibility-compute 1000,1000000 coverage
bench deferred 1000,1000000 coverage
} | tee -a $OUT/summary.txt
for t in visibility-compute deferred clustered; do for n in 100000 1000000; do
  echo "== render --verbose $new $t $n"
  timeout 60 .devpkg/$new render --technique $t --lights $n --radius 1.16 --size 1920x1080 --frames 30 \
    --verbose --out /tmp/v.png 2>&1 | grep -vE "^(device|scene):"
done; done | tee $OUT/steps.txt
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader | tee -a $OUT/summary.txt
[ -f build-device/suite.tar.gz ] && timeout 200 tests/device/run-gpu-suite.sh run
