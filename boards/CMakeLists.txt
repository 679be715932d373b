# Board support packages, chosen by the core the toolchain targets:
#   m4f    -> stm32f4 (STM32F405; QEMU netduinoplus2)
#   m0plus -> rp2040 (the real target) and microbit (nRF51, its QEMU stand-in)
#   m3     -> mps2_an385 (Arm MPS2 with the AN385 image; QEMU mps2-an385)
#   m7     -> mps2_an500 (AN500; QEMU mps2-an500)
#   m33    -> mps2_an505 (AN505, secure state; QEMU mps2-an505)
#   rv32   -> riscv_virt (QEMU's RISC-V virt machine, one RV32 hart)
# Only in the project's own cross builds (toolchains/*.cmake set
# ADRC_TARGET_CORE): a firmware project that embeds adrc brings its own
# start-up code and needs nothing from here.
#
# Sets the global properties ADRC_QEMU_BOARD (the board the target tests and
# benchmarks run on under QEMU) and ADRC_BUILD_ONLY_BOARDS (built, not run).
if(NOT ADRC_IS_TOP_LEVEL OR NOT ADRC_TARGET_CORE)
  message(STATUS "adrc: boards/ skipped (needs a top-level build with toolchains/*.cmake)")
  return()
endif()
set(build_only "")
if(ADRC_TARGET_CORE STREQUAL "m4f")
  set(qemu_board stm32f4)
elseif(ADRC_TARGET_CORE STREQUAL "m0plus")
  set(qemu_board microbit)
  set(build_only rp2040)
elseif(ADRC_TARGET_CORE STREQUAL "m3")
  set(qemu_board mps2_an385)
elseif(ADRC_TARGET_CORE STREQUAL "m7")
  set(qemu_board mps2_an500)
elseif(ADRC_TARGET_CORE STREQUAL "m33")
  set(qemu_board mps2_an505)
elseif(ADRC_TARGET_CORE STREQUAL "rv32")
  set(qemu_board riscv_virt)
else()
  message(FATAL_ERROR "boards: unknown ADRC_TARGET_CORE '${ADRC_TARGET_CORE}' (toolchains/ sets it)")
endif()
set_property(GLOBAL PROPERTY ADRC_QEMU_BOARD ${qemu_board})
set_property(GLOBAL PROPERTY ADRC_BUILD_ONLY_BOARDS "${build_only}")
add_subdirectory(common)
foreach(board IN ITEMS ${qemu_board} ${build_only})
  add_subdirectory(${board})
endforeach()
# The processor-in-the-loop image of every board (docs/pil.md): pil/, outside
# boards/ (an application of the library, not board support).
add_subdirectory(${PROJECT_SOURCE_DIR}/pil ${CMAKE_BINARY_DIR}/pil)
