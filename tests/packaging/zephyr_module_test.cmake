# The Zephyr module's CMake file (zephyr/CMakeLists.txt) under stand-ins for
# the Zephyr functions it may call, which record their arguments.
#
#   cmake -DSOURCE_DIR=<adrc> -P zephyr_module_test.cmake
#
# With CONFIG_ADRC=y it must put include/ on the include path and compile
# src/adrc_c.cpp into a library, and nothing else: no other source, no other
# directory, no compile option or definition (a function without a stand-in
# here stops the script as an unknown command). Without CONFIG_ADRC it must
# do nothing. Zephyr itself is not run.
cmake_minimum_required(VERSION 3.22)
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)

macro(record what)
  foreach(arg ${ARGN})
    get_filename_component(path "${arg}" ABSOLUTE BASE_DIR "${SOURCE_DIR}/zephyr")
    list(APPEND recorded_${what} "${path}")
  endforeach()
endmacro()
function(zephyr_library)
  if(ARGN)
    message(FATAL_ERROR "zephyr_library() takes no arguments (got ${ARGN})")
  endif()
  set(library_calls "${library_calls};zephyr_library" PARENT_SCOPE)
endfunction()
function(zephyr_library_named name)
  set(library_calls "${library_calls};zephyr_library_named(${name})" PARENT_SCOPE)
endfunction()
macro(zephyr_library_sources)
  if(NOT library_calls)
    message(FATAL_ERROR "zephyr_library_sources() before zephyr_library()")
  endif()
  record(sources ${ARGN})
endmacro()
macro(zephyr_sources)
  record(sources ${ARGN})
endmacro()
macro(zephyr_include_directories)
  record(includes ${ARGN})
endmacro()
macro(zephyr_library_include_directories)
  record(includes ${ARGN})
endmacro()

function(fail text)
  message(FATAL_ERROR "zephyr/CMakeLists.txt: ${text}")
endfunction()

# Without CONFIG_ADRC: nothing.
unset(CONFIG_ADRC)
set(library_calls "")
set(recorded_sources "")
set(recorded_includes "")
include("${SOURCE_DIR}/zephyr/CMakeLists.txt")
if(library_calls OR recorded_sources OR recorded_includes)
  fail("without CONFIG_ADRC it added ${library_calls} ${recorded_sources} ${recorded_includes}")
endif()
message(STATUS "CONFIG_ADRC unset: nothing added")

# With CONFIG_ADRC=y: include/ and src/adrc_c.cpp.
set(CONFIG_ADRC y)
include("${SOURCE_DIR}/zephyr/CMakeLists.txt")
list(REMOVE_ITEM library_calls "")
if(NOT library_calls STREQUAL "zephyr_library")
  fail("expected one zephyr_library(), got '${library_calls}'")
endif()
if(NOT recorded_includes STREQUAL "${SOURCE_DIR}/include")
  fail("include directories '${recorded_includes}', expected ${SOURCE_DIR}/include")
endif()
if(NOT recorded_sources STREQUAL "${SOURCE_DIR}/src/adrc_c.cpp")
  fail("sources '${recorded_sources}', expected ${SOURCE_DIR}/src/adrc_c.cpp")
endif()
foreach(path IN LISTS recorded_includes recorded_sources)
  if(NOT EXISTS "${path}")
    fail("${path} does not exist")
  endif()
endforeach()
message(STATUS "CONFIG_ADRC=y: include ${recorded_includes}; library sources ${recorded_sources}")
