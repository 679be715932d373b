# RISC-V RV32IMAC (ESP32-C3 / C6, RP2350's Hazard3, GD32VF103, CH32V): integer,
# multiply (mul, mulh: 32x32 -> 64 in two instructions), atomics,
# compressed; no FPU (float and double in libgcc's soft-float).
set(ADRC_CPU_FLAGS "-march=rv32imac -mabi=ilp32")
set(ADRC_TARGET_CORE rv32)
include("${CMAKE_CURRENT_LIST_DIR}/riscv64-unknown-elf.cmake")
