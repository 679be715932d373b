# The processor-in-the-loop image (docs/pil.md): adrc_pil_<board>.elf for the
# core's QEMU board and for its build-only boards (the m0plus build: also
# adrc_pil_rp2040.elf / .uf2, the image to flash on an RP2040). `adrc pil
# --target <preset>` runs build/<preset>/pil/adrc_pil_<board>.elf.
# NO_SOFT_DOUBLE: the image takes designed sets and never designs.
get_property(pil_qemu_board GLOBAL PROPERTY ADRC_QEMU_BOARD)
get_property(pil_build_only GLOBAL PROPERTY ADRC_BUILD_ONLY_BOARDS)
set(ADRC_PIL_QEMU_BOARD ${pil_qemu_board} CACHE INTERNAL "The board whose PIL image tests/pil runs under QEMU")
set(pil_core_m4f 1)
set(pil_core_m0plus 2)
set(pil_core_m3 3)
set(pil_core_m7 4)
set(pil_core_m33 5)
set(pil_core_rv32 6)
foreach(board IN ITEMS ${pil_qemu_board} ${pil_build_only})
  adrc_add_firmware(adrc_pil_${board} BOARD ${board} NO_SOFT_DOUBLE SOURCES pil_firmware.cpp)
  target_include_directories(adrc_pil_${board} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(adrc_pil_${board} PRIVATE ADRC_PIL_CORE=${pil_core_${ADRC_TARGET_CORE}})
  if(board STREQUAL "stm32f4")
    target_compile_definitions(adrc_pil_${board} PRIVATE ADRC_PIL_BOARD_DWT=1)
  endif()
endforeach()
