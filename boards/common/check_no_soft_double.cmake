# Post-build check: fails if an image links a double-precision routine of the
# run-time library (soft double: __aeabi_d*, __adddf3 and the like, and the
# conversions to and from double), for images that must not compute in
# double (they take coefficient sets designed at compile time).
#   cmake -DNM=<nm> -DELF=<image> [-DKEEP_ON_FAILURE=ON] -P check_no_soft_double.cmake
# The image is deleted on failure (unless KEEP_ON_FAILURE), so that the next
# build links it again and fails again.
execute_process(COMMAND "${NM}" "${ELF}" OUTPUT_VARIABLE symbols RESULT_VARIABLE nm_result)
if(NOT nm_result EQUAL 0)
  message(FATAL_ERROR "check_no_soft_double: ${NM} ${ELF} failed (${nm_result})")
endif()
set(forbidden_regex
  "^(__aeabi_d[a-z0-9]*|__aeabi_[fil2u]*2d|__aeabi_l2d|__aeabi_ul2d|__aeabi_f2d|__[a-z]*df[0-9]|__[a-z]*df[a-z0-9]*|__extendsfdf2|__truncdfsf2)$")
string(REPLACE "\n" ";" lines "${symbols}")
set(found "")
foreach(line IN LISTS lines)
  if(line MATCHES "^[0-9a-fA-F ]+ [A-Za-z] ([^ ]+)$")
    set(name "${CMAKE_MATCH_1}")
    if(name MATCHES "${forbidden_regex}")
      list(APPEND found "${name}")
    endif()
  endif()
endforeach()
if(found)
  list(REMOVE_DUPLICATES found)
  if(NOT KEEP_ON_FAILURE)
    file(REMOVE "${ELF}")
  endif()
  list(JOIN found ", " found_text)
  message("check_no_soft_double: ${ELF}: links double arithmetic: ${found_text}")
  message(FATAL_ERROR "check_no_soft_double: failed")
endif()
message(STATUS "check_no_soft_double: ${ELF}: no double arithmetic")
