#!/bin/bash
# Smoke test of bench_cases (ctest BenchCases.*): its table for two cases at once, and bad input
# refused with a message that names the option or the file. It checks what the tool prints and
# how it exits, never a speed.
# Usage: bench_cases_smoke.sh BENCH_CASES SOURCE_DIR
set -uo pipefail
bench=$1
src=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
out=$("$bench" "$src/bench/drum100.yaml" --cases 2 --settle 0.005 --steps 10 --warmup-steps 5 --repeats 2 \
  --bead-skins 0.08,0.8,3 2>&1) ||
  fail "two cases: exit $?: $out"
echo "$out"
grep -Eq '^# bench-drum100: 2734 beads, dt [0-9.e-]+ s, 2 cases, set up in [0-9.]+ s wall .*; skins: per bead$' <<<"$out" ||
  fail "no set-up line naming the per-bead skins"
grep -q '| one case on 2 threads, M/s | one case on 1 thread, M/s | 2 cases at once, each on 1 thread: all together, M/s |' <<<"$out" ||
  fail "no table header"
grep -Eq '^\| bench-drum100 \| 2734 \| 2 \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \|$' <<<"$out" || fail "no row"
grep -Eq '^# rounds \(M/s\): team [0-9.]+ [0-9.]+; alone [0-9.]+ [0-9.]+; at once [0-9.]+ [0-9.]+$' <<<"$out" ||
  fail "no rounds line with two rounds each"
bad=$("$bench" "$src/bench/drum100.yaml" --cases 0 2>&1)
[ $? -ne 0 ] || fail "--cases 0 should fail: $bad"
grep -q -- "--cases" <<<"$bad" || fail "--cases 0: the message does not name the option: $bad"
low=$("$bench" "$src/bench/drum100.yaml" --bead-skins 0.5,0.05,2 2>&1)
[ $? -ne 0 ] || fail "--bead-skins with max below min should fail: $low"
grep -q "max" <<<"$low" || fail "--bead-skins max below min: the message does not name max: $low"
missing=$("$bench" "$src/bench/no-such-scene.yaml" 2>&1)
[ $? -ne 0 ] || fail "a missing scene should fail: $missing"
grep -q "no-such-scene.yaml" <<<"$missing" || fail "a missing scene: the message does not name the file: $missing"
echo "ok"
