#!/bin/bash
# Smoke test of bench_engine's measuring modes (ctest BenchEngine.*): several beds measured in
# turn with two skins, and a bad scene. It checks what the tool prints and how it exits, never
# a speed (benchmarks are reported, not asserted).
# Usage: bench_engine_smoke.sh BENCH_ENGINE SOURCE_DIR
set -uo pipefail
bench=$1
src=$2
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("$bench" "$src/bench/drum100.yaml" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 2 \
  --threads 1 --warmup-steps 5 --skins-mm 0.3,0.5 2>&1) || fail "two beds, two skins: exit $?: $out"
echo "$out"
rows=$(grep -c '^| bench-drum100 | 2734 | 1 |' <<<"$out")
# 2 beds x 2 skins in the rate table, and again in the table against the first bed
[ "$rows" -eq 8 ] || fail "expected 8 rows of drum100 on 1 thread, got $rows"
grep -q "against bench-drum100: median of the rounds' ratios" <<<"$out" || fail "no table against the first bed"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| 0\.3 \| [0-9.]+ \| 1\.000 \| 1\.000 1\.000 \|$' <<<"$out" ||
  fail "the first bed's own ratios are not 1 in both rounds"
grep -Eq '\| 0\.5 \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" || fail "no row for the 0.5 mm skin with its steps per build and its building steps"

# Per-bead skins beside a uniform one, in the drum's frame and the lab's: one row each, labelled.
out=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --warmup-steps 5 \
  --skins-mm 0.3 --bead-skins 0.05,0.5,2 --bead-skin-frames drum,lab 2>&1) || fail "a uniform skin and per-bead skins: exit $?: $out"
echo "$out"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| .* \| per bead 0\.05-0\.5, 2 ms \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" ||
  fail "no row for the per-bead skins in the drum's frame"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| .* \| per bead 0\.05-0\.5, 2 ms, lab \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" ||
  fail "no row for the per-bead skins in the lab frame"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| .* \| 0\.3 \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" || fail "no row for the uniform skin"
odd=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --bead-skins 0.05,0.5,2,0.1 2>&1)
[ $? -ne 0 ] || fail "--bead-skins with 4 values should fail: $odd"
low=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --bead-skins 0.5,0.05,2 2>&1)
[ $? -ne 0 ] || fail "--bead-skins with max below min should fail: $low"
grep -q "max" <<<"$low" || fail "--bead-skins max below min: the message does not name max: $low"

# The partner prefetch on and off, in turn: a row each, the off one labelled.
out=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --warmup-steps 5 \
  --prefetch on,off 2>&1) || fail "--prefetch on,off: exit $?: $out"
echo "$out"
[ "$(grep -c '^| bench-drum100 | 2734 | 1 |' <<<"$out")" -eq 2 ] || fail "--prefetch on,off: expected 2 rows"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| .*, no prefetch \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" || fail "no row without the prefetch"
maybe=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --prefetch maybe 2>&1)
[ $? -ne 0 ] || fail "--prefetch maybe should fail: $maybe"

# The second sides summed in the sweep and in their slots, in turn: a row each, the slots one labelled.
out=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --warmup-steps 5 \
  --second-sides sweep,slots 2>&1) || fail "--second-sides sweep,slots: exit $?: $out"
[ "$(grep -c '^| bench-drum100 | 2734 | 1 |' <<<"$out")" -eq 2 ] || fail "--second-sides sweep,slots: expected 2 rows"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| .*, second sides in slots \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" ||
  fail "no row with the second sides in slots"
bad=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --second-sides heap 2>&1)
[ $? -ne 0 ] || fail "--second-sides heap should fail: $bad"

# The sort interval in turn (World::set_reorder_every_rebuilds, tested in BeadOrder.*): a row
# each, labelled, and a negative interval refused.
out=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --warmup-steps 5 \
  --reorders 1,0 2>&1) || fail "--reorders 1,0: exit $?: $out"
