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
#        [--liggghts-start --tag NAME]  (Tumble starts from LIGGGHTS's start lattice of the same
#        seed, gen_peer.py's start.snapshot.txt, by `fill: {from_snapshot: ...}`)
# Runs use 1 core each; --jobs runs that many at once. Logs and results under
# bench/peers/work/same[-TAG]/; the table (bench/peers/same_physics_table.py, which also pools
# runs of several folders and days) goes to bench/peers/results/same-physics-<date>[-TAG].md,
# the per-seed values to the .csv beside it.
set -euo pipefail
cd "$(dirname "$0")/../.."
seeds=1,2,3; jobs=2; only=""; contact=""; rotation=""; tag=""; liggghts_start=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --contact) contact=$2; shift 2 ;;
    --rotation) rotation=$2; shift 2 ;;
    --tag) tag=$2; shift 2 ;;
    --liggghts-start) liggghts_start=1; shift ;;
    -h|--help) sed -n 2,19p "$0"; exit 0 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
tumble=build/app/tumble
[ -x $tumble ] || { echo "build Tumble first (scripts/build.sh)" >&2; exit 2; }
[ -z "$contact$rotation$liggghts_start" ] || [ -n "$tag" ] || { echo "--contact, --rotation and --liggghts-start need a --tag" >&2; exit 2; }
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
  if [ -n "$liggghts_start" ]; then
    python3 $gen work drum100 --seed "$1" --out "$W/lattice-s$1" > /dev/null
    sed -i "s#^fill: .*#fill: {from_snapshot: $PWD/$W/lattice-s$1/start.snapshot.txt}#" $W/scenes/drum100-s$1.yaml
  fi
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
# The table (bench/peers/same_physics_table.py): this run's seeds, both codes where run.
sources=()
ls $W/tumble-s*.json > /dev/null 2>&1 && sources+=("Tumble${tag:+ ($tag)}=tumble@$W")
ls $W/liggghts-s*.json > /dev/null 2>&1 && sources+=("LIGGGHTS=liggghts@$W")
python3 bench/peers/same_physics_table.py "${sources[@]}" --csv bench/peers/results/same-physics-$(date +%Y-%m-%d)${tag:+-$tag}.csv |
  tee bench/peers/results/same-physics-$(date +%Y-%m-%d)${tag:+-$tag}.md
