# One compile_mistake_* test (tests/core/CMakeLists.txt): compiles
# compile_checks/named_quantities.cpp with -DCASE_<CASE> and passes only when
# the compiler refuses it with a diagnostic that matches EXPECT (the cause:
# the types the mistake confuses). Without CASE it is the control: the
# correct forms must compile. A mistake that compiles fails the test, and
# so does a refusal for another reason.
# cmake -DCXX=... -DINCLUDE_DIR=... -DSOURCE=... [-DCASE=... -DEXPECT=<regex>] -P compile_mistake.cmake
set(flags -std=c++17 -Wall -Wextra -Wpedantic -Werror -fsyntax-only -I${INCLUDE_DIR})
if(CASE)
  list(APPEND flags -DCASE_${CASE})
endif()
execute_process(COMMAND ${CXX} ${flags} ${SOURCE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT CASE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the correct forms do not compile:\n${out}")
  endif()
  message(STATUS "the correct forms compile")
  return()
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "CASE_${CASE} compiled: the mistake is not caught")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "CASE_${CASE} was refused, but not for the expected cause (no match for \"${EXPECT}\"):\n${out}")
endif()
message(STATUS "CASE_${CASE} refused as expected (\"${EXPECT}\")")
