# A tiny C consumer of adrc::c (the C API), as a CubeMX-style C project uses
# it. adrc::c is compiled C++ (src/adrc_c.cpp): the project enables CXX for
# it, its own sources stay C. ADRC_CONSUME as in ../project.
cmake_minimum_required(VERSION 3.22)
project(adrc_c_consumer LANGUAGES C CXX)
set(ADRC_CONSUME "find_package" CACHE STRING "find_package | add_subdirectory | fetchcontent")

if(ADRC_CONSUME STREQUAL "find_package")
  find_package(adrc 0.1 REQUIRED)
elseif(ADRC_CONSUME STREQUAL "add_subdirectory")
  add_subdirectory(${ADRC_SOURCE_DIR} adrc)
elseif(ADRC_CONSUME STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(adrc GIT_REPOSITORY ${ADRC_SOURCE_DIR} GIT_TAG HEAD)
  FetchContent_MakeAvailable(adrc)
endif()

add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE adrc::c)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
