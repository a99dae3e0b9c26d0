#!/usr/bin/env bash
# H100 or H200, 2026-12-25, after the 15:35 run (docs/bench/h100-2026-12-25h): binaries (.devpkg)
# seg (f1913f6: GPUs' fine pass of 128 invocations over segments of 16384 lights) and bm (24c86a0 +
# bench/probes/cullenv5.patch: the culler's knobs and the tile loop's subgroup skip from the
# environment). BITMASK=512: the fine pass from bitmasks of 16384-entry chunks (cullListByBits);
# SKIP=1: each subgroup skips the staged lights its points' box misses. One process per case,
# 1920x1080, courtyard, lights moving (bench/h100-lib.sh).
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
benv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; bench "$@" ); }
B=UNILIGHT_PROBE_BITMASK=512
S=UNILIGHT_PROBE_SKIP=1
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for n in 1000000 100000; do
  render unilight-seg visibility-compute $n 1.16
  renv X=1 unilight-bm visibility-compute $n 1.16
  renv $B unilight-bm visibility-compute $n 1.16
  renv $S unilight-bm visibility-compute $n 1.16
  renv "$B $S" unilight-bm visibility-compute $n 1.16
done
renv "$B UNILIGHT_PROBE_CELL_TEST=1" unilight-bm visibility-compute 1000000 1.16
renv "$B UNILIGHT_PROBE_LISTS_GROUP=256" unilight-bm visibility-compute 1000000 1.16
renv "$B UNILIGHT_PROBE_LISTS_GROUP=64" unilight-bm visibility-compute 1000000 1.16
renv "$B UNILIGHT_PROBE_SEGMENT=65536" unilight-bm visibility-compute 1000000 1.16
renv "$B UNILIGHT_PROBE_SEGMENT=4096" unilight-bm visibility-compute 1000000 1.16
render unilight-seg deferred 1000000 1.16
renv "$B $S" unilight-bm deferred 1000000 1.16
for t in tiled clustered; do
  render unilight-seg $t 100000 1.16
  renv $B unilight-bm $t 100000 1.16
done
for e in X=1 "$B $S"; do
  for t in visibility-compute deferred clustered tiled; do
    ( export $e; timeout 60 .devpkg/unilight-bm render --technique $t --lights 100000 --radius 1.16 --size 1920x1080 \
      --out /tmp/img.png >/dev/null 2>&1; echo "[$e] bm $t $(md5sum < /tmp/img.png)" )
  done
done
benv "$B $S" unilight-bm visibility-compute 1000,1000000 coverage
benv "$B $S" unilight-bm visibility-compute 100000,1000000 fixed
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
