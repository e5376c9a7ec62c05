#!/bin/sh
# Regenerates the shipped drum meshes (millimetres; load with metres_per_unit = 0.001).
# Usage: assets/generate-drums.sh [path/to/tumble]   (default: build/app/tumble)
set -eu
tumble=${1:-build/app/tumble}
here=$(cd "$(dirname "$0")" && pwd)
drum300() { "$tumble" mesh drum --diameter 300 --depth 42 --segments 128 --format stl "$@"; }
drum300 --out "$here/drum300/0B"
drum300 --baffles 4 --baffle-height 15 --baffle-thickness 2 --out "$here/drum300/4SB"
drum300 --baffles 4 --baffle-height 40 --baffle-thickness 2 --out "$here/drum300/4LB"
drum300 --baffles 8 --baffle-height 15 --baffle-thickness 2 --out "$here/drum300/8SB"
drum300 --baffles 8 --baffle-height 40 --baffle-thickness 2 --out "$here/drum300/8LB"
"$tumble" mesh drum --diameter 100 --depth 15 --segments 128 --format stl --out "$here/drum100"
