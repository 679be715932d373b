#!/usr/bin/env bash
# Re-runs the benchmarks and prints the table (build/bench/benchmarks.md).
#   bash bench/run.sh           everything, as `cmake --workflow --preset bench`
#   bash bench/run.sh --quick   only the firmware (every core, QEMU) and the
#                               table; host results from the last full run
# Builds with JOBS parallel jobs (default 1). From any directory.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-1}"
if [ ! -f build/bench/CMakeCache.txt ]; then
  cmake --preset bench >/dev/null
fi
if [ "${1:-}" = "--quick" ]; then
  targets=()
  for core in m4f m0plus m3 m7 m33 rv32; do targets+=("adrc_bench_firmware_$core" "adrc_bench_firmware_${core}_Os"); done
  targets+=(adrc_bench_firmware_m4f_O2_portable adrc_bench_firmware_m4f_Os_portable)
  cmake --build build/bench -j "$jobs" --target "${targets[@]}" adrc_bench_table
  ctest --test-dir build/bench -R '^bench_(firmware_.*|table)$' -FS bench_results --output-on-failure >/dev/null
else
  cmake --build build/bench -j "$jobs"
  ctest --test-dir build/bench --output-on-failure >/dev/null
fi
grep -h '^BENCH ' build/bench/bench/results/{m4f,m0plus,m3,m7,m33,rv32}{,_Os}.txt
echo
cat build/bench/benchmarks.md
