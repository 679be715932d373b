# Shared by the post-build symbol checks (check_no_heap.cmake,
# check_no_soft_double.cmake): fails if the image defines or references a
# symbol matching `regex`, deleting it first unless KEEP_ON_FAILURE, so that
# the next build links it again and fails again instead of finding it up to date.
function(adrc_check_forbidden_symbols check regex found_what ok_what)
  execute_process(COMMAND "${NM}" "${ELF}" OUTPUT_VARIABLE symbols RESULT_VARIABLE nm_result)
  if(NOT nm_result EQUAL 0)
    message(FATAL_ERROR "${check}: ${NM} ${ELF} failed (${nm_result})")
  endif()
  string(REPLACE "\n" ";" lines "${symbols}")
  set(found "")
  foreach(line IN LISTS lines)
    # nm prints "<address> <type> <name>" or "         U <name>".
    if(line MATCHES "^[0-9a-fA-F ]+ [A-Za-z] ([^ ]+)$")
      set(name "${CMAKE_MATCH_1}")
      if(name MATCHES "${regex}")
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
    # One unwrapped line (FATAL_ERROR text is wrapped), for people and for the
    # tests that grep it.
    message("${check}: ${ELF}: ${found_what}: ${found_text}")
    message(FATAL_ERROR "${check}: failed")
  endif()
  message(STATUS "${check}: ${ELF}: ${ok_what}")
endfunction()
