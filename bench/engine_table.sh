#!/bin/bash
# The engine table of docs/performance.md: bench_engine on every benchmark scene, 1 and 2
# threads alternating, with the peak resident memory of each process (getrusage).
# Usage: bench/engine_table.sh [SCENE:STEPS ...]   (default: all scenes, the doc's step counts)
# Prints the bench_engine table rows and one memory line per scene; logs in bench/results/.
set -euo pipefail
cd "$(dirname "$0")/.."
bench=build/bench/bench_engine
[ -x $bench ] || { echo "build first: scripts/build.sh" >&2; exit 2; }
list=("$@")
((${#list[@]})) || list=(drum100:5000 drum200:2000 paper-bisize-8-0B:1000 paper-bisize-8-8LB:1000 paper-bidensity-4-0B:300)
mkdir -p bench/results
for item in "${list[@]}"; do
  scene=${item%%:*}; steps=${item##*:}
  log=bench/results/engine-$scene-$(date +%Y%m%d-%H%M).txt
  $bench bench/$scene.yaml --steps "$steps" --repeats 3 --threads 1,2 > "$log" 2>&1 \
    || { echo "$scene failed, see $log" >&2; continue; }
  awk -f bench/rates_rows.awk "$log"
  grep -E '^# (peak|bench|.*beads, dt)' "$log" | sed "s/^/$scene /"
done
