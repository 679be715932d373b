#!/usr/bin/env bash
# The main demo: builds everything, tunes the paper's design, runs the
# closed-loop firmware under QEMU on both cores (checked against the host's
# double-precision reference, with the CPU load per tick), and ends with the
# paper's experiments regenerated: a table per experiment and the figures.
# Installs missing Debian packages first.
# Usage: bash scripts/demo.sh            (from the repository root)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh

echo "=== building the host tools (preset host) ==="
cmake --preset host >/dev/null
cmake --build --preset host

echo "=== adrc tune: the paper's first-order design ==="
build/host/sim/tools/adrc tune --order 1 --tsettle 1 --g 10 --b0 1 --h 0.001

for preset in m4f m0plus; do
  echo "=== firmware on QEMU: $preset ==="
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  bash "build/$preset/boards/demo.sh"
done

echo "=== the paper's experiments and figures ==="
bash sim/experiments/paper_figures.sh build/host
