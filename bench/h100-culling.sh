#!/usr/bin/env bash
# The second H100 measurement (after segmented coarse culling): the GPU-culled techniques, both
# modes. Same carry as bench/h100.sh.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
U=.devpkg/unilight
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for mode in fixed coverage; do
  timeout 200 $U bench --modes $mode --techniques tiled,deferred,visibility --light-counts 1000,10000,100000,1000000 \
    --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/$mode" 2>&1 | grep -v '^\[' | tail -n 15
done
