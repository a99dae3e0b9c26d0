#!/usr/bin/env bash
# H100 or H200, 2026-12-25: bench/h100-2026-12-25f.sh cut to what a short lease allows, most
# important first. Binaries (.devpkg): main88 (88af2fe), rect (600015f: the coarse entries' cell
# test on for GPUs), prefetch (2aa2607: rect + the tile loop loading its next batch early), binbox
# (4b55ab7: prefetch + the box over a light's marked depth bins), now (c5ac1e5 or later: binbox's
# lists without the prefetch, the cell test off), px2 (4b55ab7 + bench/probes/px2.patch), cprobe
# (9e7b2c2 + bench/probes/cullenv3.patch: 4b55ab7 with the segment size a switch). One process per case, 1920x1080,
# courtyard, lights moving, 20 frames (bench/h100-lib.sh). Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for c in "visibility-compute 1000000" "visibility-compute 100000"; do
  for b in main88 rect prefetch binbox now; do render unilight-$b $c 1.16; done
done
for b in main88 binbox now px2; do render unilight-$b deferred 1000000 1.16; done
for c in "clustered 100000" "tiled 100000" "deferred 100000"; do
  for b in main88 now; do render unilight-$b $c 1.16; done
done
for e in UNILIGHT_PROBE_CELL_TEST=1 UNILIGHT_PROBE_CELL_TEST=0 UNILIGHT_PROBE_SEGMENT=16384 UNILIGHT_PROBE_LISTS_GROUP=128 \
         "UNILIGHT_PROBE_SEGMENT=16384 UNILIGHT_PROBE_LISTS_GROUP=128"; do
  renv "$e" unilight-cprobe visibility-compute 1000000 1.16
done
for b in main88 binbox px2; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img.png >/dev/null 2>&1; echo "$b $(md5sum < /tmp/img.png)"
done
for b in now main88; do bench unilight-$b visibility-compute 1000,1000000 coverage; done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
