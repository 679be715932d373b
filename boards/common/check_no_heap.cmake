# Post-build check: fails if an image references the heap or C++ exceptions.
#   cmake -DNM=<nm> -DELF=<image> [-DKEEP_ON_FAILURE=ON] -P check_no_heap.cmake
# The image is deleted on failure (unless KEEP_ON_FAILURE), so that the next
# build links it again and fails again instead of finding it up to date.
execute_process(COMMAND "${NM}" "${ELF}" OUTPUT_VARIABLE symbols RESULT_VARIABLE nm_result)
if(NOT nm_result EQUAL 0)
  message(FATAL_ERROR "check_no_heap: ${NM} ${ELF} failed (${nm_result})")
endif()

# C allocation (and newlib's reentrant forms), operator new/delete in every
# form (_Znwj, _Znaj, _ZdlPv, _ZdaPv and their sized/aligned/nothrow
# variants), and the exception machinery that allocates.
set(forbidden_regex
  "^(malloc|free|calloc|realloc|reallocf|memalign|aligned_alloc|posix_memalign|valloc|pvalloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_memalign_r|_sbrk|_sbrk_r|_Znwj.*|_Znaj.*|_ZdlPv.*|_ZdaPv.*|__cxa_allocate_exception|__cxa_throw|__cxa_rethrow|__cxa_begin_catch)$")

string(REPLACE "\n" ";" lines "${symbols}")
set(found "")
foreach(line IN LISTS lines)
  # nm prints "<address> <type> <name>" or "         U <name>".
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
  # One unwrapped line (FATAL_ERROR text is wrapped), for people and for the
  # test that greps it.
  message("check_no_heap: ${ELF}: uses the heap or exceptions: ${found_text}")
  message(FATAL_ERROR "check_no_heap: failed")
endif()
message(STATUS "check_no_heap: ${ELF}: no heap, no exceptions")
