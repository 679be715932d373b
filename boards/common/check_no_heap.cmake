# Post-build check: fails if an image references the heap or C++ exceptions.
#   cmake -DNM=<nm> -DELF=<image> [-DKEEP_ON_FAILURE=ON] -P check_no_heap.cmake
# The image is deleted on failure (unless KEEP_ON_FAILURE), so that the next
# build links it again and fails again instead of finding it up to date.
include(${CMAKE_CURRENT_LIST_DIR}/forbidden_symbols.cmake)

# C allocation (and newlib's reentrant forms), operator new/delete in every
# form (_Znwj, _Znaj, _ZdlPv, _ZdaPv and their sized/aligned/nothrow
# variants), and the exception machinery that allocates.
adrc_check_forbidden_symbols(check_no_heap
  "^(malloc|free|calloc|realloc|reallocf|memalign|aligned_alloc|posix_memalign|valloc|pvalloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_memalign_r|_sbrk|_sbrk_r|_Znwj.*|_Znaj.*|_ZdlPv.*|_ZdaPv.*|__cxa_allocate_exception|__cxa_throw|__cxa_rethrow|__cxa_begin_catch)$"
  "uses the heap or exceptions" "no heap, no exceptions")
