#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, run the
# quickstart scene, write its layer images and print its indices.
# Output: runs/quickstart/ (snapshots, time series, VTK), layers.png, front.png, analysis/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
OUT=${OUT:-runs/quickstart}
rm -rf "$OUT"
./build/app/tumble run scenes/quickstart.yaml --out "$OUT"
./build/app/tumble render "$OUT" --layer all --out "$OUT/layers.png"
./build/app/tumble render "$OUT" --layer front --out "$OUT/front.png"
./build/app/tumble analyze "$OUT" --out "$OUT/analysis"
echo
echo "quickstart done: $OUT/layers.png (front, centre, rear layers), $OUT/analysis/ (indices.csv, summary.json, plots)"
