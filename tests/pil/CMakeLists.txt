# Processor-in-the-loop tests (docs/pil.md): `adrc pil` (the host tool, built
# with the host's compiler by tests/target/host, the ExternalProject of the
# target tests) against `adrc sim`, with the PIL image of this core's QEMU
# board (pil/). Label `pil`; about 25 s per core in all.
if(NOT TARGET adrc_target_host_tools OR NOT TARGET adrc_pil_${ADRC_PIL_QEMU_BOARD})
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
get_filename_component(pil_qemu_dir ${ADRC_QEMU_SYSTEM} DIRECTORY)
set(pil_adrc ${ADRC_TARGET_HOST_TOOLS_DIR}/adrc/sim/tools/adrc)
set(board ${ADRC_PIL_QEMU_BOARD})
foreach(mode q15 float faults foreign port silent protocol)
  add_test(NAME pil_${mode}_${board}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/pil_test.py ${mode} --adrc ${pil_adrc}
            --preset ${ADRC_TARGET_CORE} --image $<TARGET_FILE:adrc_pil_${board}> --qemu-dir ${pil_qemu_dir}
            --work ${CMAKE_CURRENT_BINARY_DIR}/${mode})
  set_tests_properties(pil_${mode}_${board} PROPERTIES TIMEOUT 120 LABELS "pil;target;${board}")
endforeach()

# The RP2040's PIL image (built only): its UF2, block structure and content.
if(TARGET adrc_pil_rp2040)
  get_target_property(uf2_base adrc_board_rp2040 ADRC_UF2_BASE)
  get_target_property(uf2_limit adrc_board_rp2040 ADRC_UF2_LIMIT)
  get_target_property(uf2_family adrc_board_rp2040 ADRC_UF2_FAMILY_ID)
  get_target_property(uf2_check adrc_uf2_tools ADRC_CHECK)
  get_target_property(pil_rp2040_dir adrc_pil_rp2040 BINARY_DIR)
  add_test(NAME pil_image_rp2040_uf2
    COMMAND ${uf2_check} --self-test ${pil_rp2040_dir}/adrc_pil_rp2040.uf2 ${pil_rp2040_dir}/adrc_pil_rp2040.bin
            ${uf2_base} ${uf2_limit} ${uf2_family})
  set_tests_properties(pil_image_rp2040_uf2 PROPERTIES TIMEOUT 30 LABELS "pil;host;rp2040")
endif()
