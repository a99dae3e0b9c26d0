#!/usr/bin/env bash
# Sweep 3 on the H100 (2026-12-12, session 2). First the culling candidates head to head
# (unilight-c256: coarse 256 / fine one tile a workgroup; unilight-group: batched coarse, fine by
# 4x4-tile groups), visibility-compute at 1920x1080; the one faster at 1M lights then runs the
# image checks and both bench sweeps. Run with .gl and .devpkg carried; results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
mkdir -p /tmp/h
best=unilight-c256; bestms=1e9
for b in unilight-c256 unilight-group; do
  for spec in "1000 5.37" "100000 1.16" "1000000 1.16" "1000000 0.54"; do
    set -- $spec
    line=$(.devpkg/$b render --technique visibility-compute --lights $1 --radius $2 --size 1920x1080 --frames 50 --verbose \
      --out /tmp/h/v.png 2>&1 | grep -E "frame|passes|steps" | sed 's/scene:.*frames visibility-compute//' | tr -s ' ' | tr '\n' ' ')
    printf "%-15s %8s r=%s %s\n" $b $1 $2 "$line"
    if [ "$1 $2" = "1000000 1.16" ]; then
      ms=$(echo "$line" | sed -E 's/.*frame ([0-9.]+) ms median.*/\1/')
      if awk "BEGIN{exit !($ms < $bestms)}"; then best=$b; bestms=$ms; fi
    fi
  done
done
echo "== best at 1M: $best ($bestms ms)"
U=.devpkg/$best
echo "== images vs unified on NVIDIA (1920x1080, 3000 lights r 1.16, and 64 lights derived ranges)"
for n in "3000 --radius 1.16"; do
  for t in unified tiled clustered deferred visibility visibility-compute; do
    $U render --technique $t --lights $n --size 1920x1080 --frames 1 --out /tmp/h/c_$t.png >/dev/null 2>&1
  done
  for t in tiled clustered deferred visibility visibility-compute; do echo -n "$n $t: "; $U compare /tmp/h/c_unified.png /tmp/h/c_$t.png 2>&1 | tail -1; done
done
echo "== brute force at 10,000 lights (the 100x target)"
$U render --technique unified --lights 10000 --radius 1.16 --size 1920x1080 --frames 12 --out /tmp/h/u.png 2>&1 | grep -E "frame|passes"
echo "== bench fixed"
timeout 220 $U bench --modes fixed --techniques tiled,clustered,deferred,visibility,visibility-compute \
  --light-counts 1000,10000,100000,1000000 --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/fixed" 2>&1 | grep -v '^\[' | tail -n 32
echo "== bench coverage"
timeout 150 $U bench --modes coverage --techniques deferred,visibility,visibility-compute --light-counts 1000,10000,100000,1000000 \
  --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/coverage" 2>&1 | grep -v '^\[' | tail -n 16
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader
