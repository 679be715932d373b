# Cortex-M4F with single-precision FPU (STM32F4, e.g. STM32F405).
set(ADRC_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(ADRC_TARGET_CORE m4f)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake")
