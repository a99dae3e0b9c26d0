#!/usr/bin/env bash
# H100 run for issue 13's packed light lists (count, prefix sum over the lists, fill): main's binary
# (fixed-capacity lists: clustered refuses 1M lights, "lists need 6,249 MiB") against the lists
# branch's, both in the same run (BINS: two .devpkg binaries, first = before, last = after); each
# technique in its own bench process; fixed radius 1.16 m, 1920x1080, courtyard, lights moving, 30
# frames after 3 of warm-up. Clustered at 1M is the point: the new binary must run it. The tiled
# family (tiled, deferred, visibility, visibility-compute) shares the culler, so it is benched too:
# the fine pass now runs twice (count, then fill), which costs cull time. render --verbose gives
# the steps (list-lengths, list-offsets, lists) and the memory of the lists.
# Carry .gl and .devpkg (with lib/); results land in $OUT.
#   BINS="unilight-<main> unilight-<lists>" bench/h100-lists.sh
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader | tee $OUT/summary.txt
bins=${BINS:?set BINS to the two .devpkg binaries, before then after}; new=${bins##* }
bench() { # technique counts
  for b in $bins; do
    printf "%s %s " $b $1
    timeout 120 .devpkg/$b bench --modes fixed --techniques $1 --light-counts $2 --sizes 1920x1080 \
      --frames 30 --warmup 3 --out-dir "$OUT/fixed-$1-$b" 2>&1 | grep -E "^fixed |error" | tr -s ' ' | tr '\n' '|'; echo
  done
}
{
bench clustered 1000,10000,100000,1000000
bench tiled 1000,10000,100000
bench visibility-compute 1000,10000,100000,1000000
bench deferred 1000,10000,100000,1000000
bench visibility 100000,1000000
} | tee -a $OUT/summary.txt
for t in clustered visibility-compute; do
  for n in 100000 1000000; do
    for b in $bins; do
      echo "== render --verbose $b $t $n"
      timeout 60 .devpkg/$b render --technique $t --lights $n --radius 1.16 --size 1920x1080 --frames 30 \
        --verbose --out /tmp/lists.png 2>&1 | grep -vE "^(device|scene):"
    done
  done
done | tee $OUT/steps.txt
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader | tee -a $OUT/summary.txt
