#!/usr/bin/env bash
# fuzz/run.sh [SECONDS]: configures a separate build folder with clang (build-fuzz/, or
# $UNILIGHT_FUZZ_BUILD_DIR), builds the two libFuzzer targets and runs each for SECONDS (default
# 60): fuzz_gltf_loader on fuzz/corpus (with gltf.dict), fuzz_lights_file on fuzz/corpus-lights
# (with lights.dict). Prints each run's executions and crashes; exits non-zero on a crash (the
# inputs that crashed are left in <build>/artifacts-<target>/: copy each into
# fuzz/regressions/<gltf|lights>/ with the fix, where ctest replays it).
set -euo pipefail
seconds="${1:-60}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${UNILIGHT_FUZZ_BUILD_DIR:-$(dirname "$here")/build-fuzz}"
jobs="${UNILIGHT_FUZZ_JOBS:-2}"

generator=()
if command -v ninja > /dev/null; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
nice cmake --build "$build" --target fuzz_gltf_loader fuzz_lights_file -j "$jobs"

failed=0
# run TARGET SEED_CORPUS DICT: libFuzzer writes new inputs to the first folder; the committed
# seeds stay untouched.
run() {
  local target="$1" seeds="$2" dict="$3"
  local corpus="$build/corpus-$target" artifacts="$build/artifacts-$target" log="$build/$target.log"
  mkdir -p "$corpus" "$artifacts"
  rm -f "$artifacts/"*
  set +e
  nice "$build/$target" "$corpus" "$seeds" \
    -dict="$dict" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" > "$log" 2>&1
  local status=$?
  set -e
  local executions coverage crashes
  executions="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)"
  coverage="$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)"
  crashes="$(find "$artifacts" -type f | wc -l)"
  echo "$target: ${seconds}s, executions: ${executions:-unknown}, ${coverage:-cov: ?}, crashes: $crashes (log: $log)"
  if [ "$status" -ne 0 ] || [ "$crashes" -ne 0 ] || [ -z "$executions" ]; then
    echo "$target FAILED (exit $status); reproduce with: $build/$target <artifact in $artifacts>" >&2
    tail -n 40 "$log" >&2
    failed=1
  fi
}
run fuzz_gltf_loader "$here/corpus" "$here/gltf.dict"
run fuzz_lights_file "$here/corpus-lights" "$here/lights.dict"
exit "$failed"
