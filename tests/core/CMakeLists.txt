# Core tests: everything here needs only adrc::core and GoogleTest.

# Every public header compiles on its own (ETL-style syntax check).
file(GLOB ADRC_PUBLIC_HEADERS RELATIVE "${PROJECT_SOURCE_DIR}/include" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/include/adrc/*.hpp")
set(ADRC_HEADER_CHECK_SOURCES "")
foreach(header IN LISTS ADRC_PUBLIC_HEADERS)
  string(MAKE_C_IDENTIFIER "${header}" id)
  set(src "${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp")
  file(CONFIGURE OUTPUT "${src}" CONTENT "#include \"${header}\"\n")
  list(APPEND ADRC_HEADER_CHECK_SOURCES "${src}")
endforeach()
add_library(header_check OBJECT ${ADRC_HEADER_CHECK_SOURCES})
target_link_libraries(header_check PRIVATE adrc::core adrc_warnings)

adrc_add_gtest(tuning_test tuning_test.cpp)
adrc_add_gtest(adrc_runtime_test adrc_runtime_test.cpp)
adrc_add_gtest(pidf_runtime_test pidf_runtime_test.cpp)
adrc_add_gtest(fixed_point_test fixed_point_test.cpp)
adrc_add_gtest(tick_loop_test tick_loop_test.cpp)
adrc_add_gtest(q15_bit_exact_test q15_bit_exact_test.cpp)
target_include_directories(q15_bit_exact_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/target)
adrc_add_gtest(q15_bit_exact_split_test q15_bit_exact_test.cpp)
target_include_directories(q15_bit_exact_split_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/target)
target_compile_definitions(q15_bit_exact_split_test PRIVATE ADRC_Q15_SPLIT_MULTIPLY)
adrc_add_gtest(q15_runtime_test q15_runtime_test.cpp)
adrc_add_gtest(fixed_point_split_test fixed_point_test.cpp)
target_compile_definitions(fixed_point_split_test PRIVATE ADRC_Q15_SPLIT_MULTIPLY)

# Reliability (docs/reliability.md): the invalid-configuration table, bad input
# at run time (with a two-thread tick-loop test), and no heap in any controller.
find_package(Threads REQUIRED)
adrc_add_gtest(invalid_configuration_test invalid_configuration_test.cpp)
adrc_add_gtest(bad_input_test bad_input_test.cpp LIBS Threads::Threads)
adrc_add_gtest(no_heap_test no_heap_test.cpp)
adrc_add_gtest(q15_saturation_test q15_saturation_test.cpp)
adrc_add_gtest(q15_feedforward_test q15_feedforward_test.cpp)
