# The float step paths call no block copy: none of memcpy, memmove and their
# __aeabi_ forms is among the functions a step path reaches.
#
#   cmake -DDISASM_DIR=<dir> -DSTEPS=<name>[|<name>...] -P check_no_memcpy.cmake
#
# DISASM_DIR holds <name>.s per step path as step_footprint.cmake writes it:
# the list of every function the path reaches ("@ <symbol>: ...") and their
# disassembly. Fails on the first copy routine found, naming the path.
cmake_minimum_required(VERSION 3.22)
foreach(var DISASM_DIR STEPS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_no_memcpy.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" steps "${STEPS}")
set(copy_routines "(memcpy|memmove|__aeabi_memcpy[48]?|__aeabi_memmove[48]?)")
set(failures "")
foreach(step IN LISTS steps)
  set(file "${DISASM_DIR}/${step}.s")
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "check_no_memcpy: no ${file} (build the benchmark image first)")
  endif()
  file(READ "${file}" text)
  if(text MATCHES "(^|\n)@ ${copy_routines}:" OR text MATCHES "<${copy_routines}>")
    list(APPEND failures "${step} (${CMAKE_MATCH_2}${CMAKE_MATCH_1})")
  else()
    message(STATUS "${step}: no memcpy or memmove on the step path")
  endif()
endforeach()
if(failures)
  message(FATAL_ERROR "step paths that copy a block through a library call: ${failures}")
endif()
