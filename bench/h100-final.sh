#!/usr/bin/env bash
# The final H100 measurement of session 2 (binary of the commit that adds this script): one bench
# process per technique and mode (sweeps 2 and 3 slowed down within one long bench process; see
# docs/benchmarks.md "Run-to-run state"), after a same-run check of the culling steps against
# unilight-c256 (f0fca00). Run with .gl and .devpkg carried; results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
U=.devpkg/unilight
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
mkdir -p /tmp/h
for b in unilight-c256 unilight; do
  for spec in "1000000 1.16"; do
    set -- $spec
    printf "%-15s %8s r=%s " $b $1 $2
    .devpkg/$b render --technique visibility-compute --lights $1 --radius $2 --size 1920x1080 --frames 50 --verbose \
      --out /tmp/h/v.png 2>&1 | grep -E "frame|passes|steps" | sed 's/scene:.*frames visibility-compute//' | tr -s ' ' | tr '\n' ' '; echo
  done
done
for mode in fixed coverage; do
  for t in visibility-compute deferred visibility; do
    [ $mode = coverage ] && [ $t = visibility ] && continue
    timeout 60 $U bench --modes $mode --techniques $t --light-counts 1000,10000,100000,1000000 --sizes 1920x1080 \
      --frames 50 --warmup 3 --out-dir "$OUT/$mode-$t" 2>&1 | grep -E "^(fixed|coverage) "
  done
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader
