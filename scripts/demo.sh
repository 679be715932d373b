#!/usr/bin/env bash
# The main demo: builds everything, runs the paper's experiments with the
# runtime controllers, regenerates the figures, and runs the closed-loop
# firmware under QEMU. Installs missing Debian packages first.
# Usage: bash scripts/demo.sh            (from the repository root)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh

echo "=== building the host tools (preset host) ==="
cmake --preset host >/dev/null
cmake --build --preset host

adrc_tool=build/host/sim/tools/adrc
if [ -x "$adrc_tool" ]; then
  echo "=== adrc tune: the paper's first-order design ==="
  "$adrc_tool" tune --order 1 --tsettle 1 --g 10 --b0 1 --h 0.001
fi
if [ -x sim/experiments/paper_figures.sh ]; then
  echo "=== the paper's experiments and figures ==="
  bash sim/experiments/paper_figures.sh build/host
fi

for preset in m4f m0plus; do
  echo "=== firmware on QEMU: $preset ==="
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  if [ -x "build/$preset/boards/demo.sh" ]; then
    bash "build/$preset/boards/demo.sh"
  else
    ctest --preset "$preset"
  fi
done
