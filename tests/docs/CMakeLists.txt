# Every C++ and C code block of README.md and docs/*.md compiles as written
# (compile_snippets.py; board snippets against the declaration-only stubs in
# stubs/). C blocks with the system's C compiler (the project itself is C++).
find_program(ADRC_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(ADRC_DOCS_CC NAMES cc gcc clang REQUIRED)
add_test(NAME docs_code_blocks_compile
  COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compile_snippets.py ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/snippets ${CMAKE_CXX_COMPILER} ${ADRC_DOCS_CC})
set_tests_properties(docs_code_blocks_compile PROPERTIES TIMEOUT 300)
# The checker fails a block that does not compile (fixture/README.md).
add_test(NAME docs_code_blocks_detects_a_broken_block
  COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compile_snippets.py ${CMAKE_CURRENT_SOURCE_DIR}/fixture
          ${CMAKE_CURRENT_BINARY_DIR}/fixture_snippets ${CMAKE_CXX_COMPILER} ${ADRC_DOCS_CC})
set_tests_properties(docs_code_blocks_detects_a_broken_block PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL README.md:10 \\(cpp\\).*2 code blocks, 1 failed" TIMEOUT 60)
# Every table row has its header's number of cells (check_tables.py), and
# the checker finds a malformed row (table_fixture/README.md).
add_test(NAME docs_tables_well_formed
  COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_tables.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs_tables_detects_a_malformed_row
  COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_tables.py ${CMAKE_CURRENT_SOURCE_DIR}/table_fixture)
set_tests_properties(docs_tables_detects_a_malformed_row PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL README.md:6: 5 cells, the header \\(line 3\\) has 3")
