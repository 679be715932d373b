#!/usr/bin/env bash
# Installs the Debian packages the project needs, when any is missing.
# As root it runs apt-get; otherwise it prints the exact command and fails.
# Usage: scripts/deps.sh   (sourced by scripts/demo.sh and scripts/test.sh)
set -euo pipefail

ADRC_PACKAGES=(
  cmake g++ make git clang clang-tidy cppcheck libclang-rt-14-dev
  libgtest-dev libbenchmark-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi
  libstdc++-arm-none-eabi-dev gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf
  qemu-system-arm qemu-system-misc python3 python3-matplotlib python3-numpy python3-scipy python3-sympy python3-yaml doxygen
)

missing=()
for pkg in "${ADRC_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

install_line="apt-get update && apt-get install -y ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "adrc: missing Debian packages. Run as root:" >&2
  echo "  sudo sh -c '$install_line'" >&2
  exit 1
fi
echo "adrc: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q "${missing[@]}"
