#!/usr/bin/env bash
# The smallest H100 measurement worth a start when little device time is left: issue 9's "nothing got
# slower" and issue 13's two counts, landed binary against the newest (BINS, last = newest), one
# bench process per technique and binary, 1920x1080, courtyard, radius 1.16 m, lights moving, 20
# frames after 3 of warm-up; clustered at 1M for the newest only (packed lists). Carry .gl and .devpkg.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
bins=${BINS:?set BINS}; new=${bins##* }
run() { # binary technique counts
  printf "%s %s " $1 $2
  timeout 60 .devpkg/$1 bench --modes fixed --techniques $2 --light-counts $3 --sizes 1920x1080 --frames 20 --warmup 3 \
    --out-dir "$OUT/$2-$1" 2>&1 | grep -E "^fixed |rror" | tr -s ' ' | tr '\n' '|'; echo
}
for t in visibility-compute deferred; do for b in $bins; do run $b $t 1000,100000,1000000; done; done
run $new clustered 1000000
