#!/usr/bin/env bash
# Regenerates the accuracy map of docs/fixed-point.md: builds accuracy_map,
# runs the figure's grid (wo h from 1e-5 to 1: about 14 minutes, one core),
# draws the figure.
#
# Usage: bash sim/experiments/accuracy_map.sh <build-dir> [--update-docs]
#   <build-dir>    a configured host build tree (e.g. build/host)
#   --update-docs  also copy the figure to docs/figures/accuracy_map.png
set -euo pipefail
[ $# -ge 1 ] || { sed -n '6,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
build_dir=$1
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
cmake --build "$build_dir" --target accuracy_map >/dev/null
mkdir -p "$build_dir/accuracy"
"$build_dir/sim/experiments/accuracy_map" --full >"$build_dir/accuracy/accuracy_map.csv"
/usr/bin/python3 "$here/plot_accuracy_map.py" "$build_dir/accuracy/accuracy_map.csv" "$build_dir/accuracy/accuracy_map.png"
if [ "${2:-}" = --update-docs ]; then
  cp "$build_dir/accuracy/accuracy_map.png" "$repo/docs/figures/accuracy_map.png"
  cp "$build_dir/accuracy/accuracy_map.csv" "$repo/docs/figures/accuracy_map.csv"
fi
