#!/usr/bin/env bash
# H100 or H200, 2026-12-25, after the 13:25 run (docs/bench/h200-2026-12-25g): binaries (.devpkg)
# now (74f6f91), seg (the commit that gives GPUs' fine pass workgroups of 128 over segments of
# 16384 lights), cprobe4 (seg + bench/probes/cullenv4.patch: the culler's knobs from the
# environment), cprobe5 (cprobe4 + bench/probes/segcounts.patch: the fine pass reads the coarse
# tile's segment lengths into shared memory once). One process per case, 1920x1080, courtyard, lights moving (bench/h100-lib.sh).
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for c in "visibility-compute 1000000" "visibility-compute 100000" "deferred 1000000" \
         "tiled 100000" "clustered 100000"; do
  for b in now seg; do render unilight-$b $c 1.16; done
done
renv UNILIGHT_PROBE_CELL_TEST=1 unilight-cprobe4 visibility-compute 1000000 1.16
renv UNILIGHT_PROBE_CELL_TEST=1 unilight-cprobe4 visibility-compute 100000 1.16
renv UNILIGHT_PROBE_COARSE_GROUP=256 unilight-cprobe4 visibility-compute 1000000 1.16
renv X=1 unilight-cprobe5 visibility-compute 1000000 1.16
renv X=1 unilight-cprobe5 visibility-compute 100000 1.16
renv UNILIGHT_PROBE_CELL_TEST=1 unilight-cprobe5 visibility-compute 1000000 1.16
for b in now seg; do
  for t in visibility-compute deferred clustered; do
    timeout 60 .devpkg/unilight-$b render --technique $t --lights 100000 --radius 1.16 --size 1920x1080 \
      --out /tmp/img.png >/dev/null 2>&1; echo "$b $t $(md5sum < /tmp/img.png)"
  done
done
bench unilight-seg visibility-compute 1000,1000000 coverage
bench unilight-seg visibility-compute 100000,1000000 fixed
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