[ "$(grep -c '^| bench-drum100 | 2734 | 1 |' <<<"$out")" -eq 2 ] || fail "--reorders 1,0: expected 2 rows"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| .*, sorted every 1 builds \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" || fail "no row sorted at every build"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 \| .*, never sorted \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ % \|$' <<<"$out" || fail "no row never sorted"
bad=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --reorders -1 2>&1)
[ $? -ne 0 ] || fail "--reorders -1 should fail: $bad"

# Teams of one held to a CPU: a row per CPU, and the speed-ups against each and their mean.
cpu=$(taskset -pc $$ 2>/dev/null | sed -E 's/.*: *([0-9]+).*/\1/')
out=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1,2 --warmup-steps 5 \
  --one-thread-cpus "${cpu:-0}" 2>&1) || fail "--one-thread-cpus ${cpu:-0}: exit $?: $out"
echo "$out"
grep -Eq "^\| bench-drum100 \| 2734 \| 1 on cpu ${cpu:-0} \| [0-9.]+ \|" <<<"$out" || fail "no row for the thread held to CPU ${cpu:-0}"
grep -q "speed-up against 1 on cpu ${cpu:-0} (median)" <<<"$out" || fail "no speed-up table against the held thread"
grep -Eq '^\| bench-drum100 \| 2734 \| 2 \| 0\.3 \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| ([0-9]+|-) \|$' <<<"$out" ||
  fail "no speed-up row for 2 threads (with the round trip before it, or - on one CPU)"
# The rounds split by the CPUs' distance (bench/speedup_by_distance.awk), where two CPUs were
# there to measure it.
if grep -Eq '^\| bench-drum100 \| 2734 \| 2 \| 0\.3 \| .* \| [0-9]+ \|$' <<<"$out"; then
  split=$(awk -f "$src/bench/speedup_by_distance.awk" <<<"$out") || fail "speedup_by_distance.awk: exit $?: $split"
  echo "$split"
  grep -Eq '^\| bench-drum100 \| 2734 \| 2 \| 0\.3 \| [0-9]+ \| .* \| [0-9]+ \| .* \| 0 \|$|^\| bench-drum100 \| 2734 \| 2 \| 0\.3 \| [0-9]+ \| .* \| [0-9]+ \| .* \| [0-9]+ \|$' \
    <<<"$split" || fail "speedup_by_distance.awk: no row for the 2-thread team: $split"
fi
awk -f "$src/bench/speedup_by_distance.awk" <<<"no table" >/dev/null 2>&1 && fail "speedup_by_distance.awk: no table should fail"
# The team's waits: a row for the 2-thread team only, and the rates table still the only one of 13
# columns (what bench/peers/run_peers.sh, bench/paper_revolution.sh and bench/engine_table.sh read).
grep -q "waiting on each other, us per thread-step" <<<"$out" || fail "no table of the team's waits"
grep -Eq '^\| bench-drum100 \| 2734 \| 2 \| 0\.3 \| [0-9.]+ \| [0-9.]+ % \| ([0-9]+|-) \|$' <<<"$out" ||
  fail "no waits row for 2 threads (with the round trip before it, or - on one CPU)"
grep -Eq '^\| bench-drum100 \| 2734 \| 1 on cpu [0-9]+ \| 0\.3 \| [0-9.]+ \| [0-9.]+ % \|' <<<"$out" &&
  fail "a waits row for a team of one"
rates=$(awk -f "$src/bench/rates_rows.awk" <<<"$out" | wc -l)
[ "$rates" -eq 2 ] || fail "expected the 2 rows of the rates table to be the only ones of 13 columns, got $rates"
nocpu=$("$bench" "$src/bench/drum100.yaml" --settle 0.005 --steps 10 --repeats 1 --threads 1 --one-thread-cpus 100000 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "--one-thread-cpus 100000: exit $rc, expected 2 ($nocpu)"
grep -q "CPU 100000 is not among the CPUs" <<<"$nocpu" || fail "a CPU the process may not use: the message does not say so: $nocpu"

bad=$("$bench" "$src/bench/no-such-scene.yaml" 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "a missing scene: exit $rc, expected 2 ($bad)"
grep -q "no-such-scene.yaml" <<<"$bad" || fail "a missing scene: the message does not name the file: $bad"
echo "ok"
