#!/bin/bash
# The paper's 2-minute bi-size 1/8 0B run (36,088 beads, 3 rpm), projected from one measured
# revolution (issue 5): bench_engine settles the bed (not timed), runs 500 warm-up steps, then
# times one whole revolution (20 s at 3 rpm = 418,981 steps of 4.7735e-5 s) on THREADS threads
# (default 2), and the 2 minutes (2,513,886 steps) are projected from that rate.
# Usage: bench/paper_revolution.sh [THREADS [SKIN_MM]]   Log: bench/results/paper-revolution-*.txt
# SKIN_MM: one uniform Verlet skin instead of the scene's per-bead skins (engine/BeadSkins.hpp);
# it changes the candidates and the list builds only.
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
skin=()
[ -n "${2:-}" ] && skin=(--skins-mm "$2")
bench=build/bench/bench_engine
[ -x $bench ] || { echo "build first: scripts/build.sh" >&2; exit 2; }
mkdir -p bench/results
log=bench/results/paper-revolution-$(date +%Y%m%d-%H%M).txt
start=$(date +%s)
OMP_NUM_THREADS=$threads $bench bench/paper-bisize-8-0B.yaml --steps 418981 --repeats 1 --threads "$threads" "${skin[@]}" | tee "$log"
rate=$(awk -v col=5 -f bench/rates_rows.awk "$log" | tail -1)
awk -v r="$rate" -v t="$threads" -v s="${2:+, skin $2 mm}" -v w="$(( $(date +%s) - start ))" 'BEGIN {
  steps = 120 / 4.7735e-5; ps = steps * 36088; h = ps / (r * 1e6) / 3600;
  printf "# one revolution measured at %.3f M particle-steps/s on %d threads (whole command %d s)%s\n", r, t, w, s;
  printf "# projection: 120 s = %.0f steps x 36,088 beads = %.3g particle-steps -> %.2f hours\n", steps, ps, h }' | tee -a "$log"
