# A tiny firmware-style consumer of adrc::core. ADRC_CONSUME selects how it
# gets the library: find_package (after cmake --install), add_subdirectory or
# FetchContent. The three lines a user writes are marked.
cmake_minimum_required(VERSION 3.22)
project(adrc_consumer LANGUAGES CXX)
set(ADRC_CONSUME "find_package" CACHE STRING "find_package | add_subdirectory | fetchcontent")

if(ADRC_CONSUME STREQUAL "find_package")
  find_package(adrc 0.1 REQUIRED)                          # <- line 1
elseif(ADRC_CONSUME STREQUAL "add_subdirectory")
  add_subdirectory(${ADRC_SOURCE_DIR} adrc)                # <- line 1
elseif(ADRC_CONSUME STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(adrc GIT_REPOSITORY ${ADRC_SOURCE_DIR} GIT_TAG HEAD)  # <- line 1
  FetchContent_MakeAvailable(adrc)                         # <- line 2
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE adrc::core)         # <- the last line
set_target_properties(consumer PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
