#!/usr/bin/env bash
# Every public header (include/adrc/*.hpp), each in a translation unit of its
# own, compiled by Clang for the two firmware cores, as the LLVM embedded
# toolchain and clangd see them: --target=arm-none-eabi, C++17, the project's
# warnings (the adrc_warnings target of CMakeLists.txt) and -Werror, against
# Debian's newlib and libstdc++ for arm-none-eabi (the headers arm-none-eabi-g++
# uses for the same core). Zero diagnostics are required. Then one check that
# the fast-math guard (include/adrc/internal/ieee754_required.hpp) also stops
# a -ffast-math build for each core. The Cortex-M4F runs twice: as shipped and
# with ADRC_PORTABLE_FLOAT_PATH=1. Run by scripts/test.sh; takes seconds.
# Needs clang, gcc-arm-none-eabi, libnewlib-arm-none-eabi and
# libstdc++-arm-none-eabi-newlib (scripts/deps.sh installs them).
# Usage: bash scripts/clang-cross-headers.sh     (from anywhere)
#   CLANGXX=<clang++>   the compiler (default: clang++-14, else clang++)
set -euo pipefail
cd "$(dirname "$0")/.."

clangxx=${CLANGXX:-$(command -v clang++-14 || command -v clang++)}
# The project's warnings, read from the adrc_warnings target, plus -Werror.
read -r -a warnings <<<"$(sed -n '/target_compile_options(adrc_warnings INTERFACE/,/)/p' CMakeLists.txt |
  grep -o -- '-W[A-Za-z0-9=-]*' | tr '\n' ' ')"
if [ ${#warnings[@]} -lt 3 ]; then
  echo "clang-cross-headers: no warning flags found in CMakeLists.txt (adrc_warnings)" >&2
  exit 1
fi
[[ " ${warnings[*]} " == *" -Werror "* ]] || warnings+=(-Werror)

# arm-none-eabi-g++'s include directories for these CPU flags, without GCC's
# own (lib/gcc/.../include, include-fixed): Clang brings its own of those
# (stddef.h, stdint.h, arm_acle.h). Printed as -isystem arguments.
arm_includes() {
  echo | arm-none-eabi-g++ "$@" -xc++ -E -v - 2>&1 |
    sed -n '/#include <...> search starts here:/,/End of search list./p' |
    grep '^ ' | while read -r dir; do realpath "$dir"; done | grep -v '/lib/gcc/' |
    while read -r dir; do printf -- '-isystem\n%s\n' "$dir"; done
}

# m4f-portable: the Cortex-M4F with ADRC_PORTABLE_FLOAT_PATH=1 (the float
# fast path without its inline assembly, internal/vfp_block.hpp).
cores=(m4f m0plus m4f-portable)
declare -A cpu_flags=(
  [m4f]="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
  [m0plus]="-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft"
  [m4f-portable]="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
)
declare -A core_defines=(
  [m4f]=""
  [m0plus]=""
  [m4f-portable]="-DADRC_PORTABLE_FLOAT_PATH=1"
)
mapfile -t headers < <(cd include && ls adrc/*.hpp)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
checked=0
failures=0
for core in "${cores[@]}"; do
  read -r -a cpu <<<"${cpu_flags[$core]}"
  mapfile -t includes < <(arm_includes "${cpu[@]}")
  if [ ${#includes[@]} -lt 4 ]; then
    echo "clang-cross-headers: no arm-none-eabi libstdc++/newlib include directories for $core" >&2
    exit 1
  fi
  read -r -a defines <<<"${core_defines[$core]}"
  flags=(--target=arm-none-eabi "${cpu[@]}" "${defines[@]}" -std=c++17 -fsyntax-only -nostdlibinc "${includes[@]}"
         -Iinclude "${warnings[@]}")
  for header in "${headers[@]}"; do
    unit="$work/$core-${header//\//_}.cpp"
    printf '#include "%s"\n' "$header" >"$unit"
    out="$work/out.txt"
    checked=$((checked + 1))
    if ! "$clangxx" "${flags[@]}" "$unit" >"$out" 2>&1 || [ -s "$out" ]; then
      echo "--- $core: $header"
      cat "$out"
      failures=$((failures + 1))
    fi
  done
  # The guard: a -ffast-math unit for this core must stop with its message.
  unit="$work/$core-fast-math.cpp"
  printf '#include "adrc/adrc.hpp"\n' >"$unit"
  checked=$((checked + 1))
  if "$clangxx" "${flags[@]}" -ffast-math -Wfatal-errors "$unit" >"$out" 2>&1 ||
     ! grep -q 'adrc needs IEEE 754 NaN and infinity semantics' "$out"; then
    echo "--- $core: adrc/adrc.hpp with -ffast-math was not refused with the library's message"
    cat "$out"
    failures=$((failures + 1))
  fi
done

echo "clang cross headers ($("$clangxx" --version | head -1)): ${#headers[@]} headers x ${#cores[@]} cores" \
     "(${cores[*]}) and the fast-math guard, ${checked} checks, ${failures} failed; flags ${warnings[*]}"
[ "$failures" -eq 0 ]
