#!/usr/bin/env bash
# H100 bisection of a slowdown: each binary of BINS (in .devpkg) as its own bench process per
# technique, 1920x1080, courtyard, radius 1.16 m, lights moving, 20 frames after 3 of warm-up.
# Carry .gl and .devpkg. The lines land in $OUT/summary.txt.  BINS="unilight-3b1970a unilight-<a> ..." bench/h100-bisect.sh
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
run() { # binary technique counts
  printf "%s %s " $1 $2
  timeout 60 .devpkg/$1 bench --modes fixed --techniques $2 --light-counts $3 --sizes 1920x1080 --frames 20 --warmup 3 \
    --out-dir "/tmp/bench/$2-$1" 2>&1 | grep -E "^fixed |rror" | tr -s ' ' | tr '\n' '|'; echo
}
{
for b in ${BINS:?set BINS}; do
  run $b visibility-compute ${VC_COUNTS:-100000,1000000}
  run $b deferred ${DEFERRED_COUNTS:-100000,1000000}
  run $b tiled ${TILED_COUNTS:-10000}
  run $b clustered ${CLUSTERED_COUNTS:-10000}
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} | tee "$OUT/summary.txt"  # the device tool brings back only a few files: one summary
