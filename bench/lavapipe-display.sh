#!/usr/bin/env bash
# The display pass (auto exposure + resolve) on lavapipe, before and after, by wall clock: the
# small scene of issue 13's target (floor-four-boxes, 8 lights, 1280x720, glTF defaults: pbr,
# pbr-neutral, auto exposure), `render --verbose` per technique, binaries interleaved for ROUNDS
# rounds so that other load hits both alike. Run it on an idle machine.
#   BEFORE=path/to/old/unilight AFTER=build/apps/unilight/unilight bench/lavapipe-display.sh
# Prints one line per run: binary, technique, frame median and the exposure and resolve passes.
set -eu
BEFORE=${BEFORE:?set BEFORE to the unilight binary to compare against}
AFTER=${AFTER:-build/apps/unilight/unilight}
ROUNDS=${ROUNDS:-3}; FRAMES=${FRAMES:-22}; TECHNIQUES=${TECHNIQUES:-unified auto}
OUT=${OUT:-out/lavapipe-display}; mkdir -p "$OUT"
F=bench/scenes/floor-four-boxes/floor-four-boxes.gltf
uptime | tee "$OUT/summary.txt"
for r in $(seq "$ROUNDS"); do
  for t in $TECHNIQUES; do
    for b in "$BEFORE" "$AFTER"; do
      log=$("$b" render --technique "$t" --scene $F --lights 8 --size 1280x720 --frames "$FRAMES" --verbose \
              --out "$OUT/small-$t-$(basename "$b").png" 2>&1)
      frame=$(echo "$log" | grep -oE "frame +[0-9.]+ ms median" | grep -oE "[0-9.]+")
      passes=$(echo "$log" | grep -E "passes \(median ms\)" | sed 's/.*passes (median ms): //')
      echo "round $r $t $b: frame $frame ms; $passes"
    done
  done
done | tee -a "$OUT/summary.txt"
uptime | tee -a "$OUT/summary.txt"
