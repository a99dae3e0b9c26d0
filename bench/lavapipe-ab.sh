#!/usr/bin/env bash
# Interleaved A/B of binaries on lavapipe, whose wall clock moves by 2x within minutes: ROUNDS
# rounds of one `render ... --verbose` process per binary, printing each run's frame median and
# per-pass medians. Compare only the rows of one call.
#   bench/lavapipe-ab.sh ROUNDS "RENDER ARGS" BINARY...
#   bench/lavapipe-ab.sh 3 "--technique deferred --lights 10000 --radius 1.16 --size 1280x720 --frames 12" \
#     .devpkg/unilight-6b44aa2 build/apps/unilight/unilight
set -u
[ $# -ge 3 ] || { echo "usage: $0 ROUNDS \"RENDER ARGS\" BINARY..." >&2; exit 2; }
rounds=$1 args=$2
shift 2
for _ in $(seq "$rounds"); do
  for b in "$@"; do
    # shellcheck disable=SC2086  # the render arguments are words
    out=$("$b" render $args --verbose --out /tmp/lavapipe-ab.png 2>&1)
    frame=$(echo "$out" | sed -n 's/.* frame *\([0-9.]*\) ms median.*/\1/p' | head -1)
    passes=$(echo "$out" | sed -n 's/.*passes (median ms): //p' | head -1)
    echo "$(basename "$b") frame ${frame:-failed} | $passes"
  done
done
