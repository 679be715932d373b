# Benchmarks (docs/benchmarks.md). Not tests: they assert no timing.
#
# Cross builds (toolchains/*.cmake and ADRC_BUILD_BENCH=ON): the benchmark
# firmware of the core (bench/firmware/).
# Host builds (preset bench): Google Benchmark (adrc_bench_host), one cross
# build of the firmware per core at -O2 (ExternalProject on this same source
# tree: m4f, m0plus, m3, m7, m33, rv32), and
# ctest entries that run the images under QEMU, run the host benchmark and
# write the table ${CMAKE_BINARY_DIR}/benchmarks.md:
#   cmake --workflow --preset bench      (or: bash bench/run.sh)
if(CMAKE_CROSSCOMPILING)
  add_subdirectory(firmware)
  return()
endif()

set(ADRC_BENCH_FIRMWARE_FLAGS "-O2 -DNDEBUG" CACHE STRING
  "Optimisation flags of the benchmark firmware (CMAKE_CXX_FLAGS_RELEASE of its cross builds)")
set(ADRC_BENCH_FIRMWARE_FLAGS_OS "-Os -DNDEBUG" CACHE STRING
  "Flags of the second firmware build per core (the opt=Os BENCH lines)")
set(results ${CMAKE_CURRENT_BINARY_DIR}/results)
file(MAKE_DIRECTORY ${results})

