#!/usr/bin/env bash
# The CI's second pass (called by scripts/test.sh): one clang build with AddressSanitizer +
# UndefinedBehaviorSanitizer and libFuzzer coverage (build-check), then
#   1. the whole test suite under the sanitizers (any report fails its test);
#   2. a short run of every fuzz target from the committed seed corpus (FUZZ_SECONDS each,
#      default 20), through scripts/fuzz.sh, which fails on a crash, hang or report. The
#      runs use a fixed random seed (FUZZ_SEED, default 1), so the inputs CI tries are the
#      ones a local run of this script tried first: a finding is reproducible, and a new one
#      comes from a change, not from the draw. The exploring runs are the long ones.
# One build serves both, so the sanitizers cost one extra build, not two. docs/reliability.md.
# The long fuzz runs are `scripts/fuzz.sh 600`; the sanitized suite alone is scripts/sanitize.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${CHECK_BUILD_DIR:-build-check}
JOBS=${JOBS:-$(nproc)}
CXX_CHECK=${CXX_CHECK:-$(command -v clang++-14 || command -v clang++)}
start=$(date +%s)
# -O1 and line tables only: a sanitized build in minutes, with file:line in every report.
cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_CXX_COMPILER="$CXX_CHECK" -DTUMBLE_SANITIZE=ON -DTUMBLE_FUZZ=ON ${CMAKE_ARGS:-} >/dev/null
cmake --build "$B" -j"$JOBS"
built=$(date +%s)
echo "check-sanitized: build $((built - start)) s" >&2
# Leak checking is off for the suite: OSMesa and the OpenMP runtime keep allocations until exit.
(
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  cd "$B" && ctest --output-on-failure -j"$JOBS" --timeout 1200
)
tested=$(date +%s)
echo "check-sanitized: sanitized test suite $((tested - built)) s" >&2
FUZZ_SEED="${FUZZ_SEED:-1}" FUZZ_BUILD_DIR="$B" FUZZ_CONFIGURED=1 JOBS="$JOBS" bash scripts/fuzz.sh "${FUZZ_SECONDS:-20}"
echo "check-sanitized: short fuzz runs $(($(date +%s) - tested)) s" >&2
