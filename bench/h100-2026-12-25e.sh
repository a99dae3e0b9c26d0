#!/usr/bin/env bash
# H100 or H200, 2026-12-25: where the tile loop's and the fine pass's time goes, with
# unilight-probe (main 88af2fe + bench/probes/loopenv.patch: environment switches on GPUs) beside
# unilight-main88 (88af2fe) and unilight-planes (88af2fe + the fine pass's side-plane test and
# block-box pre-test, uncommitted then). One process per case (bench/h100-lib.sh's render), 1920x1080,
# courtyard, lights moving, 20 frames.
#  UNILIGHT_PROBE_LOOP: 1 each subgroup skips lights missing its 8x4 block's box (CPU devices'
#    loop); 2 walk only (the pre-test with radius 0: no light evaluated, the image is black);
#    3 as 1 with the staged-sphere pre-test per lane; 4 main's loop over 8x4 blocks of pixels.
#  UNILIGHT_PROBE_CULL_BLOCK=2: the fine pass culls 2x2 tiles a workgroup (with the block-box
#    pre-test of this tree), UNILIGHT_PROBE_LANE_ITEMS its lights a lane, UNILIGHT_PROBE_LISTS_GROUP
#    its workgroup.
# Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for c in "visibility-compute 1000000" "visibility-compute 100000" "deferred 1000000" "clustered 100000" "tiled 100000"; do
  for b in main88 planes; do render unilight-$b $c 1.16; done
done
for c in "deferred 1000000" "visibility-compute 100000"; do
  render unilight-main88 $c 1.16
  for v in 0 1 2 3 4; do renv UNILIGHT_PROBE_LOOP=$v unilight-probe $c 1.16; done
done
for c in "deferred 1000000" "deferred 100000"; do
  for g in 64 128 256; do
    renv "UNILIGHT_PROBE_CULL_BLOCK=2 UNILIGHT_PROBE_LISTS_GROUP=$g" unilight-probe $c 1.16
  done
  renv "UNILIGHT_PROBE_CULL_BLOCK=2 UNILIGHT_PROBE_LISTS_GROUP=128 UNILIGHT_PROBE_LANE_ITEMS=2" unilight-probe $c 1.16
  renv "UNILIGHT_PROBE_LISTS_GROUP=128" unilight-probe $c 1.16
done
for e in UNILIGHT_PROBE_LOOP=0 UNILIGHT_PROBE_LOOP=1 UNILIGHT_PROBE_LOOP=3 UNILIGHT_PROBE_LOOP=4 UNILIGHT_PROBE_CULL_BLOCK=2; do
  ( export $e; timeout 60 .devpkg/unilight-probe render --technique deferred --lights 100000 --radius 1.16 \
      --size 1920x1080 --out /tmp/img.png >/dev/null 2>&1; echo "$e $(md5sum < /tmp/img.png)" )
done
for b in main88 planes; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img.png >/dev/null 2>&1; echo "$b $(md5sum < /tmp/img.png)"
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
