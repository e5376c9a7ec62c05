#!/bin/bash
# Smoke test of bench_lines (ctest BenchLines.*): its table, and bad CPUs refused with a message
# that names the option. It checks what the tool prints and how it exits, never a speed.
# Usage: bench_lines_smoke.sh BENCH_LINES
set -uo pipefail
bench=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
ncpu=$(nproc)
if [ "$ncpu" -lt 2 ]; then
  out=$("$bench" 2>&1)
  [ $? -ne 0 ] || fail "one CPU: it should refuse: $out"
  grep -q -- "--cpus" <<<"$out" || fail "one CPU: the message does not name the option: $out"
  echo "ok (one CPU: refused as it should be)"
  exit 0
fi
out=$("$bench" --lines 32 --handoffs 200 --gap-seconds 0.05 2>&1) || fail "exit $?: $out"
echo "$out"
grep -Eq '^# Cache lines between CPU [0-9]+ and CPU [0-9]+ \(32 lines of 64 bytes, median of 200 hand-offs\)$' <<<"$out" ||
  fail "no header"
grep -Eq '^\| round trip of one line \(a flag there and back\) \| [0-9]+\.[0-9] \| - \|$' <<<"$out" || fail "no round trip row"
for row in 'read, own lines' 'read, lines the other CPU wrote' 'write, own lines' 'write, lines the other CPU read'; do
  grep -Eq "^\| $row, per line \| [0-9]+\.[0-9]{2} \| [0-9]+\.[0-9]{2} \|$" <<<"$out" || fail "no row for $row"
done
grep -Eq '^# Time a spinning thread held to a CPU does not run: gaps over 2 us between clock reads, 0\.05 s a count$' <<<"$out" ||
  fail "no header of the gaps"
[ "$(grep -Ec '^\| [0-9]+ \| (alone|both at once) \| [0-9]+\.[0-9]{2} \| [0-9]+ \| [0-9]+\.[0-9] \|$' <<<"$out")" -eq 4 ] ||
  fail "not four rows of gaps"
for bad in "--cpus 0,0" "--cpus 0,100000" "--cpus 0" "--lines 0" "--gap-seconds -1"; do
  msg=$("$bench" $bad 2>&1)
  [ $? -ne 0 ] || fail "$bad should fail: $msg"
  grep -q -- "${bad%% *}" <<<"$msg" || fail "$bad: the message does not name the option: $msg"
done
echo "ok"
