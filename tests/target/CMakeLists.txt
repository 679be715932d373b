# Target tests: images for the core's QEMU board (boards/CMakeLists.txt), run
# by ctest under QEMU (the result is the image's exit status); the m0plus
# build also builds them for the RP2040, whose UF2 is checked on the host.
if(NOT COMMAND adrc_add_firmware)
  return()  # boards/ was skipped (not the project's own cross build)
endif()
option(ADRC_TARGET_DELIBERATE_FAILURE
  "Add a target test that fails, to show that a failing image fails ctest" OFF)

get_property(qemu_board GLOBAL PROPERTY ADRC_QEMU_BOARD)
get_property(build_only_boards GLOBAL PROPERTY ADRC_BUILD_ONLY_BOARDS)

foreach(test tuning_target_test tick_loop_target_test controllers_target_test q15_bit_exact_target_test
             fixed_point_target_test delay_aware_target_test)
  adrc_add_firmware(${test}_${qemu_board} BOARD ${qemu_board} SOURCES ${test}.cpp)
  adrc_add_qemu_test(${test}_${qemu_board} FIRMWARE ${test}_${qemu_board} TIMEOUT 60)
  foreach(board IN LISTS build_only_boards)
    adrc_add_firmware(${test}_${board} BOARD ${board} SOURCES ${test}.cpp)
  endforeach()
endforeach()

# The float fast path's two load paths (internal/vfp_block.hpp) give the same
# bits: the same test built as shipped and with ADRC_PORTABLE_FLOAT_PATH=1, on
# the cores whose fast path loads its blocks with VLDM (single-precision FPU,
# Thumb-2); both run, and their hash lines must agree.
if(ADRC_TARGET_CORE MATCHES "^(m4f|m7|m33)$")
  foreach(path fast portable)
    adrc_add_firmware(float_paths_${path}_${qemu_board} BOARD ${qemu_board} SOURCES float_paths_target_test.cpp)
  endforeach()
  target_compile_definitions(float_paths_fast_${qemu_board} PRIVATE ADRC_FLOAT_PATHS_EXPECT_PORTABLE=0)
  target_compile_definitions(float_paths_portable_${qemu_board} PRIVATE ADRC_FLOAT_PATHS_EXPECT_PORTABLE=1
    ADRC_PORTABLE_FLOAT_PATH=1)
  get_target_property(fp_machine adrc_board_${qemu_board} ADRC_QEMU_MACHINE)
  get_target_property(fp_machine_args adrc_board_${qemu_board} ADRC_QEMU_ARGS)
  if(NOT fp_machine_args)
    set(fp_machine_args "")
  endif()
  foreach(path fast portable)
    set(fp_${path} ${ADRC_QEMU_SYSTEM} -M ${fp_machine} ${fp_machine_args} -nographic -monitor none -serial stdio
        -semihosting-config enable=on,target=native -icount shift=0,sleep=off
        -kernel $<TARGET_FILE:float_paths_${path}_${qemu_board}>)
    list(JOIN fp_${path} "|" fp_${path})
  endforeach()
  add_test(NAME float_paths_bit_exact_${qemu_board}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND_A=${fp_fast}" "-DCOMMAND_B=${fp_portable}" -DPREFIX=FLOAT_PATHS
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_compare.cmake)
  set_tests_properties(float_paths_bit_exact_${qemu_board} PROPERTIES TIMEOUT 120 LABELS "target;${qemu_board}")
endif()

# Limits changed before every tick (float set_limits() with a rate, Q15
# set_limits(Q15Limits) from raw values): NO_SOFT_DOUBLE proves that neither
# links a double-precision routine.
adrc_add_firmware(limits_per_tick_target_test_${qemu_board} BOARD ${qemu_board} NO_SOFT_DOUBLE
  SOURCES limits_per_tick_target_test.cpp)
adrc_add_qemu_test(limits_per_tick_target_test_${qemu_board} FIRMWARE limits_per_tick_target_test_${qemu_board}
  TIMEOUT 60)

# Updates that never tear (adrc/published.hpp): a SysTick interrupt steps
# the controller and preempts main's publications at many offsets (the
# reload and main's delay varied per publication); every tick's command
# must be the old or the new configuration's. SysTick: the Cortex-M cores.
if(NOT ADRC_TARGET_ARCH STREQUAL "riscv")
  adrc_add_firmware(published_target_test_${qemu_board} BOARD ${qemu_board} SOURCES published_target_test.cpp)
  adrc_add_qemu_test(published_target_test_${qemu_board} FIRMWARE published_target_test_${qemu_board} TIMEOUT 120)
endif()

# The failure paths fail: a HardFault (RISC-V: an illegal-instruction
# exception) exits 3, a failed check exits 1.
if(ADRC_TARGET_ARCH STREQUAL "riscv")
  set(fault_report "FAULT: illegal instruction")
