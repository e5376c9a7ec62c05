#!/bin/bash
# "Same physics while faster" (issue 5): scene (a), drum100, several seeds per code; each run
# settles, rotates 3 revolutions (18.2 s at 10 rpm) and is analysed alike by `tumble analyze`
# (grid 20, index class small). Prints per-seed GSI, FLSI, RLSI and DAR, and per code the mean
# and the sample standard deviation, then the difference of the means against the spreads:
# once for the end state (one instant) and once averaged over the third revolution (a frame
# every 0.5 s: Tumble's snapshots, LIGGGHTS's dump-rev3-frames), where one instant's
# fluctuation of the free surface no longer decides the angle.
# Usage: bench/peers/same_physics.sh [--seeds 1,2,3] [--jobs 2] [--only tumble|liggghts]
#        [--contact 'MAP' --tag NAME]   (Tumble runs with `contact: {MAP}` added to the scene, e.g.
#        'cdt_lever: effective_radius, cdt_normal_force: elastic, cdt_clamp: false' for LIGGGHTS's
#        CDT; work and results go under the tag)
#        [--rotation 'MAP' --tag NAME]  (keys added to Tumble's `rotation:` map, e.g.
#        'reset_wall_history: true' to drop the wall histories at the start as LIGGGHTS does)
# Runs use 1 core each; --jobs runs that many at once. Logs and results under
# bench/peers/work/same/; the table also goes to bench/peers/results/same-physics-<date>.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
seeds=1,2,3; jobs=2; only=""; contact=""; rotation=""; tag=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --contact) contact=$2; shift 2 ;;
    --rotation) rotation=$2; shift 2 ;;
    --tag) tag=$2; shift 2 ;;
    -h|--help) sed -n 2,9p "$0"; exit 0 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
tumble=build/app/tumble
[ -x $tumble ] || { echo "build Tumble first (scripts/build.sh)" >&2; exit 2; }
[ -z "$contact$rotation" ] || [ -n "$tag" ] || { echo "--contact and --rotation need a --tag" >&2; exit 2; }
W=bench/peers/work/same${tag:+-$tag}; mkdir -p $W bench/peers/results
cp $tumble $W/tumble; tumble=$W/tumble
IFS=, read -ra S <<< "$seeds"
gen=bench/peers/gen_peer.py
read -r mdir diam depth < <(python3 $gen mesh-args drum100)
[ -f "$mdir/shell.stl" ] || $tumble mesh drum --diameter "$diam" --depth "$depth" --segments 128 --format stl --out "$mdir" >&2

run_tumble() {  # seed
  local d=$W/tumble-s$1
  rm -rf "$d"; mkdir -p $W/scenes
  sed -e "s/^seed: .*/seed: $1/" -e "s#include: ../scenes/#include: $PWD/scenes/#" bench/drum100.yaml > $W/scenes/drum100-s$1.yaml
  printf 'output: {snapshot_interval_s: 0.5, vtk: false, contacts: false}\n' >> $W/scenes/drum100-s$1.yaml
  [ -z "$contact" ] || printf 'contact: {%s}\n' "$contact" >> $W/scenes/drum100-s$1.yaml
  [ -z "$rotation" ] || sed -i "s/^rotation: {\(.*\)}/rotation: {\1, $rotation}/" $W/scenes/drum100-s$1.yaml
  OMP_NUM_THREADS=1 $tumble run $W/scenes/drum100-s$1.yaml --threads 1 --out "$d" > $W/tumble-s$1.log 2>&1
  $tumble analyze --json "$d/snapshots/$(ls "$d/snapshots" | tail -1)" --out "$d/analysis" > $W/tumble-s$1.json
  $tumble analyze "$d" --out "$d/analysis-all" > /dev/null   # indices.csv: one row per snapshot
}
run_liggghts() {  # seed
  local d=$W/liggghts-s$1
  python3 $gen work drum100 --seed "$1" --out "$d" > /dev/null
  OMP_NUM_THREADS=1 liggghts -in bench/peers/in.drum100 -var dump 1 -var steps 0 -var work "$d" -log $W/liggghts-s$1.log > $W/liggghts-s$1.screen 2>&1
  $tumble analyze --json "$d/dump-3rev.liggghts" --drum-diameter 0.1 --drum-depth 0.015 \
    --class 1:large:0.003 --class 2:small:0.002 --index-class small --out "$d/analysis" > $W/liggghts-s$1.json
  $tumble analyze "$d/dump-rev3-frames.liggghts" --drum-diameter 0.1 --drum-depth 0.015 \
    --timestep "$(awk '/^timestep/{print $2}' bench/peers/in.drum100)" \
    --class 1:large:0.003 --class 2:small:0.002 --index-class small --out "$d/analysis-rev3" > /dev/null
}
tasks=()
for s in "${S[@]}"; do
  [ "$only" = liggghts ] || tasks+=("tumble $s")
  [ "$only" = tumble ] || tasks+=("liggghts $s")
