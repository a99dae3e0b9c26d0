#!/bin/bash
# The crossovers behind Engine::resolveAuto on CPU devices (docs/benchmarks.md, "lavapipe,
# 2026-12-15 (branch cpu3)"): every technique in its own render process, at each light count, on
# the courtyard (radius 1.16 m) and on bench/scenes/floor-four-boxes, 1280x720, lights moving.
# Prints "scene lights technique frame-median-ms" lines; "refused" where the renderer refuses the
# count (brute force past its evaluation limit). Run on an idle machine: the figures are wall clock
# (with the cpu3 measurement patch and UL_CPU_TIME=1 they are process CPU ms).
#   BIN=build/apps/unilight/unilight COUNTS="1 8 64 256 1024 4096 10000" bench/cpu-crossovers.sh
set -u
BIN=${BIN:-build/apps/unilight/unilight}
COUNTS=${COUNTS:-"1 8 32 128 512 2048 6000 10000"}
TECHNIQUES=${TECHNIQUES:-"unified tiled deferred"}
FRAMES=${FRAMES:-6}
FLOOR=bench/scenes/floor-four-boxes/floor-four-boxes.gltf
for scene in courtyard floor; do
  for n in $COUNTS; do
    for t in $TECHNIQUES; do
      if [ "$scene" = courtyard ]; then args=(--radius 1.16); else args=(--scene "$FLOOR"); fi
      out=$("$BIN" render -t "$t" --lights "$n" --size 1280x720 --frames "$FRAMES" -o /tmp/cpu-crossovers.png "${args[@]}" 2>&1)
      ms=$(echo "$out" | sed -n 's/.* frame *\([0-9.]*\) ms median.*/\1/p' | head -1)
      echo "$scene $n $t ${ms:-refused}"
    done
  done
done
