# ctest driver: cmake -DMODE=<find_package|add_subdirectory|fetchcontent>
#   -DSOURCE_DIR=<adrc source> -DPROJECT_DIR=<consumer project> -DWORK_DIR=<scratch> -P run_consumer.cmake
# Builds the consumer project the way a user would and runs it.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

set(consumer_args -DADRC_CONSUME=${MODE} -DADRC_SOURCE_DIR=${SOURCE_DIR})
if(MODE STREQUAL "find_package")
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/adrc-build" -DADRC_BUILD_TESTS=OFF
      -DADRC_BUILD_SIM=OFF -DCMAKE_INSTALL_PREFIX=${WORK_DIR}/prefix)
  run(${CMAKE_COMMAND} --install "${WORK_DIR}/adrc-build")
  list(APPEND consumer_args -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
endif()
run(${CMAKE_COMMAND} -S "${PROJECT_DIR}" -B "${WORK_DIR}/consumer-build" ${consumer_args})
run(${CMAKE_COMMAND} --build "${WORK_DIR}/consumer-build")
run("${WORK_DIR}/consumer-build/consumer")
message(STATUS "consumer via ${MODE}: built and ran")
