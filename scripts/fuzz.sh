#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz and runs each for SECONDS
# (default 600), one after the other, on one core: scripts/fuzz.sh [SECONDS] [TARGET...]
# TARGET: scene snapshot dump mesh checkpoint (default all). The seed corpus fuzz/corpus/TARGET is
# copied into build-fuzz/corpus/TARGET, which grows there (the repository is not written).
# A crash, hang (> 10 s for one input), sanitizer report or allocation above 2 GB stops a
# target and leaves the input in build-fuzz/artifacts/; the script then exits 1.
# FUZZ_SEED=N fixes libFuzzer's random seed (scripts/check-sanitized.sh does, for CI).
# Prints one line per target: executions, corpus size, coverage. docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-600}
shift || true
TARGETS=("$@")
((${#TARGETS[@]})) || TARGETS=(scene snapshot dump mesh checkpoint)
CXX_FUZZ=${CXX_FUZZ:-$(command -v clang++-14 || command -v clang++)}
B=${FUZZ_BUILD_DIR:-build-fuzz}
# FUZZ_CONFIGURED=1: $B is already configured with the fuzz targets (scripts/check-sanitized.sh).
if [ "${FUZZ_CONFIGURED:-0}" != 1 ]; then
  cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_COMPILER="$CXX_FUZZ" \
    -DTUMBLE_FUZZ=ON -DTUMBLE_SANITIZE=ON -DTUMBLE_BUILD_TESTS=OFF >/dev/null
fi
extra=(); [[ " ${TARGETS[*]} " == *" checkpoint "* ]] && extra=(make_checkpoint_seed)
cmake --build "$B" -j"${JOBS:-$(nproc)}" --target "${TARGETS[@]/#/fuzz_}" "${extra[@]}"
if ((${#extra[@]})) && [ ! -e fuzz/corpus/checkpoint/small.bin ]; then
  mkdir -p fuzz/corpus/checkpoint && "$B/fuzz/make_checkpoint_seed" fuzz/corpus/checkpoint/small.bin
fi
mkdir -p "$B/artifacts"
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/fuzz/lsan.supp}
status=0
for t in "${TARGETS[@]}"; do
  mkdir -p "$B/corpus/$t"
  cp -n fuzz/corpus/"$t"/* "$B/corpus/$t/" 2>/dev/null || true
  log="$B/fuzz_$t.log"
  max_len=16384; [ "$t" = mesh ] && max_len=65536
  seed=(); [ -n "${FUZZ_SEED:-}" ] && seed=(-seed="$FUZZ_SEED")
  if nice "$B/fuzz/fuzz_$t" "$B/corpus/$t" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
       -malloc_limit_mb=2048 -max_len=$max_len -print_final_stats=1 "${seed[@]}" -artifact_prefix="$B/artifacts/${t}-" \
       >"$log" 2>&1; then
    result=ok
  else
    result="FAILED (see $log, input in $B/artifacts/)"; status=1
    # Show the finding where only this script's output survives (CI).
    echo "---- fuzz_$t: the end of $log" >&2
    grep -v -E '^(#[0-9]+\s+(NEW|REDUCE|pulse|INITED)|INFO:)' "$log" | tail -40 >&2
    for a in "$B/artifacts/${t}"-*; do
      [ -f "$a" ] && { echo "---- $a (base64)" >&2; base64 -w 0 "$a" | head -c 20000 >&2; echo >&2; }
    done
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  echo "fuzz_$t: ${SECONDS_EACH} s, $execs executions, corpus $(ls "$B/corpus/$t" | wc -l) inputs, cov $cov: $result"
done
exit $status
