# Cortex-M33 with single-precision FPU and the DSP extension (STM32U5 / L5 /
# H5, RP2350): ARMv8-M Mainline; GCC's cortex-m33 includes +dsp.
set(ADRC_CPU_FLAGS "-mcpu=cortex-m33 -mfpu=fpv5-sp-d16 -mfloat-abi=hard")
set(ADRC_TARGET_CORE m33)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake")
