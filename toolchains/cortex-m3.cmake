# Cortex-M3 (STM32F1 / F2): ARMv7-M, no FPU, no DSP extension, but
# SMULL/SMLAL (32x32->64 multiply) and hardware division.
set(ADRC_CPU_FLAGS "-mcpu=cortex-m3 -mfloat-abi=soft")
set(ADRC_TARGET_CORE m3)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake")
