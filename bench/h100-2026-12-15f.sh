#!/usr/bin/env bash
# One H100 run (2026-12-15, afternoon): the resolve's sRGB table as a storage buffer (7064b71), the
# MASK-only material reads of the compute raster (9969a6c), the fine cull's chunked segments
# (6b44aa2) and the tile loop's subgroup box (d73a778) against the landed 3b1970a, one process per
# case and binary, 1920x1080, courtyard, lights moving, 20 frames (bench: after 3 of warm-up); then why vkCreateInstance fails from about the 30th Engine of one
# process: one cheap culling test repeated 40 times, as is and with the NVIDIA ICD preloaded (so the
# loader's dlclose at each instance's end cannot unload it).
# Carry .gl, .devpkg and build-device (tests/device/run-gpu-suite.sh pack build).
#   BINS="unilight-3b1970a unilight-<new>" bench/h100-2026-12-15f.sh   (BENCH=0: no bench call; PROBE=0: no probe)
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
bins=${BINS:?set BINS}; new=${bins##* }
# render: GPU-timestamp medians of frames 2..20, one process per case and binary, the binaries
# interleaved case by case; then bench (the exact ideal) for the newest.
render() { # binary technique lights radius
  printf "%s %s %s r%s | " $1 $2 $3 $4
  timeout 60 .devpkg/$1 render --technique $2 --lights $3 --radius $4 --size 1920x1080 --frames 20 --verbose \
    --out /tmp/r.png 2>&1 | grep -E "median|passes|steps|rror" | sed 's/  */ /g' | tr '\n' '|'; echo
}
bench() { # binary technique counts mode
  printf "%s %s %s " $1 $2 $4
  timeout 120 .devpkg/$1 bench --modes $4 --techniques $2 --light-counts $3 --sizes 1920x1080 --frames 20 \
    --warmup 3 --out-dir "/tmp/bench/$2-$1-$4-$3" 2>&1 | grep -E "^(fixed|coverage) |rror" | tr -s ' ' | tr '\n' '|'; echo
}
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
# Radius 5.37 at 1k and 0.54 at 1M: bench's constant coverage (64 lights a point) at those counts.
for c in "visibility-compute 1000 1.16" "visibility-compute 100000 1.16" "visibility-compute 1000000 1.16" \
         "visibility-compute 1000 5.37" "visibility-compute 1000000 0.54" "deferred 1000000 1.16"; do
  for b in $bins; do render $b $c; done
done
[ "${BENCH:-1}" = 1 ] && bench $new visibility-compute 100000,1000000 fixed
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
if [ "${PROBE:-1}" = 1 ] && [ -f build-device/suite.tar.gz ]; then
  root=$(mktemp -d); tar -C "$root" -xzf build-device/suite.tar.gz
  export LD_LIBRARY_PATH="$root/suite/lib:$LD_LIBRARY_PATH" VK_LAYER_PATH="$root/suite/layer"
  export UNILIGHT_ASSETS_DIR="$PWD/tests/data"
  icd=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
  [ -f "$icd" ] && export VK_DRIVER_FILES="$icd"
  lib=$(grep -o '"library_path"[^,]*' "$icd" | sed 's/.*: *"//; s/"$//')
  echo "ICD library: $lib" | tee -a "$OUT/summary.txt"
  t=$root/suite/bin/test_culling_lists
  filter='GpuCulled/CullingListsTest.SpotLightsByTheirConeAndDirectionalLightsInNoList/tiled'
  for mode in plain preload; do
    pre=""; [ $mode = preload ] && pre="$lib"
    (cd /tmp && LD_PRELOAD="$pre" timeout 200 "$t" --gtest_filter="$filter" --gtest_repeat=40 > "$OUT/repeat-$mode.log" 2>&1)
    echo "$mode: exit $? passed $(grep -c '^\[       OK \]' "$OUT/repeat-$mode.log") failed $(grep -c '^\[  FAILED  \] Gpu' "$OUT/repeat-$mode.log") first failure at repetition $(grep -n 'Repeating all tests\|FAILED  \] Gpu' "$OUT/repeat-$mode.log" | grep -m1 -B1 FAILED | head -1)" | tee -a "$OUT/summary.txt"
    grep -m2 -i "could not\|vkCreateInstance\|error" "$OUT/repeat-$mode.log" | cut -c1-300 | tee -a "$OUT/summary.txt"
  done
fi
