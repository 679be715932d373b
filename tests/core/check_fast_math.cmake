# CTest script (cmake -P): the headers and the fast-math flags
# (docs/reliability.md, section 8). Two modes:
#
#   MODE=refused: every public header, compiled on its own with each flag set
#     that removes IEEE 754 semantics (-ffast-math, -Ofast, -ffinite-math-only;
#     with GCC also -funsafe-math-optimizations and -fassociative-math, which
#     GCC announces by __ASSOCIATIVE_MATH__), must fail with the library's
#     message naming the flags. Positive control: the same header without the
#     flags compiles (so a wrong include path cannot pass as a refusal).
#   MODE=probe: tests/core/fast_math_nan_probe.cpp, built with every other
#     part of -ffast-math (which the headers accept), must keep the NaN
#     protection of every float controller: it runs and prints PASS.
#
# Variables: CXX (the compiler), CXX_ID (CMAKE_CXX_COMPILER_ID), INCLUDE_DIR
# (the library's include/), WORK_DIR, and for MODE=probe PROBE_SOURCE.
cmake_minimum_required(VERSION 3.22)
foreach(var CXX CXX_ID INCLUDE_DIR WORK_DIR MODE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_fast_math.cmake: ${var} not set")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK_DIR}")

if(MODE STREQUAL "refused")
  set(flag_sets "-ffast-math" "-Ofast" "-ffinite-math-only")
  if(CXX_ID STREQUAL "GNU")
    list(APPEND flag_sets "-funsafe-math-optimizations" "-fassociative-math -fno-signed-zeros -fno-trapping-math")
  endif()
  file(GLOB headers RELATIVE "${INCLUDE_DIR}" "${INCLUDE_DIR}/adrc/*.hpp")
  list(SORT headers)
  list(LENGTH headers n_headers)
  if(n_headers LESS 10)
    message(FATAL_ERROR "only ${n_headers} public headers found in ${INCLUDE_DIR}/adrc")
  endif()
  set(failures 0)
  set(checked 0)
  foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER "${header}" id)
    set(src "${WORK_DIR}/${id}.cpp")
    file(WRITE "${src}" "#include \"${header}\"\nint adrc_fast_math_check_unit = 0;\n")
    execute_process(COMMAND "${CXX}" -std=c++17 -fsyntax-only "-I${INCLUDE_DIR}" "${src}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(SEND_ERROR "${header}: does not compile without fast-math flags (control):\n${err}")
      math(EXPR failures "${failures} + 1")
    endif()
    foreach(flags IN LISTS flag_sets)
      separate_arguments(flag_list UNIX_COMMAND "${flags}")
      execute_process(COMMAND "${CXX}" -std=c++17 -fsyntax-only -Wfatal-errors ${flag_list} "-I${INCLUDE_DIR}" "${src}"
                      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
      math(EXPR checked "${checked} + 1")
      if(rc EQUAL 0)
        message(SEND_ERROR "${header} with ${flags}: compiled, must be refused")
        math(EXPR failures "${failures} + 1")
      elseif(NOT err MATCHES "adrc needs IEEE 754 NaN and infinity semantics" OR
             NOT err MATCHES "-ffast-math" OR NOT err MATCHES "-ffinite-math-only" OR
             NOT err MATCHES "__FAST_MATH__" OR NOT err MATCHES "__FINITE_MATH_ONLY__")
        message(SEND_ERROR "${header} with ${flags}: refused, but not with the library's message:\n${err}")
        math(EXPR failures "${failures} + 1")
      endif()
    endforeach()
  endforeach()
  if(failures GREATER 0)
    message(FATAL_ERROR "${failures} failure(s) of ${checked} refusals and ${n_headers} controls")
  endif()
  list(LENGTH flag_sets n_sets)
  message(STATUS "${n_headers} headers, each refused with the message under ${n_sets} flag sets (${checked} refusals); each compiles without them")
elseif(MODE STREQUAL "probe")
  # -ffast-math without -ffinite-math-only and -fassociative-math: the
  # headers accept these, so they must not cost the protection.
  set(flags -O2 -fno-math-errno -fno-signed-zeros -fno-trapping-math -freciprocal-math -ffp-contract=fast)
  if(CXX_ID STREQUAL "GNU")
    list(APPEND flags -fcx-limited-range)
  endif()
  set(exe "${WORK_DIR}/fast_math_nan_probe")
  execute_process(COMMAND "${CXX}" -std=c++17 ${flags} "-I${INCLUDE_DIR}" "${PROBE_SOURCE}" -o "${exe}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the probe does not build with ${flags}:\n${err}")
  endif()
  execute_process(COMMAND "${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "PASS: 0 failure")
    message(FATAL_ERROR "the NaN protection fails when built with ${flags}")
  endif()
else()
  message(FATAL_ERROR "MODE must be refused or probe")
endif()
