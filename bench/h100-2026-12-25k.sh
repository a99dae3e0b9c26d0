#!/usr/bin/env bash
# H100 or H200, 2026-12-25, after the 15:50 run (docs/bench/h100-2026-12-25j): binaries (.devpkg)
# seg (f1913f6), bm (24c86a0 + bench/probes/cullenv5.patch; BITMASK=512: the first fine pass from
# bitmasks, one load a lane at a time), cb (1850ed7 + bench/probes/cullenv6.patch: main's fine pass
# from bitmasks, LANE_ITEMS loads issued together; COARSE_BITMASK=512: the coarse pass from bitmasks
# too; SEGMENT, COARSE_GROUP: the coarse segment and workgroup), mu (ee10a5b + cullenv6.patch: cb
# with the light equation's distance and direction from one inversesqrt, point_light.h) and bb
# (2c8e2f1 + bench/probes/cullenv7.patch: mu with bitmasks for blocks of tiles; BLOCK=2: 2x2 tiles
# a workgroup). One process per case, 1920x1080, courtyard, lights moving (bench/h100-lib.sh).
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
benv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; bench "$@" ); }
P=UNILIGHT_PROBE_
C=${P}COARSE_BITMASK=512
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for n in 1000000 100000; do
  render unilight-seg visibility-compute $n 1.16
  renv ${P}BITMASK=512 unilight-bm visibility-compute $n 1.16
  renv X=1 unilight-cb visibility-compute $n 1.16
  renv X=1 unilight-mu visibility-compute $n 1.16
  renv $C unilight-cb visibility-compute $n 1.16
  renv "$C ${P}SEGMENT=65536 ${P}COARSE_GROUP=256" unilight-cb visibility-compute $n 1.16
  renv X=1 unilight-bb visibility-compute $n 1.16
  renv ${P}BLOCK=2 unilight-bb visibility-compute $n 1.16
done
for i in 1 2; do renv ${P}LANE_ITEMS=$i unilight-cb visibility-compute 1000000 1.16; done
renv ${P}SEGMENT=65536 unilight-cb visibility-compute 1000000 1.16
renv "$C ${P}SEGMENT=65536" unilight-cb visibility-compute 1000000 1.16
renv "${P}BLOCK=2 ${P}LISTS_GROUP=256" unilight-bb visibility-compute 1000000 1.16
renv "${P}BLOCK=2 ${P}CELL_TEST=1" unilight-bb visibility-compute 1000000 1.16
renv "${P}BLOCK=2 $C" unilight-bb visibility-compute 1000000 1.16
renv "${P}BLOCK=2 ${P}LANE_ITEMS=2" unilight-bb visibility-compute 1000000 1.16
render unilight-seg deferred 1000000 1.16
renv X=1 unilight-cb deferred 1000000 1.16
renv X=1 unilight-mu deferred 1000000 1.16
renv ${P}BLOCK=2 unilight-bb deferred 1000000 1.16
for t in tiled clustered; do renv X=1 unilight-mu $t 100000 1.16; renv ${P}BLOCK=2 unilight-bb $t 100000 1.16; done
for e in "X=1 cb" "$C ${P}SEGMENT=65536 ${P}COARSE_GROUP=256 cb" "X=1 mu" "${P}BLOCK=2 bb"; do
  b=${e##* }; e=${e% *}
  for t in visibility-compute deferred clustered tiled; do
    ( export $e; timeout 60 .devpkg/unilight-$b render --technique $t --lights 100000 --radius 1.16 --size 1920x1080 \
      --out /tmp/img.png >/dev/null 2>&1; echo "[$e] $b $t $(md5sum < /tmp/img.png)" )
  done
done
benv X=1 unilight-cb visibility-compute 1000,1000000 coverage
benv ${P}BLOCK=2 unilight-bb visibility-compute 1000,1000000 coverage
benv X=1 unilight-mu visibility-compute 100000,1000000 fixed
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
