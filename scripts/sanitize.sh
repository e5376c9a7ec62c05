#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DTUMBLE_SANITIZE=ON, the default compiler; CXX=clang++-14 works too) in build-asan and
# runs it. Any sanitizer report fails its test (UBSan does not recover). docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${ASAN_BUILD_DIR:-build-asan}
JOBS=${JOBS:-$(nproc)}
cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DTUMBLE_SANITIZE=ON ${CMAKE_ARGS:-} >/dev/null
cmake --build "$B" -j"$JOBS"
# Leak checking is off: OSMesa and the OpenMP runtime keep allocations until exit by design.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd "$B"
ctest --output-on-failure -j"$JOBS" --timeout 1200
