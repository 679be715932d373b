# The ESP-IDF component's CMake file (packaging/esp-idf/adrc/CMakeLists.txt) under
# a stand-in for idf_component_register(), which records its arguments.
#
#   cmake -DSOURCE_DIR=<adrc> -P esp_idf_component_test.cmake
#
# It must register one component whose only source is src/adrc_c.cpp and
# whose only include directory is include/, with no other argument (no
# REQUIRES, no private include directory, no embedded file); any other call
# stops the script (an unknown command in script mode). The paths are
# resolved as ESP-IDF resolves them, relative to the component's directory.
# Run twice, as ESP-IDF runs a component's CMakeLists.txt twice (early
# expansion, then the build). ESP-IDF itself is not run.
cmake_minimum_required(VERSION 3.22)
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
set(component_dir "${SOURCE_DIR}/packaging/esp-idf/adrc")

function(idf_component_register)
  # idf_component_register()'s keywords (ESP-IDF 5); only the first two may be used.
  set(others SRC_DIRS EXCLUDE_SRCS PRIV_INCLUDE_DIRS REQUIRES PRIV_REQUIRES LDFRAGMENTS EMBED_FILES EMBED_TXTFILES
      KCONFIG KCONFIG_PROJBUILD SDKCONFIG_RENAME)
  cmake_parse_arguments(ARG "WHOLE_ARCHIVE" "" "SRCS;INCLUDE_DIRS;${others}" ${ARGN})
  foreach(keyword IN LISTS others)
    if(DEFINED ARG_${keyword})
      message(FATAL_ERROR "idf_component_register: ${keyword} ${ARG_${keyword}}: only SRCS and INCLUDE_DIRS expected")
    endif()
  endforeach()
  if(ARG_UNPARSED_ARGUMENTS OR ARG_WHOLE_ARCHIVE OR ARG_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "idf_component_register: unexpected arguments "
                        "${ARG_UNPARSED_ARGUMENTS} ${ARG_KEYWORDS_MISSING_VALUES}")
  endif()
  set(srcs "")
  foreach(src IN LISTS ARG_SRCS)
    get_filename_component(path "${src}" ABSOLUTE BASE_DIR "${component_dir}")
    list(APPEND srcs "${path}")
  endforeach()
  set(dirs "")
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    get_filename_component(path "${dir}" ABSOLUTE BASE_DIR "${component_dir}")
    list(APPEND dirs "${path}")
  endforeach()
  set(registered "${registered};x" PARENT_SCOPE)
  set(recorded_srcs "${srcs}" PARENT_SCOPE)
  set(recorded_dirs "${dirs}" PARENT_SCOPE)
endfunction()

foreach(pass early build)
  if(pass STREQUAL "early")
    set(CMAKE_BUILD_EARLY_EXPANSION 1)
  else()
    unset(CMAKE_BUILD_EARLY_EXPANSION)
  endif()
  set(registered "")
  set(recorded_srcs "")
  set(recorded_dirs "")
  include("${component_dir}/CMakeLists.txt")
  if(NOT registered STREQUAL ";x")
    message(FATAL_ERROR "${pass}: expected one idf_component_register(), got '${registered}'")
  endif()
  if(NOT recorded_srcs STREQUAL "${SOURCE_DIR}/src/adrc_c.cpp")
    message(FATAL_ERROR "${pass}: SRCS '${recorded_srcs}', expected ${SOURCE_DIR}/src/adrc_c.cpp")
  endif()
  if(NOT recorded_dirs STREQUAL "${SOURCE_DIR}/include")
    message(FATAL_ERROR "${pass}: INCLUDE_DIRS '${recorded_dirs}', expected ${SOURCE_DIR}/include")
  endif()
  foreach(path IN LISTS recorded_srcs recorded_dirs)
    if(NOT EXISTS "${path}")
      message(FATAL_ERROR "${pass}: ${path} does not exist")
    endif()
  endforeach()
  message(STATUS "${pass}: SRCS ${recorded_srcs}; INCLUDE_DIRS ${recorded_dirs}")
endforeach()
