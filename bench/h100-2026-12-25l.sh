#!/usr/bin/env bash
# bench/h100-2026-12-25k.sh cut to its most important cases (a lease's last minutes); binaries as
# k.sh names them.
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
benv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; bench "$@" ); }
P=UNILIGHT_PROBE_
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for n in 1000000 100000; do
  render unilight-seg visibility-compute $n 1.16
  renv X=1 unilight-cb visibility-compute $n 1.16
  renv X=1 unilight-mu visibility-compute $n 1.16
  renv ${P}COARSE_BITMASK=512 unilight-cb visibility-compute $n 1.16
  renv ${P}BLOCK=2 unilight-bb visibility-compute $n 1.16
done
renv X=1 unilight-cb deferred 1000000 1.16
renv X=1 unilight-mu deferred 1000000 1.16
for e in "X=1 mu" "${P}BLOCK=2 bb"; do
  b=${e##* }; e=${e% *}
  for t in visibility-compute deferred; do
    ( export $e; timeout 60 .devpkg/unilight-$b render --technique $t --lights 100000 --radius 1.16 --size 1920x1080 \
      --out /tmp/img.png >/dev/null 2>&1; echo "[$e] $b $t $(md5sum < /tmp/img.png)" )
  done
done
benv X=1 unilight-cb visibility-compute 1000,1000000 coverage
} 2>&1 | tee "$OUT/summary.txt"
