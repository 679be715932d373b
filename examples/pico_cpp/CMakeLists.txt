# A pico-sdk-style C++ project (RP2040, Cortex-M0+) that runs a Q15 ADRC
# through the C++ API (adrc::core, header-only) from a repeating timer.
#
# With the pico-sdk, the project is the usual one plus the two marked lines:
#   include(pico_sdk_import.cmake)                 # before project()
#   project(pico_cpp C CXX ASM)
#   pico_sdk_init()
#   add_subdirectory(<adrc> adrc)                  # <- 1
#   add_executable(pico_cpp main.cpp)
#   target_link_libraries(pico_cpp pico_stdlib hardware_adc hardware_pwm adrc::core)  # <- 2: adrc::core
#   pico_add_extra_outputs(pico_cpp)
# That form is not built here (no pico-sdk in this repository). What is built
# is main.cpp, unchanged, against stand-ins under stub/: the SDK functions
# main.cpp calls, declared with the SDK's names and signatures, with empty
# bodies, a vector table and a linker script for the RP2040's memory, so that
# the image compiles and links for the Cortex-M0+.
#
#   cmake -S examples/pico_cpp -B build/pico_cpp \
#         -DCMAKE_TOOLCHAIN_FILE=toolchains/cortex-m0plus.cmake && cmake --build build/pico_cpp
cmake_minimum_required(VERSION 3.22)
project(pico_cpp C CXX ASM)

set(ADRC_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." CACHE PATH "The adrc checkout")
add_subdirectory(${ADRC_DIR} adrc)                              # <- 1

add_executable(pico_cpp main.cpp stub/pico_stub.c stub/crt0.c)
target_include_directories(pico_cpp PRIVATE stub/include)
target_link_libraries(pico_cpp PRIVATE adrc::core)              # <- 2
set_target_properties(pico_cpp PROPERTIES SUFFIX ".elf" CXX_STANDARD 17 CXX_EXTENSIONS OFF
  C_STANDARD 11 C_EXTENSIONS OFF)
target_compile_options(pico_cpp PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_options(pico_cpp PRIVATE
  -T${CMAKE_CURRENT_LIST_DIR}/stub/memmap.ld --specs=nano.specs --specs=nosys.specs
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/pico_cpp.map)
