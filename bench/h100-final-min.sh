#!/usr/bin/env bash
# The last H100 check of session 2, sized to the device time left: the final binary's
# visibility-compute bench (fixed radius) and its culling steps at 100k and 1M lights.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
U=.devpkg/unilight
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
for n in 100000 1000000; do
  $U render --technique visibility-compute --lights $n --radius 1.16 --size 1920x1080 --frames 50 --verbose --out /tmp/v.png 2>&1 \
    | grep -E "frame|passes|steps" | sed 's/scene:.*frames visibility-compute//' | tr -s ' ' | tr '\n' ' '; echo
done
timeout 60 $U bench --modes fixed --techniques visibility-compute --light-counts 1000,10000,100000,1000000 --sizes 1920x1080 \
  --frames 50 --warmup 3 --out-dir "$OUT/fixed" 2>&1 | grep -E "^fixed "
