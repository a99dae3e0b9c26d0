#!/usr/bin/env bash
# The display transform's passes (commit e06cde7 and after): resolve per tone curve, and the
# auto-exposure pass, against the binary before them (BINS: .devpkg binaries, first = before,
# last = after), same run, courtyard, tiled, 8 lights, 30 frames (frame 1 dropped); at 1280x720
# and 1920x1080. On a GPU the passes are GPU-timestamped; on lavapipe, wall clock around fences.
# Run on the device (carry .gl and .devpkg) or locally with BINS naming two built binaries.
set -u
OUT=${OUT:-out/display-pass}; mkdir -p "$OUT"
if ls .gl/*.deb >/dev/null 2>&1; then for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1; fi
[ -d .devpkg/lib ] && export LD_LIBRARY_PATH=$PWD/.devpkg/lib
bins=${BINS:-".devpkg/unilight-before .devpkg/unilight-after"}; before=${bins%% *}; after=${bins##* }
run() { # binary size extra-args...
  local b=$1 size=$2; shift 2
  printf "%-28s %-9s %-32s " "$(basename $b)" "$size" "$*"
  "$b" render --technique tiled --lights 8 --size "$size" --frames 30 -o "$OUT/img.png" "$@" 2>&1 |
    grep "passes (median ms)" | grep -oE "(exposure|resolve) [0-9.]+" | tr '\n' ' '; echo
}
{
for round in 1 2 3; do
  for size in 1280x720 1920x1080; do
    run "$before" $size
    for t in none aces pbr-neutral agx; do run "$after" $size --tonemap $t; done
    run "$after" $size --tonemap pbr-neutral --exposure auto
  done
done
} | tee "$OUT/summary.txt"
