#!/usr/bin/env bash
# Sweep 2 on the H100 (2026-12-12, session 2): the baseline binary (c999ef6, carried as
# .devpkg/unilight-base) against the current one on the same machine, then the bench sweeps.
# Run through the device tool with .gl and .devpkg carried; results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
U=.devpkg/unilight
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv,noheader
$U devices
mkdir -p /tmp/h
echo "== baseline c999ef6 vs current, 1920x1080, radius 1.16, 30 frames"
for n in 100000 1000000; do
  for b in unilight-base unilight; do
    echo "-- $b $n"; .devpkg/$b render --technique visibility --lights $n --radius 1.16 --size 1920x1080 --frames 30 --out /tmp/h/v.png 2>&1 | grep -E "frame|passes"
  done
  $U render --technique visibility-compute --lights $n --radius 1.16 --size 1920x1080 --frames 30 --verbose --out /tmp/h/vc.png 2>&1 | grep -E "frame|passes|memory: total"
done
echo "== 64 lights, every technique"
$U render --technique all --lights 64 --size 1920x1080 --frames 30 --out /tmp/h/sheet.png 2>&1 | grep -E "frame"
echo "== visibility-compute vs unified and visibility on NVIDIA (1920x1080, 64 lights)"
for t in unified visibility visibility-compute; do $U render --technique $t --lights 64 --size 1920x1080 --frames 1 --out /tmp/h/c_$t.png >/dev/null 2>&1; done
$U compare /tmp/h/c_unified.png /tmp/h/c_visibility-compute.png 2>&1 | tail -1
$U compare /tmp/h/c_visibility.png /tmp/h/c_visibility-compute.png 2>&1 | tail -1
$U compare /tmp/h/c_unified.png /tmp/h/c_visibility.png 2>&1 | tail -1
echo "== bench fixed"
timeout 200 $U bench --modes fixed --techniques unified,tiled,deferred,visibility,visibility-compute --light-counts 1000,10000,100000,1000000 \
  --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/fixed" 2>&1 | grep -v '^\[' | tail -n 24
echo "== bench coverage"
timeout 150 $U bench --modes coverage --techniques deferred,visibility,visibility-compute --light-counts 1000,10000,100000,1000000 \
  --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/coverage" 2>&1 | grep -v '^\[' | tail -n 16