# ---- Host throughput ----------------------------------------------------------
find_package(benchmark REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
if(TARGET adrc_sim)
  add_executable(adrc_bench_host host/bench_host.cpp)
  target_include_directories(adrc_bench_host PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(adrc_bench_host PRIVATE adrc::core adrc::sim adrc_warnings benchmark::benchmark)
  add_test(NAME bench_host
    COMMAND adrc_bench_host --benchmark_min_time=0.2 --benchmark_out=${results}/host.json
            --benchmark_out_format=json)
  set_tests_properties(bench_host PROPERTIES TIMEOUT 600 LABELS bench FIXTURES_SETUP bench_results)
else()
  message(WARNING "adrc: bench_host needs the reference models (ADRC_BUILD_SIM=ON)")
endif()

add_executable(adrc_bench_table host/bench_table.cpp)
target_link_libraries(adrc_bench_table PRIVATE adrc_warnings nlohmann_json::nlohmann_json)

# ---- Firmware: one cross build per core, run under QEMU ------------------------
# core, toolchain file, QEMU board (boards/CMakeLists.txt), QEMU program, machine
set(bench_cores m4f m0plus m3 m7 m33 rv32)
set(bench_m4f    cortex-m4f    stm32f4    qemu-system-arm     netduinoplus2)
set(bench_m0plus cortex-m0plus microbit   qemu-system-arm     microbit)
set(bench_m3     cortex-m3     mps2_an385 qemu-system-arm     mps2-an385)
set(bench_m7     cortex-m7     mps2_an500 qemu-system-arm     mps2-an500)
set(bench_m33    cortex-m33    mps2_an505 qemu-system-arm     mps2-an505)
set(bench_rv32   rv32imac      riscv_virt qemu-system-riscv32 virt|-bios|none)
include(ExternalProject)
find_program(ADRC_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
find_program(ADRC_QEMU_SYSTEM_RISCV32 qemu-system-riscv32 REQUIRED)
# With a Makefile generator, $(MAKE) joins the outer build's jobs.
if(CMAKE_GENERATOR MATCHES "Makefiles")
  set(bench_build_command "$(MAKE)")
else()
  set(bench_build_command ${CMAKE_COMMAND} --build <BINARY_DIR> --target)
endif()
set(bench_results "")
# One target builds every firmware image (both optimisation levels, all cores),
# so the build preset names it once and cannot miss a new image.
add_custom_target(adrc_bench_firmware)
# Two images per core: -O2 (the targets) and -Os (the opt=Os lines); on the
# Cortex-M4F two more with the portable float path (ADRC_PORTABLE_FLOAT_PATH=1:
# no inline assembly, internal/vfp_block.hpp), whose lines say path=portable.
set(bench_opts O2 Os)
set(bench_flags_O2 "${ADRC_BENCH_FIRMWARE_FLAGS}")
set(bench_flags_Os "${ADRC_BENCH_FIRMWARE_FLAGS_OS}")
set(bench_flags_O2_portable "${ADRC_BENCH_FIRMWARE_FLAGS} -DADRC_PORTABLE_FLOAT_PATH=1")
set(bench_flags_Os_portable "${ADRC_BENCH_FIRMWARE_FLAGS_OS} -DADRC_PORTABLE_FLOAT_PATH=1")
set(bench_portable_cores m4f)
foreach(core IN LISTS bench_cores)
  list(GET bench_${core} 0 toolchain)
  list(GET bench_${core} 1 board)
  list(GET bench_${core} 2 qemu_program)
  list(GET bench_${core} 3 machine)
  if(qemu_program STREQUAL "qemu-system-riscv32")
    set(qemu ${ADRC_QEMU_SYSTEM_RISCV32})
  else()
    set(qemu ${ADRC_QEMU_SYSTEM_ARM})
  endif()
  set(variants ${bench_opts})
  if(core IN_LIST bench_portable_cores)
    list(APPEND variants O2_portable Os_portable)
  endif()
  foreach(opt IN LISTS variants)
    if(opt STREQUAL "O2")
      set(suffix "")
    else()
      set(suffix "_${opt}")
    endif()
    set(binary_dir ${CMAKE_CURRENT_BINARY_DIR}/firmware-${core}${suffix})
    ExternalProject_Add(adrc_bench_firmware_${core}${suffix}
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${binary_dir}
      CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/toolchains/${toolchain}.cmake
                 -DCMAKE_BUILD_TYPE=Release -DADRC_BUILD_BENCH=ON -DADRC_BUILD_TESTS=OFF -DADRC_INSTALL=OFF
      CMAKE_CACHE_ARGS "-DCMAKE_CXX_FLAGS_RELEASE:STRING=${bench_flags_${opt}}"
      BUILD_COMMAND ${bench_build_command} adrc_bench_${board}
      BUILD_ALWAYS TRUE   # the sources are this tree: let the inner build decide what changed
      INSTALL_COMMAND ""
      BUILD_BYPRODUCTS ${binary_dir}/bench/firmware/adrc_bench_${board}.elf)
    add_dependencies(adrc_bench_firmware adrc_bench_firmware_${core}${suffix})
    add_test(NAME bench_firmware_${core}${suffix}
      COMMAND ${CMAKE_COMMAND} -DQEMU=${qemu} "-DMACHINE=${machine}"
              -DELF=${binary_dir}/bench/firmware/adrc_bench_${board}.elf -DCORE=${core}
              -DOUT=${results}/${core}${suffix}.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.cmake)
    set_tests_properties(bench_firmware_${core}${suffix} PROPERTIES TIMEOUT 600 LABELS "bench;${core}"
      FIXTURES_SETUP bench_results)
    list(APPEND bench_results ${core}=${results}/${core}${suffix}.txt)
    # No float (or double) step path copies its block through memcpy (at
    # -Os GCC did that for a by-value block: internal/vfp_block.hpp).
    set(float_steps "adrc1_float|adrc2_float|pidf1_float|pidf2_float|dadrc1_float|dadrc2_float")
    if(core STREQUAL "m7")  # the double controllers too (bench/firmware/CMakeLists.txt)
      string(APPEND float_steps "|adrc1_double|adrc2_double|pidf1_double|pidf2_double")
    endif()
    add_test(NAME bench_float_steps_no_memcpy_${core}${suffix}
      COMMAND ${CMAKE_COMMAND} -DDISASM_DIR=${binary_dir}/bench/firmware/disassembly
              "-DSTEPS=${float_steps}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check_no_memcpy.cmake)
    set_tests_properties(bench_float_steps_no_memcpy_${core}${suffix} PROPERTIES TIMEOUT 60
      LABELS "bench;${core}")
  endforeach()
endforeach()

# ---- The table -----------------------------------------------------------------
add_test(NAME bench_table
  COMMAND adrc_bench_table ${CMAKE_BINARY_DIR}/benchmarks.md ${results}/host.json ${bench_results})
set_tests_properties(bench_table PROPERTIES TIMEOUT 60 LABELS bench FIXTURES_REQUIRED bench_results)
