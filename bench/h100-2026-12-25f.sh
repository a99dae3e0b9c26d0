#!/usr/bin/env bash
# H100 or H200, 2026-12-25: fine culling's cell test (600015f: coarse entries carry the cells
# their sphere may reach; unilight-rect) against unilight-planes (0db5dc0's shaders: side planes,
# no cell test) and unilight-main88 (88af2fe), and the fine pass's shape with unilight-cprobe
# (the segment-size commit after 4b55ab7 + bench/probes/cullenv3.patch: UNILIGHT_PROBE_CELL_TEST,
# _LISTS_GROUP, _CULL_BLOCK, _LANE_ITEMS, _SEGMENT on GPUs). One process per case (bench/h100-lib.sh's render), 1920x1080, courtyard,
# lights moving, 20 frames. unilight-prefetch: 600015f + the tile loop loading its next batch of
# lights before walking the current one (2aa2607); unilight-binbox: 4b55ab7 (the box over a light's
# marked depth bins); unilight-px2: 4b55ab7 + bench/probes/px2.patch (deferred's lighting with
# two pixels an invocation). Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for c in "visibility-compute 1000000" "visibility-compute 100000" "deferred 1000000" "clustered 100000" "tiled 100000"; do
  for b in main88 planes rect prefetch binbox; do render unilight-$b $c 1.16; done
done
for b in main88 binbox; do bench unilight-$b visibility-compute 1000,1000000 coverage; done
for c in "deferred 1000000" "deferred 100000"; do
  for b in binbox px2; do render unilight-$b $c 1.16; done
done
for c in "visibility-compute 1000000" "visibility-compute 100000"; do
  for e in UNILIGHT_PROBE_CELL_TEST=0 UNILIGHT_PROBE_LISTS_GROUP=128 UNILIGHT_PROBE_LISTS_GROUP=256 \
           UNILIGHT_PROBE_LANE_ITEMS=8 "UNILIGHT_PROBE_LISTS_GROUP=128 UNILIGHT_PROBE_LANE_ITEMS=8" \
           "UNILIGHT_PROBE_CULL_BLOCK=2 UNILIGHT_PROBE_LISTS_GROUP=128" "UNILIGHT_PROBE_CULL_BLOCK=2 UNILIGHT_PROBE_LISTS_GROUP=256" \
           UNILIGHT_PROBE_SEGMENT=4096 UNILIGHT_PROBE_SEGMENT=8192 UNILIGHT_PROBE_SEGMENT=16384 \
           "UNILIGHT_PROBE_SEGMENT=16384 UNILIGHT_PROBE_LISTS_GROUP=128" "UNILIGHT_PROBE_SEGMENT=32768 UNILIGHT_PROBE_LISTS_GROUP=128"; do
    renv "$e" unilight-cprobe $c 1.16
  done
done
render unilight-rect clustered 1000000 1.16
for b in main88 planes rect prefetch binbox px2; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img.png >/dev/null 2>&1; echo "$b $(md5sum < /tmp/img.png)"
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