else()
  set(fault_report "FAULT: HardFault")
endif()
adrc_add_firmware(fault_target_test_${qemu_board} BOARD ${qemu_board} SOURCES fault_target_test.cpp)
adrc_add_qemu_test(fault_exits_3_${qemu_board} FIRMWARE fault_target_test_${qemu_board}
  EXPECT_EXIT 3 EXPECT_OUTPUT "${fault_report}")
adrc_add_firmware(failing_target_test_${qemu_board} BOARD ${qemu_board} SOURCES failing_target_test.cpp)
adrc_add_qemu_test(failed_check_exits_1_${qemu_board} FIRMWARE failing_target_test_${qemu_board}
  EXPECT_EXIT 1 EXPECT_OUTPUT "FAIL deliberately failing check")
if(ADRC_TARGET_DELIBERATE_FAILURE)
  adrc_add_qemu_test(deliberate_failure_${qemu_board} FIRMWARE failing_target_test_${qemu_board})
endif()

# The post-build heap check rejects an image that calls malloc.
if(ADRC_TARGET_ARCH STREQUAL "riscv")
  set(heap_probe_libs "")  # picolibc's sbrk needs no system library
else()
  set(heap_probe_libs nosys)
endif()
adrc_add_firmware(heap_probe_${qemu_board} BOARD ${qemu_board} SOURCES heap_probe.cpp
  ALLOW_HEAP LIBS ${heap_probe_libs})
get_property(boards_common GLOBAL PROPERTY ADRC_BOARDS_COMMON_DIR)
add_test(NAME heap_check_rejects_malloc_${qemu_board}
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:heap_probe_${qemu_board}>
          -DKEEP_ON_FAILURE=ON -P ${boards_common}/check_no_heap.cmake)
set_tests_properties(heap_check_rejects_malloc_${qemu_board} PROPERTIES
  PASS_REGULAR_EXPRESSION "uses the heap or exceptions: [^\n]*malloc" TIMEOUT 30)

# The RP2040 UF2: block structure and content, on the host.
if(TARGET tick_loop_target_test_rp2040)
  get_target_property(uf2_base adrc_board_rp2040 ADRC_UF2_BASE)
  get_target_property(uf2_limit adrc_board_rp2040 ADRC_UF2_LIMIT)
  get_target_property(uf2_family adrc_board_rp2040 ADRC_UF2_FAMILY_ID)
  get_target_property(uf2_check adrc_uf2_tools ADRC_CHECK)
  foreach(test tuning_target_test tick_loop_target_test)
    add_test(NAME ${test}_rp2040_uf2
      COMMAND ${uf2_check} --self-test
              ${CMAKE_CURRENT_BINARY_DIR}/${test}_rp2040.uf2
              ${CMAKE_CURRENT_BINARY_DIR}/${test}_rp2040.bin
              ${uf2_base} ${uf2_limit} ${uf2_family})
    set_tests_properties(${test}_rp2040_uf2 PROPERTIES TIMEOUT 30 LABELS "host;rp2040")
  endforeach()
endif()

# ---- The paper's experiments in closed loop, checked against the host ---------
# closed_loop_target_test runs ADRC and PIDF (order 1 and 2, float and Q15) on a
# plant simulated on the MCU from the SysTick tick loop; the host program
# closed_loop_check (tests/target/host, built with the host's compiler as an
# ExternalProject because it needs sim/ and Eigen) compares the printed
# trajectories with the double-precision reference. One ctest entry runs both.
# NO_SOFT_DOUBLE: every controller is configured from a compile-time set and
# the plant runs in float (closed_loop_firmware.hpp), so no image links a
# double routine (on the M7 double would be FPU instructions, not libgcc's,
# and the check still holds: there is no double at run time at all).
adrc_add_firmware(closed_loop_target_test_${qemu_board} BOARD ${qemu_board} NO_SOFT_DOUBLE
  SOURCES closed_loop_target_test.cpp)
foreach(board IN LISTS build_only_boards)
  adrc_add_firmware(closed_loop_target_test_${board} BOARD ${board} NO_SOFT_DOUBLE
    SOURCES closed_loop_target_test.cpp)
endforeach()
include(ExternalProject)
find_program(ADRC_HOST_CXX NAMES c++ g++ clang++ REQUIRED)
# The cross presets share one build of it (CMakePresets.json sets the
# directory under build/): it is the same host program for every core.
set(ADRC_TARGET_HOST_TOOLS_DIR "${CMAKE_CURRENT_BINARY_DIR}/host" CACHE PATH
  "Build directory of the target tests' host tools (closed_loop_check)")
