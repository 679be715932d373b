# ctest driver: cmake -DCOMMAND_A=<qemu ...|-kernel|a.elf> -DCOMMAND_B=<... b.elf> -DPREFIX=<line prefix>
#   -P run_and_compare.cmake
# Runs two images ('|'-separated commands); passes when both exit 0 and print
# the same lines starting with PREFIX (at least one; stdout or semihosting's stderr).
foreach(which A B)
  string(REPLACE "|" ";" command "${COMMAND_${which}}")
  execute_process(COMMAND ${command} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  message("--- image ${which}\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "image ${which} exited with '${rc}'")
  endif()
  string(REGEX MATCHALL "${PREFIX}[^\r\n]*" lines_${which} "${out}${err}")
  if(NOT lines_${which})
    message(FATAL_ERROR "image ${which} printed no '${PREFIX}' line")
  endif()
endforeach()
if(NOT lines_A STREQUAL lines_B)
  message(FATAL_ERROR "the images differ:\n  A: ${lines_A}\n  B: ${lines_B}")
endif()
list(LENGTH lines_A n)
message("the two images agree on ${n} '${PREFIX}' lines")
