#!/usr/bin/env bash
# Runs every test of the project: host (GoogleTest, GCC), host with Clang 14
# under ASan+UBSan (preset host-sanitize, which is also the Clang build at
# -Werror: the preset host-clang, the same without sanitizers, is not run
# again), the firmware tests on QEMU for Cortex-M4F, Cortex-M0+, Cortex-M3,
# Cortex-M7, Cortex-M33 and RV32IMAC,
# every public header through Clang for both cores
# (scripts/clang-cross-headers.sh), the fuzz targets and static analysis
# (scripts/extra-checks.sh), then builds and runs the benchmarks once.
# Installs missing Debian packages first (scripts/deps.sh).
# Usage: bash scripts/test.sh            (from the repository root)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh

presets=(host host-sanitize m4f m0plus m3 m7 m33 rv32)
summary=()
status=0
for preset in "${presets[@]}"; do
  echo "=== workflow preset: $preset ==="
  log="build/test-$preset.log"
  mkdir -p build
  start=$SECONDS
  if cmake --workflow --preset "$preset" 2>&1 | tee "$log"; then
    summary+=("$preset: $(grep -E '[0-9]+% tests passed' "$log" | tail -1) ($((SECONDS - start)) s)")
  else
    # A failed build has no ctest summary: no match must not end the script (set -e).
    summary+=("$preset: FAILED ($({ grep -E '[0-9]+% tests passed' "$log" || true; } | tail -1)) ($((SECONDS - start)) s)")
    status=1
  fi
done

echo "=== clang cross headers (every public header, Clang --target=arm-none-eabi, both cores, the M4F also portable) ==="
start=$SECONDS
if bash scripts/clang-cross-headers.sh 2>&1 | tee build/test-clang-cross-headers.log; then
  summary+=("clang cross headers: $(tail -1 build/test-clang-cross-headers.log | grep -o '[0-9]* checks, [0-9]* failed') ($((SECONDS - start)) s)")
else
  summary+=("clang cross headers: FAILED (build/test-clang-cross-headers.log) ($((SECONDS - start)) s)")
  status=1
fi

echo "=== extra checks (fuzzing, clang-tidy, cppcheck: docs/reliability.md) ==="
start=$SECONDS
# 30 s per fuzz target here (the CI budget; 60 s by default in extra-checks.sh).
if ADRC_FUZZ_SECONDS="${ADRC_FUZZ_SECONDS:-30}" bash scripts/extra-checks.sh; then
  summary+=("extra checks: ok ($((SECONDS - start)) s)")
else
  summary+=("extra checks: FAILED ($((SECONDS - start)) s)")
  status=1
fi

# The benchmarks are not tests (they assert no timing): built and run once so
# that they cannot rot; the table lands in build/bench/benchmarks.md.
echo "=== benchmarks (workflow preset bench: docs/benchmarks.md) ==="
start=$SECONDS
if cmake --workflow --preset bench >build/test-bench.log 2>&1; then
  grep -h '^BENCH ' build/bench/bench/results/{m4f,m0plus,m3,m7,m33,rv32}{,_Os}.txt
  summary+=("bench: ran, table in build/bench/benchmarks.md ($((SECONDS - start)) s)")
else
  tail -30 build/test-bench.log
  summary+=("bench: FAILED (build/test-bench.log) ($((SECONDS - start)) s)")
  status=1
fi

echo "=== summary ($SECONDS s in all) ==="
printf '%s\n' "${summary[@]}"
exit $status
