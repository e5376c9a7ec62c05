#!/usr/bin/env bash
# Soak run for docs/reliability.md: 10^6 rotating steps of the 100 mm bed; samples the
# process's resident memory every 10 s; prints beads lost, the kinetic-energy range of the
# rotating phase and the memory samples. Usage: bench/soak.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-runs/soak100}
rm -rf "$OUT"; mkdir -p "$OUT"
./build/app/tumble run bench/soak100.yaml --out "$OUT" 2> "$OUT/stderr.txt" &
PID=$!
echo "elapsed_s,rss_kib" > "$OUT/memory.csv"
START=$(date +%s)
while kill -0 "$PID" 2>/dev/null; do
  RSS=$(awk '/VmRSS/ {print $2}' /proc/$PID/status 2>/dev/null || echo "")
  [ -n "$RSS" ] && echo "$(( $(date +%s) - START )),$RSS" >> "$OUT/memory.csv"
  sleep 10
done
wait "$PID"
echo "exit status $?"
tail -1 "$OUT/run.log"
awk -F, 'NR > 1 && $2 > 0 { if (min == "" || $4 < min) min = $4; if ($4 > max) max = $4; lost = $10; steps++ }
         END { printf "rotating rows %d, kinetic energy min %.4g J max %.4g J, beads lost %s\n", steps, min, max, lost }' "$OUT/timeseries.csv"
awk -F, 'NR == 2 { first = $2 } NR > 1 { last = $2; if ($2 > max) max = $2 } END { printf "RSS first %d KiB, last %d KiB, max %d KiB\n", first, last, max }' "$OUT/memory.csv"
