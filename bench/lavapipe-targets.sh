#!/usr/bin/env bash
# Issue 13's three lavapipe targets, wall clock (run on an idle machine: nothing else on the cores),
# binary build/apps/unilight/unilight, results in ${OUT:-out/lavapipe-targets}:
#  1. courtyard, 1280x720, 10,000 moving lights of radius 1.16: <= 250 ms a frame (auto, tiled, deferred)
#  2. floor-four-boxes (7,680 triangles), 8 lights, 1280x720, glTF defaults: <= 35 ms (auto and each candidate)
#  3. floor-four-boxes, 4,096 lights of range 4: the whole frame within 2x the exact ideal (bench's
#     frame/ex column; 512x288 keeps the exact count's brute force under bench's 10 s limit now that the
#     floor draws: 640x360 wants about 12 s)
set -eu
U=${U:-build/apps/unilight/unilight}; OUT=${OUT:-out/lavapipe-targets}; mkdir -p "$OUT"
F=bench/scenes/floor-four-boxes/floor-four-boxes.gltf
uptime | tee "$OUT/summary.txt"
for t in auto tiled deferred; do
  $U render --technique $t --lights 10000 --radius 1.16 --size 1280x720 --frames 12 --out "$OUT/courtyard-$t.png" 2>&1 |
    grep -E "auto|frame|passes" | sed "s/^/courtyard 10k $t: /"
done | tee -a "$OUT/summary.txt"
for t in auto unified tiled deferred; do
  $U render --technique $t --scene $F --lights 8 --size 1280x720 --frames 22 --out "$OUT/small-$t.png" 2>&1 |
    grep -E "auto|frame|passes" | sed "s/^/small 8 $t: /"
done | tee -a "$OUT/summary.txt"
$U bench --techniques tiled,deferred --light-counts 4096 --sizes 512x288 --modes fixed --radius 4 --scene $F \
  --frames 6 --warmup 2 --out-dir "$OUT/floor-4096" 2>&1 | grep -E "^(mode|fixed)" | sort -u | tee -a "$OUT/summary.txt"
uptime | tee -a "$OUT/summary.txt"
