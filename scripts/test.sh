#!/usr/bin/env bash
# Runs every test of the project: host (GoogleTest), host under ASan+UBSan,
# and the firmware tests on QEMU for Cortex-M4F and Cortex-M0+.
# Installs missing Debian packages first (scripts/deps.sh).
# Usage: bash scripts/test.sh            (from the repository root)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh

presets=(host host-sanitize m4f m0plus)
summary=()
status=0
for preset in "${presets[@]}"; do
  echo "=== workflow preset: $preset ==="
  log="build/test-$preset.log"
  mkdir -p build
  if cmake --workflow --preset "$preset" 2>&1 | tee "$log"; then
    summary+=("$preset: $(grep -E '[0-9]+% tests passed' "$log" | tail -1)")
  else
    summary+=("$preset: FAILED ($(grep -E '[0-9]+% tests passed' "$log" | tail -1))")
    status=1
  fi
done

if [ -x scripts/extra-checks.sh ]; then
  echo "=== extra checks (static analysis, fuzzing, benchmarks) ==="
  if bash scripts/extra-checks.sh; then summary+=("extra checks: ok"); else summary+=("extra checks: FAILED"); status=1; fi
fi

echo "=== summary ==="
printf '%s\n' "${summary[@]}"
exit $status
