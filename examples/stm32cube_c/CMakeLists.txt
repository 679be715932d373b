# An STM32CubeMX-style C project (STM32F405, Cortex-M4F) that runs an ADRC
# through the C API (adrc/adrc.h, target adrc::c) from a timer interrupt.
#
# In a CubeMX-generated CMake project the five marked lines are what you add
# or change.
# Here the HAL, the start-up file and the linker script that CubeMX would
# generate are small stand-ins under stub/ (declared HAL names with empty
# bodies, a C vector table, a linker script for the F405's memory), so that
# the project builds and links without the STM32Cube firmware package; with
# CubeMX, drop stub/ and keep its own Drivers/, startup_stm32f405xx.s and
# STM32F405RGTX_FLASH.ld.
#
#   cmake -S examples/stm32cube_c -B build/stm32cube_c \
#         -DCMAKE_TOOLCHAIN_FILE=toolchains/cortex-m4f.cmake && cmake --build build/stm32cube_c
cmake_minimum_required(VERSION 3.22)
project(stm32cube_c C CXX ASM)                                  # <- 0: CXX too: adrc::c is compiled C++

set(ADRC_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." CACHE PATH "The adrc checkout")
add_subdirectory(${ADRC_DIR} adrc)                              # <- 1: the library

# Core/Src/loop_sets.{h,cpp}: the coefficient sets made at build time by
#   adrc tune --order 1 --tsettle 0.5 --g 10 --b0 5 --h 0.001 --umin 0 --umax 1 \
#             --emit c --name loop_sets --out-dir Core/Src
# (rerun it after changing the design; loop_sets.cpp is C++17, compiled by
# the C++ compiler of adrc::c).
add_executable(stm32cube_c
  Core/Src/main.c
  Core/Src/loop_sets.cpp                                        # <- 4: the sets made at build time
  stub/Src/stm32f4xx_hal_stub.c
  stub/Src/startup_stm32f405xx.c)
target_include_directories(stm32cube_c PRIVATE Core/Inc Core/Src stub/Inc)
target_link_libraries(stm32cube_c PRIVATE adrc::c)              # <- 2: the C API
# <- 3: the C API needs no C++ run-time library: link with the C compiler,
# as CubeMX's projects do.
set_target_properties(stm32cube_c PROPERTIES SUFFIX ".elf" LINKER_LANGUAGE C
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(stm32cube_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_options(stm32cube_c PRIVATE
  -T${CMAKE_CURRENT_LIST_DIR}/stub/STM32F405RGTX_FLASH.ld --specs=nano.specs --specs=nosys.specs
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/stm32cube_c.map)