done
running=0
for t in "${tasks[@]}"; do
  set -- $t
  ( start=$(date +%s); run_$1 "$2" && echo "# $1 seed $2 done in $(( $(date +%s) - start )) s" >&2 || echo "# $1 seed $2 FAILED" >&2 ) &
  running=$((running + 1))
  if [ $running -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
done
wait
python3 - "$W" "${S[@]}" <<'PY' | tee bench/peers/results/same-physics-$(date +%Y-%m-%d)${tag:+-$tag}.md
import json, os, statistics, sys
w, seeds = sys.argv[1], sys.argv[2:]
keys = ["GSI", "FLSI", "RLSI", "DAR_deg"]

def summary(vals, keys):
    """Per code mean +- sample sd over seeds, then |difference of means| / larger sd."""
    print("\n| | " + " | ".join(keys) + " |\n|---|" + "---|" * len(keys))
    for code, v in vals.items():
        cols = list(zip(*v))
        print("| %s mean +- sd (%d seeds) | " % (code, len(v)) + " | ".join(
            "%.3f +- %.3f" % (statistics.mean(c), statistics.stdev(c) if len(c) > 1 else float("nan")) for c in cols) + " |")
    if len(vals) == 2:
        a, b = (list(zip(*vals[c])) for c in ("tumble", "liggghts"))
        print("| difference of means / larger sd | " + " | ".join(
            "%.2f" % (abs(statistics.mean(x) - statistics.mean(y)) / max(statistics.stdev(x), statistics.stdev(y)))
            if len(x) > 1 and len(y) > 1 else "n/a" for x, y in zip(a, b)) + " |")

print("| code | seed | GSI | FLSI | RLSI | DAR (deg) |\n|---|---|---|---|---|---|")
vals = {}
for code in ("tumble", "liggghts"):
    for s in seeds:
        f = os.path.join(w, "%s-s%s.json" % (code, s))
        if not os.path.exists(f) or os.path.getsize(f) == 0:
            continue
        j = json.load(open(f))
        vals.setdefault(code, []).append([j[k] for k in keys])
        print("| %s | %s | %s |" % (code, s, " | ".join("%.3f" % j[k] if k != "DAR_deg" else "%.1f" % j[k] for k in keys)))
summary(vals, keys)

# Averages over the third revolution (rotation 12 to 18 s at 10 rpm).
import csv
cols = ["GSI", "FLSI", "RLSI", "DAR_deg"]
def third_rev(code, s):
    if code == "tumble":
        f = os.path.join(w, "tumble-s%s" % s, "analysis-all", "indices.csv")
        keep = lambda r: float(r["rotation_time_s"]) >= 12.0 - 1e-6
    else:
        f = os.path.join(w, "liggghts-s%s" % s, "analysis-rev3", "indices.csv")
        keep = lambda r: True  # every frame of dump-rev3-frames is in the third revolution
    if not os.path.exists(f):
        return None
    rows = [r for r in csv.DictReader(open(f)) if keep(r)]
    return (len(rows), [statistics.mean(float(r[c]) for r in rows) for c in cols]) if rows else None
print("\nAveraged over the third revolution (frames every 0.5 s):\n")
print("| code | seed | frames | GSI | FLSI | RLSI | DAR (deg) |\n|---|---|---|---|---|---|---|")
avg = {}
for code in ("tumble", "liggghts"):
    for s in seeds:
        r = third_rev(code, s)
        if r is None:
            continue
        avg.setdefault(code, []).append(r[1])
        print("| %s | %s | %d | %s |" % (code, s, r[0], " | ".join("%.3f" % v if c != "DAR_deg" else "%.2f" % v for c, v in zip(cols, r[1]))))
summary(avg, cols)
PY
