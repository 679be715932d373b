# RP2040 (Cortex-M0+): a RAM-only image (.elf) and its UF2 (.uf2), built but
# not run (QEMU has no RP2040). The UF2 tools are host programs of this build.
# UF2 blocks for RAM: main SRAM 0x20000000 ... 0x20042000 (datasheet 2.8.4.2).
adrc_add_board(rp2040
  SOURCES board.cpp entry.cpp vectors.cpp
  LINKER_SCRIPT rp2040.ld
  UF2_FAMILY_ID 0xe48bff56
  UF2_BASE 0x20000000
  UF2_LIMIT 0x20042000)

# Host tools, compiled with the host's C++ compiler (this build's compiler
# is the cross compiler).
find_program(ADRC_HOST_CXX NAMES c++ g++ clang++ REQUIRED)
set(host_flags -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
foreach(tool uf2_pack uf2_check)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${tool}
    COMMAND ${ADRC_HOST_CXX} ${host_flags} -o ${CMAKE_CURRENT_BINARY_DIR}/${tool}
            ${CMAKE_CURRENT_SOURCE_DIR}/uf2/${tool}.cpp
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uf2/${tool}.cpp
    COMMENT "Building host tool ${tool}"
    VERBATIM)
endforeach()
add_custom_target(adrc_uf2_tools
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/uf2_pack ${CMAKE_CURRENT_BINARY_DIR}/uf2_check)
set_target_properties(adrc_uf2_tools PROPERTIES
  ADRC_PACK ${CMAKE_CURRENT_BINARY_DIR}/uf2_pack
  ADRC_CHECK ${CMAKE_CURRENT_BINARY_DIR}/uf2_check)
