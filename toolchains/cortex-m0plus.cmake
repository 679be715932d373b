# Cortex-M0+ (RP2040): ARMv6-M, no FPU, no 32x32->64 multiply instruction.
set(ADRC_CPU_FLAGS "-mcpu=cortex-m0plus -mfloat-abi=soft")
set(ADRC_TARGET_CORE m0plus)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake")
