#!/usr/bin/env bash
# Culling workgroup sizes on the H100 (session 2): fb23594 (coarse 64, fine 64) against coarse
# 256 / fine 64 and coarse 256 / fine 32, visibility-compute, 1920x1080; then the coverage sweep
# again (sweep 2's coverage run came after the unified points and ran at lower clocks).
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu,power.draw --format=csv,noheader
mkdir -p /tmp/h
for round in 1; do
  for b in unilight unilight-c256 unilight-c256f32; do
    for spec in "100000 1.16" "1000000 1.16" "1000000 0.54"; do
      set -- $spec
      printf "%-18s %8s r=%s " $b $1 $2
      .devpkg/$b render --technique visibility-compute --lights $1 --radius $2 --size 1920x1080 --frames 50 --verbose --out /tmp/h/v.png 2>&1 \
        | grep -E "frame|passes|steps" | tr -s ' ' | tr '\n' ' '; echo
    done
  done
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader
echo "== coverage sweep (unilight-c256)"
timeout 150 .devpkg/unilight-c256 bench --modes coverage --techniques deferred,visibility,visibility-compute --light-counts 1000,10000,100000,1000000 \
  --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/coverage" 2>&1 | grep -v '^\[' | tail -n 14
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader
