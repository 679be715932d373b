# Functions to build firmware images for a board and to run them under QEMU.
#
#   adrc_add_board(<board> SOURCES <src>... LINKER_SCRIPT <ld>
#                  [QEMU_MACHINE <machine> [QEMU_ARGS <arg>...]]
#                  [UF2_FAMILY_ID <id> UF2_BASE <address> UF2_LIMIT <address>])
#     Declares a board: an OBJECT library adrc_board_<board> with the board's
#     sources and the shared start-up, semihosting and tick code of its
#     architecture (Cortex-M: startup.cpp, systick.cpp; RISC-V: riscv/).
#     QEMU_ARGS follow `-M <machine>` on QEMU's command line (`-bios none`).
#
#   adrc_add_firmware(<name> BOARD <board> SOURCES <src>... [LIBS <lib>...] [ALLOW_HEAP]
#                     [NO_SOFT_DOUBLE])
#     <name>.elf for <board>, linked with adrc::core and the strict warnings,
#     -fstack-usage files beside the objects, a map file, the size printed, and
#     a post-build check that fails the build when the image uses the heap or
#     exceptions (check_no_heap.cmake; ALLOW_HEAP skips it, only for the test
#     of that check). NO_SOFT_DOUBLE adds a post-build check that fails when the
#     image links a double-precision run-time routine (check_no_soft_double.cmake).
#     Boards with a UF2 family also get <name>.bin and <name>.uf2.
#
#   adrc_add_qemu_test(<test> FIRMWARE <name> [TIMEOUT <s>]
#                      [EXPECT_EXIT <status> EXPECT_OUTPUT <regex>])
#     Runs <name>.elf on the board's QEMU machine with semihosting; the test's
#     result is the image's exit status (0 = pass). With EXPECT_EXIT the test
#     passes only if the image exits with exactly that status and prints
#     something matching EXPECT_OUTPUT: for tests of the failure paths.

set_property(GLOBAL PROPERTY ADRC_BOARDS_COMMON_DIR "${CMAKE_CURRENT_LIST_DIR}")
# The architecture comes from the toolchain file (toolchains/: ADRC_TARGET_ARCH);
# cache entries, so that the functions below see them from every directory.
if(ADRC_TARGET_ARCH STREQUAL "riscv")
  set(ADRC_TARGET_LIBC c CACHE INTERNAL "C library linked into images (picolibc)")
  set(ADRC_ARCH_SOURCES riscv/startup.cpp semihosting.cpp riscv/mtimer.cpp CACHE INTERNAL "")
  find_program(ADRC_QEMU_SYSTEM qemu-system-riscv32 REQUIRED)
  find_program(ADRC_TARGET_SIZE riscv64-unknown-elf-size REQUIRED)
else()
  set(ADRC_TARGET_LIBC c_nano CACHE INTERNAL "C library linked into images (newlib-nano)")
  set(ADRC_ARCH_SOURCES startup.cpp semihosting.cpp systick.cpp CACHE INTERNAL "")
  find_program(ADRC_QEMU_SYSTEM qemu-system-arm REQUIRED)
  find_program(ADRC_TARGET_SIZE arm-none-eabi-size REQUIRED)
endif()

function(adrc_add_board board)
  cmake_parse_arguments(ARG "" "LINKER_SCRIPT;QEMU_MACHINE;UF2_FAMILY_ID;UF2_BASE;UF2_LIMIT" "SOURCES;QEMU_ARGS" ${ARGN})
  get_property(common GLOBAL PROPERTY ADRC_BOARDS_COMMON_DIR)
  set(lib adrc_board_${board})
  list(TRANSFORM ADRC_ARCH_SOURCES PREPEND ${common}/ OUTPUT_VARIABLE arch_sources)
  add_library(${lib} OBJECT ${ARG_SOURCES} ${arch_sources})
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${common}/include)
  target_link_libraries(${lib} PUBLIC adrc::core PRIVATE adrc_warnings)
  target_compile_options(${lib} PRIVATE -fstack-usage)
  set_target_properties(${lib} PROPERTIES
    ADRC_LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/${ARG_LINKER_SCRIPT}"
    ADRC_QEMU_MACHINE "${ARG_QEMU_MACHINE}"
    ADRC_QEMU_ARGS "${ARG_QEMU_ARGS}"
    ADRC_UF2_FAMILY_ID "${ARG_UF2_FAMILY_ID}"
    ADRC_UF2_BASE "${ARG_UF2_BASE}"
    ADRC_UF2_LIMIT "${ARG_UF2_LIMIT}")
endfunction()

function(adrc_add_firmware name)
  cmake_parse_arguments(ARG "ALLOW_HEAP;NO_SOFT_DOUBLE" "BOARD" "SOURCES;LIBS" ${ARGN})
  get_property(common GLOBAL PROPERTY ADRC_BOARDS_COMMON_DIR)
  set(lib adrc_board_${ARG_BOARD})
  if(NOT TARGET ${lib})
    message(FATAL_ERROR "adrc_add_firmware(${name}): no board '${ARG_BOARD}' in this build")
  endif()
  get_target_property(script ${lib} ADRC_LINKER_SCRIPT)
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" ADRC_BOARD "${ARG_BOARD}"
    LINK_DEPENDS "${script};${common}/sections.ld")
  target_compile_options(${name} PRIVATE -fstack-usage)
  target_link_options(${name} PRIVATE -nostdlib "-T${script}" "-L${common}"
    "-Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map")
  # memcpy/memset from newlib-nano (picolibc on RISC-V), soft-float and
  # 64-bit division from libgcc.
  target_link_libraries(${name} PRIVATE ${lib} adrc::core adrc_warnings
    -Wl,--start-group ${ARG_LIBS} ${ADRC_TARGET_LIBC} gcc -Wl,--end-group)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${ADRC_TARGET_SIZE} $<TARGET_FILE:${name}> VERBATIM)
  if(NOT ARG_ALLOW_HEAP)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:${name}>
              -P ${common}/check_no_heap.cmake
      VERBATIM)
  endif()
  if(ARG_NO_SOFT_DOUBLE)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:${name}>
              -P ${common}/check_no_soft_double.cmake
      VERBATIM)
  endif()

  get_target_property(family ${lib} ADRC_UF2_FAMILY_ID)
  if(family)
    get_target_property(base ${lib} ADRC_UF2_BASE)
    set(bin ${CMAKE_CURRENT_BINARY_DIR}/${name}.bin)
    set(uf2 ${CMAKE_CURRENT_BINARY_DIR}/${name}.uf2)
    add_dependencies(${name} adrc_uf2_tools)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> ${bin}
      COMMAND $<TARGET_PROPERTY:adrc_uf2_tools,ADRC_PACK> ${bin} ${base} ${family} ${uf2}
      BYPRODUCTS ${bin} ${uf2}
      VERBATIM)
  endif()
endfunction()

function(adrc_add_qemu_test test)
  cmake_parse_arguments(ARG "" "FIRMWARE;TIMEOUT;EXPECT_EXIT;EXPECT_OUTPUT" "" ${ARGN})
  get_property(common GLOBAL PROPERTY ADRC_BOARDS_COMMON_DIR)
  get_target_property(board ${ARG_FIRMWARE} ADRC_BOARD)
  get_target_property(machine adrc_board_${board} ADRC_QEMU_MACHINE)
  get_target_property(machine_args adrc_board_${board} ADRC_QEMU_ARGS)
  if(NOT machine)
    message(FATAL_ERROR "adrc_add_qemu_test(${test}): board '${board}' has no QEMU machine")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  # -icount shift=0: one instruction is one nanosecond of virtual time, so
  # that timer deltas count instructions. sleep=off: while the guest waits in
  # WFI, virtual time jumps straight to the next timer event instead of
  # following the host's clock, so every run gives the same counts (with
  # sleep=on a busy host made the 1 kHz tick miss periods).
  set(qemu ${ADRC_QEMU_SYSTEM} -M ${machine} ${machine_args} -nographic -monitor none -serial stdio
      -semihosting-config enable=on,target=native -icount shift=0,sleep=off
      -kernel $<TARGET_FILE:${ARG_FIRMWARE}>)
  if(DEFINED ARG_EXPECT_EXIT)
    list(JOIN qemu "|" qemu_joined)
    add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${qemu_joined}"
      -DEXPECT_EXIT=${ARG_EXPECT_EXIT} "-DEXPECT_OUTPUT=${ARG_EXPECT_OUTPUT}"
      -P ${common}/expect_exit.cmake)
  else()
    add_test(NAME ${test} COMMAND ${qemu})
  endif()
  set_tests_properties(${test} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "target;${board}")
endfunction()
