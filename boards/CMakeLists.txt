# Board support packages, chosen by the core the toolchain targets:
#   m4f    -> stm32f4 (STM32F405; QEMU netduinoplus2)
#   m0plus -> rp2040 (the real target) and microbit (nRF51, its QEMU stand-in)
# Only in the project's own cross builds (toolchains/*.cmake set
# ADRC_TARGET_CORE): a firmware project that embeds adrc brings its own
# start-up code and needs nothing from here.
if(NOT ADRC_IS_TOP_LEVEL OR NOT ADRC_TARGET_CORE)
  message(STATUS "adrc: boards/ skipped (needs a top-level build with toolchains/*.cmake)")
  return()
endif()
add_subdirectory(common)
if(ADRC_TARGET_CORE STREQUAL "m4f")
  add_subdirectory(stm32f4)
elseif(ADRC_TARGET_CORE STREQUAL "m0plus")
  add_subdirectory(microbit)
  add_subdirectory(rp2040)
else()
  message(FATAL_ERROR "boards: unknown ADRC_TARGET_CORE '${ADRC_TARGET_CORE}' (toolchains/ sets it)")
endif()
