# ctest driver: cmake -DSOURCE_DIR=<example> -DBINARY_DIR=<scratch> -DTOOLCHAIN=<file>
#   -DGENERATOR=<generator> -DADRC_DIR=<adrc> -DELF=<name.elf> -DNM=<nm> -DSIZE=<size>
#   -DHEAP_CHECK=<check_no_heap.cmake> -DSOFT_DOUBLE_CHECK=<check_no_soft_double.cmake>
#   -P build_example.cmake
# Configures and builds an example project as a user would (its own
# top-level project, adrc through add_subdirectory) with the core's
# toolchain file; the link must complete (every symbol resolved), and the
# image must use neither the heap nor exceptions, nor link a double-precision
# routine (the examples' controllers take sets made at compile time).
file(REMOVE_RECURSE "${BINARY_DIR}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}"
    -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DCMAKE_BUILD_TYPE=Release -DADRC_DIR=${ADRC_DIR})
run(${CMAKE_COMMAND} --build "${BINARY_DIR}")
run(${CMAKE_COMMAND} -DNM=${NM} -DELF=${BINARY_DIR}/${ELF} -P ${HEAP_CHECK})
run(${CMAKE_COMMAND} -DNM=${NM} -DELF=${BINARY_DIR}/${ELF} -P ${SOFT_DOUBLE_CHECK})
execute_process(COMMAND ${SIZE} ${BINARY_DIR}/${ELF})
message(STATUS "built and linked: ${BINARY_DIR}/${ELF}")
