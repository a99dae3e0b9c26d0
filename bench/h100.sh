#!/usr/bin/env bash
# The H100 measurement, run through the device tool from the repo root with .gl and .devpkg
# carried (.devpkg: the unilight binary built here and the shared libraries ldd lists beyond
# libc/libstdc++/libvulkan). Results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
U=.devpkg/unilight
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv
$U devices
mkdir -p /tmp/h
$U render --technique all --lights 64 --size 1920x1080 --frames 30 --out /tmp/h/sheet.png > "$OUT/render.txt" 2>&1
$U render --technique all --lights 100000 --radius 1.16 --size 1920x1080 --frames 30 --view light-count --out /tmp/h/lc.png >> "$OUT/render.txt" 2>&1
grep -E "frame|lights evaluated" "$OUT/render.txt"
T=vertex,unified,unified-culled,tiled,clustered,deferred,visibility
for mode in fixed coverage; do
  timeout 250 $U bench --modes $mode --techniques $T --light-counts 1000,10000,100000,1000000 --sizes 1920x1080 \
    --frames 50 --warmup 3 --out-dir "$OUT/$mode" 2>&1 | grep -v '^\[' | tail -n 32
done
