#!/usr/bin/env bash
# H100 run for the one-dispatch fine culling (issue 13: the fine lists culled and packed by one
# dispatch, not count + scan + indirect fill): the binary before it against the one with it (BINS:
# two .devpkg binaries, first = before, last = after), each technique and binary in its own
# process, 1920x1080, courtyard, radius 1.16 m, lights moving. `render --verbose` prints the cull
# steps (before: spheres, tile-depth, coarse, list-lengths, list-offsets, lists; after: spheres,
# tile-depth, coarse, lists), then bench gives the frame. Carry .gl and .devpkg (with lib/).
#   BINS="unilight-<before> unilight-<after>" bench/h100-cull1.sh
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader | tee $OUT/summary.txt
bins=${BINS:?set BINS to the two .devpkg binaries, before then after}
{
for t in visibility-compute deferred clustered; do for n in 100000 1000000; do for b in $bins; do
  printf "%s %s %s " $b $t $n
  timeout 60 .devpkg/$b render -t $t --size 1920x1080 --lights $n --radius 1.16 --frames 20 --verbose \
    -o $OUT/render-$t-$n-$b.png 2>&1 | grep -E "frame +[0-9.]+ ms|passes|steps|light lists|scratch|rror" |
    tr -s ' ' | tr '\n' '|'; echo
done; done; done
for t in visibility-compute tiled deferred; do for b in $bins; do
  printf "%s %s " $b $t
  timeout 120 .devpkg/$b bench --modes fixed --techniques $t --light-counts 1000,10000,100000,1000000 \
    --sizes 1920x1080 --frames 30 --warmup 3 --out-dir "$OUT/fixed-$t-$b" 2>&1 | grep -E "^fixed |rror" |
    tr -s ' ' | tr '\n' '|'; echo
done; done
} | tee -a $OUT/summary.txt