set(host_tools_dir ${ADRC_TARGET_HOST_TOOLS_DIR})
ExternalProject_Add(adrc_target_host_tools
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/host
  BINARY_DIR ${host_tools_dir}
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${ADRC_HOST_CXX} -DCMAKE_BUILD_TYPE=Release
             -DADRC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  # The default build command: with a Makefile generator a $(MAKE) that joins
  # the outer build's jobs (`cmake --build` here ran at -j1); "all" is just
  # closed_loop_check and what it needs (the library is EXCLUDE_FROM_ALL).
  BUILD_ALWAYS TRUE
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${host_tools_dir}/closed_loop_check ${host_tools_dir}/relay_tuner_check)
get_target_property(closed_loop_machine adrc_board_${qemu_board} ADRC_QEMU_MACHINE)
get_target_property(closed_loop_machine_args adrc_board_${qemu_board} ADRC_QEMU_ARGS)
list(JOIN closed_loop_machine_args "|" closed_loop_machine_args)
set(closed_loop_output ${CMAKE_CURRENT_BINARY_DIR}/closed_loop_${qemu_board}.txt)
set(closed_loop_summary ${CMAKE_CURRENT_BINARY_DIR}/closed_loop_${qemu_board}.md)
add_test(NAME closed_loop_${qemu_board}
  COMMAND ${CMAKE_COMMAND} -DQEMU=${ADRC_QEMU_SYSTEM} -DMACHINE=${closed_loop_machine}
          "-DMACHINE_ARGS=${closed_loop_machine_args}"
          -DELF=$<TARGET_FILE:closed_loop_target_test_${qemu_board}> -DOUT=${closed_loop_output}
          -DCHECKER=${host_tools_dir}/closed_loop_check -DSUMMARY=${closed_loop_summary}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
set_tests_properties(closed_loop_${qemu_board} PROPERTIES TIMEOUT 300 LABELS "target;${qemu_board}")

# Gain scheduling: the same loops switching every 500 ms between two
# compile-time sets, published by main and applied by the tick's on_params
# hook; the same checker in its gain_scheduling mode (y against the double
# run with apply() at the same ticks, the switch ticks, no bump). About 4 s
# under QEMU on the M4F: TIMEOUT 300 as the closed loop.
set(gain_scheduling_summary ${CMAKE_CURRENT_BINARY_DIR}/gain_scheduling_${qemu_board}.md)
adrc_add_firmware(gain_scheduling_target_test_${qemu_board} BOARD ${qemu_board} NO_SOFT_DOUBLE
  SOURCES gain_scheduling_target_test.cpp)
foreach(board IN LISTS build_only_boards)
  adrc_add_firmware(gain_scheduling_target_test_${board} BOARD ${board} NO_SOFT_DOUBLE
    SOURCES gain_scheduling_target_test.cpp)
endforeach()
add_test(NAME gain_scheduling_${qemu_board}
  COMMAND ${CMAKE_COMMAND} -DQEMU=${ADRC_QEMU_SYSTEM} -DMACHINE=${closed_loop_machine}
          "-DMACHINE_ARGS=${closed_loop_machine_args}"
          -DELF=$<TARGET_FILE:gain_scheduling_target_test_${qemu_board}>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gain_scheduling_${qemu_board}.txt
          -DCHECKER=${host_tools_dir}/closed_loop_check -DCHECKER_MODE=gain_scheduling
          -DSUMMARY=${gain_scheduling_summary}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
set_tests_properties(gain_scheduling_${qemu_board} PROPERTIES TIMEOUT 300 LABELS "target;${qemu_board}")
# Tuning on the target (docs/tuning.md, "Tuning on the target"): the relay
# experiment of adrc/relay_tuner.hpp on a plant simulated on the MCU, float and
# Q15, the hand-over to Adrc<float, 1> and the tuned loop; the host checker
# relay_tuner_check runs the same experiment (relay_firmware.hpp) on the host
# and requires the same design. NO_SOFT_DOUBLE: float (Q15 per tick) only.
adrc_add_firmware(relay_tuner_target_test_${qemu_board} BOARD ${qemu_board} NO_SOFT_DOUBLE
  SOURCES relay_tuner_target_test.cpp)
foreach(board IN LISTS build_only_boards)
  adrc_add_firmware(relay_tuner_target_test_${board} BOARD ${board} NO_SOFT_DOUBLE
    SOURCES relay_tuner_target_test.cpp)
endforeach()
add_test(NAME relay_tuner_${qemu_board}
  COMMAND ${CMAKE_COMMAND} -DQEMU=${ADRC_QEMU_SYSTEM} -DMACHINE=${closed_loop_machine}
          "-DMACHINE_ARGS=${closed_loop_machine_args}"
          -DELF=$<TARGET_FILE:relay_tuner_target_test_${qemu_board}>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/relay_tuner_${qemu_board}.txt
          -DCHECKER=${host_tools_dir}/relay_tuner_check
          -DSUMMARY=${CMAKE_CURRENT_BINARY_DIR}/relay_tuner_${qemu_board}.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
set_tests_properties(relay_tuner_${qemu_board} PROPERTIES TIMEOUT 120 LABELS "target;${qemu_board}")

# build/<preset>/boards/demo.sh: what scripts/demo.sh runs for this build.
configure_file(demo.sh.in ${CMAKE_BINARY_DIR}/boards/demo.sh @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# ---- The flash a compile-time design saves (docs/controllers.md) ---------------
# design_flash_target_test.cpp twice: designed at run time (links the design's
# double arithmetic) and from constexpr sets (NO_SOFT_DOUBLE); the ctest entry
# runs both, requires the same command bits and prints DESIGN_FLASH with their
# text + data sizes and the difference.
adrc_add_firmware(design_flash_run_time_${qemu_board} BOARD ${qemu_board}
  SOURCES design_flash_target_test.cpp)
target_compile_definitions(design_flash_run_time_${qemu_board} PRIVATE ADRC_DESIGN_AT_RUN_TIME=1)
adrc_add_firmware(design_flash_constexpr_${qemu_board} BOARD ${qemu_board} NO_SOFT_DOUBLE
  SOURCES design_flash_target_test.cpp)
target_compile_definitions(design_flash_constexpr_${qemu_board} PRIVATE ADRC_DESIGN_AT_RUN_TIME=0)
add_test(NAME design_flash_${qemu_board}
  COMMAND ${CMAKE_COMMAND} -DQEMU=${ADRC_QEMU_SYSTEM} -DMACHINE=${closed_loop_machine}
          "-DMACHINE_ARGS=${closed_loop_machine_args}" -DSIZE=${ADRC_TARGET_SIZE} -DNM=${CMAKE_NM}
          -DCORE=${ADRC_TARGET_CORE}
          -DRUN_TIME_ELF=$<TARGET_FILE:design_flash_run_time_${qemu_board}>
          -DCONSTEXPR_ELF=$<TARGET_FILE:design_flash_constexpr_${qemu_board}>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/design_flash.cmake)
set_tests_properties(design_flash_${qemu_board} PROPERTIES TIMEOUT 60 LABELS "target;${qemu_board}")

# ---- Stack of every controller's step() (docs/reliability.md) -----------------
# stack_usage_target_test wraps each step() in a noinline function. After the
# link, check_stack_usage.cmake reads the call graph with stack usage and
# fails the build when a step's deepest path is above the core's bound; the
# QEMU test measures the real depth (libgcc's routines included) by painting
# the stack and holds it to the same bound. The bounds sit above the deepest
# step measured on each core (docs/reliability.md, "Stack"): the extended
# precision's order-2 Q15 PIDF (64-bit values, its general tick; on the M0+
# __aeabi_lmul on top) on the M4F, M7, M33 and M0+, the soft-float order-2
# PIDF on the M3 and RV32IMAC.
if(ADRC_TARGET_CORE STREQUAL "m4f" OR ADRC_TARGET_CORE STREQUAL "m7" OR ADRC_TARGET_CORE STREQUAL "m33")
  set(adrc_stack_bound 144)
elseif(ADRC_TARGET_CORE STREQUAL "rv32")
  # Pidf<float, 2> measured 204 (soft float; the general tick keeps a copy
  # of the states to restore after an overflowing sample).
  set(adrc_stack_bound 224)
elseif(ADRC_TARGET_CORE STREQUAL "m0plus")
  # Q15Pidf<2, kExtended> measured 196.
  set(adrc_stack_bound 208)
else()
  # Cortex-M3: Pidf<float, 1> and <2> measured 176 (soft float, as on RV32).
  set(adrc_stack_bound 192)
endif()
set(stack_test stack_usage_target_test_${qemu_board})
adrc_add_firmware(${stack_test} BOARD ${qemu_board} SOURCES stack_usage_target_test.cpp)
target_compile_definitions(${stack_test} PRIVATE ADRC_STACK_BOUND=${adrc_stack_bound})
target_compile_options(${stack_test} PRIVATE -fcallgraph-info=su)  # the call graph for the check
add_custom_command(TARGET ${stack_test} POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DSU_DIR=${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${stack_test}.dir
          -DBOUND=${adrc_stack_bound} -DCORE=${ADRC_TARGET_CORE} -DELF=$<TARGET_FILE:${stack_test}>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stack_usage.cmake
  VERBATIM)
adrc_add_qemu_test(${stack_test} FIRMWARE ${stack_test} TIMEOUT 60)
