#!/usr/bin/env bash
# H100 or H200, 2026-12-25: main 18007ca (9d8ce79's squared-distance cut-off taken back out of
# point_light.h; the GPUs' tile loop tests each staged sphere on the squared distance first) beside
# 3b1970a and unilight-hoistonly (18007ca without that pre-test, bench/probes/hoistonly.patch).
# One process per case and binary (bench/h100-lib.sh's render), 1920x1080, courtyard, lights
# moving, 20 frames; deferred 1M twice; then the deferred image's md5 at 100k against e871cae's.
# Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh
M=18007ca
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for c in "deferred 1000000" "deferred 100000" "clustered 100000" "tiled 100000" "visibility-compute 1000000" \
         "visibility-compute 100000" "visibility 1000000" "deferred 1000000"; do
  for b in 3b1970a $M hoistonly; do render unilight-$b $c 1.16; done
done
for b in e871cae $M hoistonly; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img-$b.png >/dev/null 2>&1; echo "$b $(md5sum < /tmp/img-$b.png)"
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
