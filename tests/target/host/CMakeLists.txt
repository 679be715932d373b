# Host programs of the target tests: built with the host's compiler by the
# cross builds (tests/target/CMakeLists.txt adds this directory as an
# ExternalProject), because they need the reference models (sim/, Eigen),
# which a cross build cannot compile.
#   cmake -S tests/target/host -B <dir> -DADRC_SOURCE_DIR=<repository root>
cmake_minimum_required(VERSION 3.22)
project(adrc_target_host_tools LANGUAGES CXX)

if(NOT ADRC_SOURCE_DIR)
  message(FATAL_ERROR "tests/target/host: -DADRC_SOURCE_DIR=<repository root> is required")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(ADRC_BUILD_SIM ON CACHE BOOL "the reference models" FORCE)
set(ADRC_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(ADRC_INSTALL OFF CACHE BOOL "" FORCE)
add_subdirectory(${ADRC_SOURCE_DIR} adrc EXCLUDE_FROM_ALL)

add_executable(closed_loop_check closed_loop_check.cpp)
target_include_directories(closed_loop_check PRIVATE ${ADRC_SOURCE_DIR}/tests/target)
target_link_libraries(closed_loop_check PRIVATE adrc::sim)
target_compile_options(closed_loop_check PRIVATE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)

# The relay experiment's host run (relay_tuner_target_test).
add_executable(relay_tuner_check relay_tuner_check.cpp)
target_include_directories(relay_tuner_check PRIVATE ${ADRC_SOURCE_DIR}/tests/target)
target_link_libraries(relay_tuner_check PRIVATE adrc::core)
target_compile_options(relay_tuner_check PRIVATE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)
# The `adrc` command line, for the processor-in-the-loop tests (tests/pil:
# adrc pil against adrc sim).
add_custom_target(adrc_cli_for_pil ALL)
add_dependencies(adrc_cli_for_pil adrc)
