#!/usr/bin/env bash
# One H100 run (2026-12-15, evening): the commits of the afternoon that no GPU has run, against the
# landed 3b1970a, one process per case and binary, 1920x1080, courtyard, lights moving, 20 frames
# (bench: after 3 of warm-up):
#   3b1970a  landed main (issue 13's table)
#   d73a778  + the sRGB table as a storage buffer (7064b71), MASK-only raster material reads
#            (9969a6c), fine culling's chunked segments (6b44aa2) and the tile loop's subgroup box
#   e0958c7  the chunked segments reverted, a subgroup's pixels an 8x4 block (6f3d20b)
#   437a953  visibility's texture switch compiled for the scene's own slots
# Then why an Engine from about the 30th of a process gets no instance: the suite's
# EngineLifetime.FortyEnginesInTurnEachGetTheirDevice (validation on and off) as is and with the NVIDIA ICD preloaded (so
# the loader's dlclose at each instance's end cannot unload it).
# Carry .gl, .devpkg and build-device (tests/device/run-gpu-suite.sh pack build, at 48cb76a or later).
#   bench/h100-2026-12-15g.sh   (BINS="unilight-<a> unilight-<b>" to choose; BENCH=0: no bench call; PROBE=0: no probe;
#   OTHERS=0: not the other techniques; SUITE=1: the suite's visibility tests too)
set -u
. bench/h100-lib.sh  # the loader, render and bench
bins=${BINS:-unilight-3b1970a unilight-d73a778 unilight-e0958c7 unilight-437a953}; new=${bins##* }
# The binaries interleaved case by case; then bench (the exact ideal) for the newest.
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
# Radius 5.37 at 1k and 0.54 at 1M: bench's constant coverage (64 lights a point) at those counts.
for c in "visibility-compute 1000 1.16" "visibility-compute 100000 1.16" "visibility-compute 1000000 1.16" \
         "visibility-compute 1000 5.37" "visibility-compute 1000000 0.54" "deferred 1000000 1.16"; do
  for b in $bins; do render $b $c; done
done
# Issue 9's "nothing slower" for the other techniques: the landed binary against the newest, 10k
# lights (unified at 1k: 60 ms a frame), one process each, interleaved.
if [ "${OTHERS:-1}" = 1 ]; then
  first=${bins%% *}
  for c in "unified 1000 1.16" "tiled 10000 1.16" "clustered 10000 1.16" "deferred 10000 1.16" "visibility 10000 1.16"; do
    for b in $first $new; do render $b $c; done
  done
fi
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
  t=$root/suite/bin/test_library_api
  for mode in plain preload; do
    pre=""; [ $mode = preload ] && pre="$lib"
    (cd /tmp && LD_PRELOAD="$pre" timeout 200 "$t" --gtest_filter='*EngineLifetime*' > "$OUT/engines-$mode.log" 2>&1)
    echo "$mode: exit $?" | tee -a "$OUT/summary.txt"
    grep -m6 -i "engine [0-9]* of 40\|       OK\|could not\|vkCreateInstance\|PASSED\|FAILED" "$OUT/engines-$mode.log" | cut -c1-300 | tee -a "$OUT/summary.txt"
  done
fi
# SUITE=1: also the GPU suite's visibility tests (validation on), for 437a953's specialization.
if [ "${SUITE:-0}" = 1 ]; then
  mkdir -p "$OUT/suite"; OUT="$OUT/suite" GTEST_FILTER='*isibility*' timeout 240 tests/device/run-gpu-suite.sh run 2>&1 | tail -40 | tee -a "$OUT/summary.txt"
fi
