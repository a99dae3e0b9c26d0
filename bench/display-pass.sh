#!/usr/bin/env bash
# The display pass (auto exposure + resolve), before and after: the small scene of issue 13's
# lavapipe target (floor-four-boxes, 8 lights, glTF defaults: pbr, pbr-neutral, auto exposure),
# `render --verbose` per technique, binaries interleaved for ROUNDS rounds so that other load hits
# both alike. On lavapipe the passes are timed by the wall clock (run it on an idle machine); on a
# GPU by timestamps (the H100: SIZE=1920x1080).
#   BEFORE=path/to/old/unilight AFTER=build/apps/unilight/unilight [SIZE=1280x720] bench/display-pass.sh
# Prints one line per run: binary, technique, frame median and the passes' medians.
set -eu
BEFORE=${BEFORE:?set BEFORE to the unilight binary to compare against}
AFTER=${AFTER:-build/apps/unilight/unilight}
ROUNDS=${ROUNDS:-3}; FRAMES=${FRAMES:-22}; TECHNIQUES=${TECHNIQUES:-unified auto}; SIZE=${SIZE:-1280x720}
OUT=${OUT:-out/display-pass}; mkdir -p "$OUT"
F=bench/scenes/floor-four-boxes/floor-four-boxes.gltf
uptime | tee "$OUT/summary.txt"
for r in $(seq "$ROUNDS"); do
  for t in $TECHNIQUES; do
    for which in before after; do
      if [ $which = before ]; then b=$BEFORE; else b=$AFTER; fi
      log=$("$b" render --technique "$t" --scene $F --lights 8 --size "$SIZE" --frames "$FRAMES" --verbose \
              --out "$OUT/small-$t-$which.png" 2>&1)
      frame=$(echo "$log" | grep -oE "frame +[0-9.]+ ms median" | grep -oE "[0-9.]+")
      passes=$(echo "$log" | grep -E "passes \(median ms\)" | sed 's/.*passes (median ms): //')
      echo "round $r $t $which ($b): frame $frame ms; $passes"
    done
  done
done | tee -a "$OUT/summary.txt"
uptime | tee -a "$OUT/summary.txt"
