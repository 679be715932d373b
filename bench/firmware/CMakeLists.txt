# The benchmark firmware of one core (docs/benchmarks.md): adrc_bench_<board>.elf,
# run under QEMU by the host bench tree (bench/CMakeLists.txt), which builds
# this directory in a cross build of its own with ADRC_BUILD_BENCH=ON at -O2.
if(NOT COMMAND adrc_add_firmware)
  message(STATUS "adrc: bench firmware skipped (needs boards/, a top-level build with toolchains/*.cmake)")
  return()
endif()
# The core's QEMU board (boards/CMakeLists.txt): for m0plus the microbit,
# QEMU's Cortex-M0 with the RP2040's instruction set (ARMv6-M).
get_property(board GLOBAL PROPERTY ADRC_QEMU_BOARD)

set(steps adrc1_float adrc2_float pidf1_float pidf2_float
          adrc1_q15 adrc2_q15 pidf1_q15 pidf2_q15 exact1_q15 exact2_q15 adrc2x_q15
          adrc1_q15c adrc2_q15c pidf1_q15c pidf2_q15c exact1_q15c exact2_q15c adrc2x_q15c cmsis_q15
          dadrc1_float dadrc2_float dadrc1_q15 dadrc2_q15)
# The double controllers where the FPU has double precision (Cortex-M7).
if(ADRC_TARGET_CORE STREQUAL "m7")
  set(bench_double 1)
  list(APPEND steps adrc1_double adrc2_double pidf1_double pidf2_double)
else()
  set(bench_double 0)
endif()
list(JOIN steps "|" steps_arg)

# One object file for both links, so that the sizes measured in the first
# image are those of the second.
add_library(adrc_bench_objects OBJECT bench_firmware.cpp bench_published.cpp)
target_include_directories(adrc_bench_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(adrc_bench_objects PRIVATE adrc_board_${board} adrc::core adrc_warnings)
target_compile_options(adrc_bench_objects PRIVATE -fstack-usage)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
string(STRIP "${CMAKE_CXX_FLAGS_${build_type}}" opt_flags)
# The optimisation level for the BENCH lines: O2 or Os (the -O option in the flags).
if(opt_flags MATCHES "-O(s|z|[0-3g])")
  set(opt_name "O${CMAKE_MATCH_1}")
else()
  set(opt_name "O?")
endif()
target_compile_definitions(adrc_bench_objects PRIVATE ADRC_BENCH_CORE="${ADRC_TARGET_CORE}"
  ADRC_BENCH_OPT_FLAGS="${opt_flags}" ADRC_BENCH_OPT="${opt_name}" ADRC_BENCH_DOUBLE=${bench_double})
set(su ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/adrc_bench_objects.dir/bench_firmware.cpp.su)

# First link: footprints zero; step_footprint.cmake reads the sizes from it.
adrc_add_firmware(adrc_bench_probe_${board} BOARD ${board}
  SOURCES $<TARGET_OBJECTS:adrc_bench_objects> step_footprint_placeholder.cpp)
target_include_directories(adrc_bench_probe_${board} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(adrc_bench_probe_${board} PRIVATE ADRC_BENCH_DOUBLE=${bench_double})

set(footprint_cpp ${CMAKE_CURRENT_BINARY_DIR}/step_footprint.cpp)
set(footprint_args -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP} -DSU=${su} -DSTEPS=${steps_arg}
    -DOUT=${footprint_cpp})
add_custom_command(OUTPUT ${footprint_cpp}
  COMMAND ${CMAKE_COMMAND} -DMODE=generate -DELF=$<TARGET_FILE:adrc_bench_probe_${board}>
          ${footprint_args} -DDISASM_DIR=${CMAKE_CURRENT_BINARY_DIR}/disassembly
          -P ${CMAKE_CURRENT_SOURCE_DIR}/step_footprint.cmake
  DEPENDS adrc_bench_probe_${board} ${CMAKE_CURRENT_SOURCE_DIR}/step_footprint.cmake
  COMMENT "Step-path sizes of adrc_bench_probe_${board}"
  VERBATIM)

# Second link: the image that runs; its sizes are checked against the table.
# NO_SOFT_DOUBLE: every coefficient set is designed at compile time.
adrc_add_firmware(adrc_bench_${board} BOARD ${board} NO_SOFT_DOUBLE
  SOURCES $<TARGET_OBJECTS:adrc_bench_objects> ${footprint_cpp})
target_include_directories(adrc_bench_${board} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(adrc_bench_${board} PRIVATE ADRC_BENCH_DOUBLE=${bench_double})
add_custom_command(TARGET adrc_bench_${board} POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DMODE=check -DELF=$<TARGET_FILE:adrc_bench_${board}> ${footprint_args}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/step_footprint.cmake
  VERBATIM)
