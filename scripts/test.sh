#!/usr/bin/env bash
# Builds if needed, then runs the whole test suite through CTest.
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   AddressSanitizer + UBSan build in build-sanitize/
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$root/build"
setup=()
if [[ "${1:-}" == "--sanitize" ]]; then
  build_dir="$root/build-sanitize"
  setup=(--build-dir "$build_dir" --cmake-option -DSOARSIM_SANITIZE=ON
         --cmake-option -DCMAKE_BUILD_TYPE=RelWithDebInfo)
  shift
fi
"$root/scripts/setup.sh" "${setup[@]}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" "$@"
