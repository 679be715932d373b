#!/usr/bin/env bash
# Regenerates every figure of the paper (docs/paper-reproduction.md) for both
# orders: builds paper_data, writes the CSV data, draws PNG and SVG with
# matplotlib, then prints a table per experiment (overshoot, 2 % settling
# time, integrated absolute error per controller and arithmetic) and the
# paths of the figures.
#
# Usage: bash sim/experiments/paper_figures.sh <build-dir> [--out DIR] [--no-build] [--update-docs]
#   <build-dir>    a configured host build tree (e.g. build/host)
#   --out DIR      where data/ and figures/ go (default: <build-dir>/paper)
#   --no-build     use the paper_data already built in <build-dir>
#   --update-docs  also copy the PNGs to docs/figures/ (the committed copies)
set -euo pipefail

usage() { sed -n '8,12p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 1 ] || usage
build_dir=$1; shift
out_dir=$build_dir/paper
build=1
update_docs=0
while [ $# -gt 0 ]; do
  case $1 in
    --out) [ $# -ge 2 ] || usage; out_dir=$2; shift 2 ;;
    --no-build) build=0; shift ;;
    --update-docs) update_docs=1; shift ;;
    *) echo "paper_figures.sh: unknown argument '$1'" >&2; usage ;;
  esac
done

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
python=/usr/bin/python3  # Debian's, with python3-matplotlib (the first python3 on PATH may lack it)
if ! "$python" -c 'import matplotlib, numpy' 2>/dev/null; then
  echo "paper_figures.sh: $python cannot import matplotlib and numpy; install them:" >&2
  echo "  sudo apt-get install -y python3-matplotlib python3-numpy" >&2
  exit 1
fi

if [ "$build" = 1 ]; then
  cmake --build "$build_dir" --target paper_data >/dev/null
fi
paper_data=$build_dir/sim/experiments/paper_data
[ -x "$paper_data" ] || { echo "paper_figures.sh: $paper_data not built" >&2; exit 1; }

mkdir -p "$out_dir/data" "$out_dir/figures"
"$paper_data" "$out_dir/data"
"$python" "$here/plot_paper.py" "$out_dir/data" "$out_dir/figures" --dpi 100 > "$out_dir/figures.txt"

if [ "$update_docs" = 1 ]; then
  mkdir -p "$repo/docs/figures"
  cp "$out_dir"/figures/*.png "$repo/docs/figures/"
  echo "copied $(ls "$out_dir"/figures/*.png | wc -l) PNG files to docs/figures/"
fi

echo
cat "$out_dir/data/summary.txt"
echo
echo "Figures (PNG and SVG):"
sed 's/^/  /' "$out_dir/figures.txt"
