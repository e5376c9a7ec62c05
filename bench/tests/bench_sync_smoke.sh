#!/bin/bash
# Smoke test of bench_sync (ctest BenchSync.*): its table, and a bad team size refused with a
# message that names the option. It checks what the tool prints and how it exits, never a speed.
# Usage: bench_sync_smoke.sh BENCH_SYNC
set -uo pipefail
bench=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
out=$("$bench" --threads 2 --iterations 200 --repeats 3 2>&1) || fail "2 threads: exit $?: $out"
echo "$out"
grep -Eq '^# OpenMP synchronisation on 2 threads .*, (LLVM libomp|GNU libgomp)$' <<<"$out" || fail "no header naming the runtime"
for row in 'parallel region \(open and close\)' 'barrier' 'single \(with its barrier\)' \
  'critical \(per thread, uncontended order\)' 'a step that builds no lists: .*'; do
  grep -Eq "^\| $row \| [0-9]+\.[0-9]{2} \|$" <<<"$out" || fail "no row for $row"
done
bad=$("$bench" --threads 0 2>&1)
[ $? -ne 0 ] || fail "--threads 0 should fail: $bad"
grep -q -- "--threads" <<<"$bad" || fail "--threads 0: the message does not name the option: $bad"
echo "ok"
