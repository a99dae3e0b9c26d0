#!/usr/bin/env bash
# The one H100 run left on 2026-12-15 (little device time): the landed binary against main after
# the fixes, one bench process per technique and binary, 1920x1080, courtyard, radius 1.16 m,
# lights moving, 20 frames after 3 of warm-up; constant coverage of visibility-compute; the cull
# steps of the newest. Carry .gl and .devpkg. Lines land in $OUT/summary.txt.
#   BINS="unilight-3b1970a unilight-<new>" bench/h100-final-2026-12-15.sh
# VERBOSE_BINS (default: the last of BINS): the binaries whose cull steps are printed.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
bins=${BINS:?set BINS}; new=${bins##* }
run() { # binary technique counts [mode]
  printf "%s %s " $1 $2
  timeout 60 .devpkg/$1 bench --modes ${4:-fixed} --techniques $2 --light-counts $3 --sizes 1920x1080 --frames 20 \
    --warmup 3 --out-dir "/tmp/bench/$2-$1-${4:-fixed}" 2>&1 | grep -E "^(fixed|coverage) |rror" | tr -s ' ' | tr '\n' '|'; echo
}
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in $bins; do
  run $b visibility-compute 1000,10000,100000,1000000
  run $b deferred 1000,100000,1000000
  run $b visibility 100000,1000000
  run $b tiled 1000,10000
  run $b clustered 10000,100000
done
for b in $bins; do run $b visibility-compute 1000,1000000 coverage; done
for v in ${VERBOSE_BINS:-$new}; do for n in 100000 1000000; do
  echo "== render --verbose $v visibility-compute $n"
  timeout 60 .devpkg/$v render --technique visibility-compute --lights $n --radius 1.16 --size 1920x1080 \
    --frames 20 --verbose --out /tmp/v.png 2>&1 | grep -E "frame|passes|steps|list"
done; done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
