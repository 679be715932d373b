# Cortex-M7 with double-precision FPU (STM32F7 / H7): ARMv7E-M, DSP extension,
# FPv5 with 16 double registers, so float and double run in hardware.
set(ADRC_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard")
set(ADRC_TARGET_CORE m7)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake")
