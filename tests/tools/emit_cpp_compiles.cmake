# Runs `adrc tune ... --emit cpp` for both orders (with limits and Q15 scales)
# and compiles each result with the project's strict warnings.
# cmake -DADRC_CLI=... -DCXX=... -DINCLUDE_DIR=... -DWORK_DIR=... -P emit_cpp_compiles.cmake
file(MAKE_DIRECTORY ${WORK_DIR})
set(designs
  "--order,1,--tsettle,1,--g,10,--b0,1"
  "--order,1,--tsettle,1,--g,10,--b0,1,--h,0.001,--umin,-1.5,--umax,1.5,--y-scale,2,--u-scale,8"
  "--order,2,--tsettle,5,--g,10,--b0,1,--h,0.001,--y-scale,2,--u-scale,4")
set(index 0)
foreach(design IN LISTS designs)
  string(REPLACE "," " " shown "${design}")
  string(REPLACE "," ";" args "${design}")
  set(source ${WORK_DIR}/config_${index}.cpp)
  execute_process(COMMAND ${ADRC_CLI} tune ${args} --emit cpp OUTPUT_FILE ${source} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "adrc tune ${shown} --emit cpp failed (${rc})")
  endif()
  execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Wconversion -Wshadow
                          -Wdouble-promotion -Werror -I${INCLUDE_DIR} ${source}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the C++ emitted for '${shown}' does not compile:\n${err}")
  endif()
  message(STATUS "compiles: adrc tune ${shown} --emit cpp")
  math(EXPR index "${index} + 1")
endforeach()
