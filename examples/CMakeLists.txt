# The examples build for their cores in the cross presets (ctest entries):
#   m4f:    example_stm32cube_c  (examples/stm32cube_c: CubeMX-style C, the C API)
#   m0plus: example_pico_cpp     (examples/pico_cpp: pico-sdk-style C++, adrc::core)
# Each is configured and built as its own project (build_example.cmake).
if(ADRC_TARGET_CORE STREQUAL "m4f")
  set(example stm32cube_c)
elseif(ADRC_TARGET_CORE STREQUAL "m0plus")
  set(example pico_cpp)
else()
  return()
endif()
get_property(boards_common GLOBAL PROPERTY ADRC_BOARDS_COMMON_DIR)
add_test(NAME example_${example}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/${example}
          -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/${example} -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE}
          "-DGENERATOR=${CMAKE_GENERATOR}" -DADRC_DIR=${PROJECT_SOURCE_DIR} -DELF=${example}.elf
          -DNM=${CMAKE_NM} -DSIZE=${ADRC_TARGET_SIZE} -DHEAP_CHECK=${boards_common}/check_no_heap.cmake
          -DSOFT_DOUBLE_CHECK=${boards_common}/check_no_soft_double.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_example.cmake)
set_tests_properties(example_${example} PROPERTIES TIMEOUT 300 LABELS "example;${ADRC_TARGET_CORE}")
