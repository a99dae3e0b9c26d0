#!/usr/bin/env bash
# fuzz/run.sh [SECONDS]: configures a separate build folder with clang (build-fuzz/, or
# $UNILIGHT_FUZZ_BUILD_DIR), builds fuzz_gltf_loader and runs it for SECONDS (default 60) on the
# seed corpus in fuzz/corpus. Prints the executions and crashes; exits non-zero on a crash
# (the inputs that crashed are left in <build>/artifacts/).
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
nice cmake --build "$build" --target fuzz_gltf_loader -j "$jobs"

# libFuzzer writes new inputs to the first folder; the committed seeds stay untouched.
mkdir -p "$build/corpus" "$build/artifacts"
rm -f "$build/artifacts/"*
log="$build/fuzz.log"
set +e
nice "$build/fuzz_gltf_loader" "$build/corpus" "$here/corpus" \
  -dict="$here/gltf.dict" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build/artifacts/" > "$log" 2>&1
status=$?
set -e

executions="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)"
coverage="$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)"
crashes="$(find "$build/artifacts" -type f | wc -l)"
echo "fuzz_gltf_loader: ${seconds}s, executions: ${executions:-unknown}, ${coverage:-cov: ?}, crashes: $crashes (log: $log)"
if [ "$status" -ne 0 ] || [ "$crashes" -ne 0 ]; then
  echo "fuzz_gltf_loader FAILED (exit $status); reproduce with: $build/fuzz_gltf_loader <artifact>" >&2
  tail -n 40 "$log" >&2
  exit 1
fi
