# Common part of the RISC-V toolchain files: Debian's riscv64-unknown-elf GCC
# (its rv32 multilibs) with picolibc. Included by the per-core files; not
# meant to be used on its own. Finds the compiler on PATH.
#
# Debian ships no C++ library for riscv64-unknown-elf. The firmware uses only
# header-only parts of it (<array>, <atomic>, <cstdint>, <cstring>, <limits>,
# <type_traits>: no library code, no exceptions, no allocation), so it takes
# the target-independent libstdc++ headers of the same GCC release from
# Debian's libstdc++-arm-none-eabi-dev with the configuration header of its
# ARMv7 no-FPU multilib (a newlib configuration with the atomic builtins;
# nothing in it is Arm-specific that these headers use); picolibc supplies the
# C headers below them.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv)
set(ADRC_TARGET_ARCH riscv)

find_program(ADRC_RISCV_GCC riscv64-unknown-elf-gcc REQUIRED)
find_program(ADRC_RISCV_GXX riscv64-unknown-elf-g++ REQUIRED)
set(CMAKE_C_COMPILER "${ADRC_RISCV_GCC}")
set(CMAKE_CXX_COMPILER "${ADRC_RISCV_GXX}")
set(CMAKE_ASM_COMPILER "${ADRC_RISCV_GCC}")

file(GLOB cxx_header_dirs LIST_DIRECTORIES true /usr/include/newlib/c++/12*)
set(ADRC_RISCV_CXX_HEADERS "")
if(cxx_header_dirs)
  list(SORT cxx_header_dirs)
  list(GET cxx_header_dirs -1 ADRC_RISCV_CXX_HEADERS)  # the newest 12.x
endif()
if(NOT EXISTS "${ADRC_RISCV_CXX_HEADERS}/array" OR
   NOT EXISTS "${ADRC_RISCV_CXX_HEADERS}/arm-none-eabi/thumb/v7/nofp/bits/c++config.h")
  message(FATAL_ERROR "toolchains/riscv64-unknown-elf.cmake: no libstdc++ 12 headers under "
                      "/usr/include/newlib/c++ (apt-get install libstdc++-arm-none-eabi-dev)")
endif()
set(ADRC_RISCV_CXX_INCLUDES
    "-isystem ${ADRC_RISCV_CXX_HEADERS} -isystem ${ADRC_RISCV_CXX_HEADERS}/arm-none-eabi/thumb/v7/nofp")

# Bare metal: try_compile builds a static library, never links an executable.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(ADRC_TARGET_COMMON_FLAGS
    "--specs=picolibc.specs -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-unwind-tables -fno-asynchronous-unwind-tables -fno-threadsafe-statics")
set(CMAKE_C_FLAGS_INIT "${ADRC_CPU_FLAGS} --specs=picolibc.specs -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${ADRC_CPU_FLAGS} ${ADRC_RISCV_CXX_INCLUDES} ${ADRC_TARGET_COMMON_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${ADRC_CPU_FLAGS}")
# (CMake passes the C++ flags, with the specs, to the link as well.)
# A RAM image has one RWX segment by design (boards/riscv_virt): no warning.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${ADRC_CPU_FLAGS} -Wl,--gc-sections -Wl,--no-warn-rwx-segments -nostartfiles")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
