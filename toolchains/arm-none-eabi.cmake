# Common part of the arm-none-eabi toolchain files. Included by the per-core
# files; not meant to be used on its own. Finds the compiler on PATH, so no
# machine's absolute paths are written here.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(ADRC_TARGET_ARCH arm)

find_program(ADRC_ARM_GCC arm-none-eabi-gcc REQUIRED)
find_program(ADRC_ARM_GXX arm-none-eabi-g++ REQUIRED)
set(CMAKE_C_COMPILER "${ADRC_ARM_GCC}")
set(CMAKE_CXX_COMPILER "${ADRC_ARM_GXX}")
set(CMAKE_ASM_COMPILER "${ADRC_ARM_GCC}")

# Bare metal: try_compile builds a static library, never links an executable.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(ADRC_TARGET_COMMON_FLAGS
    "-mthumb -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-unwind-tables -fno-asynchronous-unwind-tables -fno-threadsafe-statics")
set(CMAKE_C_FLAGS_INIT "${ADRC_CPU_FLAGS} -mthumb -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${ADRC_CPU_FLAGS} ${ADRC_TARGET_COMMON_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${ADRC_CPU_FLAGS} -mthumb")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${ADRC_CPU_FLAGS} -mthumb -Wl,--gc-sections -nostartfiles")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
