cmake_minimum_required(VERSION 3.22)
# The version is written once, in include/adrc/version.h; project() takes it
# from there (tests/packaging/version_test.py checks every other place).
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/adrc/version.h" adrc_version_lines
  REGEX "^#define ADRC_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+$")
foreach(part MAJOR MINOR PATCH)
  if(NOT adrc_version_lines MATCHES "ADRC_VERSION_${part} +([0-9]+)")
    message(FATAL_ERROR "adrc: no ADRC_VERSION_${part} in include/adrc/version.h")
  endif()
  set(adrc_version_${part} "${CMAKE_MATCH_1}")
endforeach()
project(adrc VERSION ${adrc_version_MAJOR}.${adrc_version_MINOR}.${adrc_version_PATCH} DESCRIPTION "ADRC and PIDF control runtime for microcontrollers" LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ADRC_IS_TOP_LEVEL ON)
else()
  set(ADRC_IS_TOP_LEVEL OFF)
endif()
include(GNUInstallDirs)

if(CMAKE_CROSSCOMPILING)
  set(ADRC_HOST_DEFAULT OFF)
else()
  set(ADRC_HOST_DEFAULT ${ADRC_IS_TOP_LEVEL})
endif()

option(ADRC_BUILD_TESTS "Build the tests (host: GoogleTest; target: QEMU images)" ${ADRC_IS_TOP_LEVEL})
option(ADRC_BUILD_SIM "Build the host reference models and tools (needs Eigen, CLI11, nlohmann-json)" ${ADRC_HOST_DEFAULT})
if(CMAKE_CROSSCOMPILING AND ADRC_IS_TOP_LEVEL)
  set(ADRC_BOARDS_DEFAULT ON)
else()
  set(ADRC_BOARDS_DEFAULT OFF)
endif()
option(ADRC_BUILD_BOARDS "Build the board support and firmware images (cross builds only)" ${ADRC_BOARDS_DEFAULT})
option(ADRC_BUILD_BENCH "Build the benchmarks" OFF)
option(ADRC_BUILD_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(ADRC_INSTALL "Install and export the adrc package" ${ADRC_IS_TOP_LEVEL})
set(ADRC_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/adrc" CACHE STRING
  "Where the package's CMake files go, relative to the prefix (vcpkg: share/adrc)")

# ---- The core: header-only, C++17, no dependencies ---------------------------
add_library(adrc_core INTERFACE)
add_library(adrc::core ALIAS adrc_core)
set_target_properties(adrc_core PROPERTIES EXPORT_NAME core)
target_compile_features(adrc_core INTERFACE cxx_std_17)
target_include_directories(adrc_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

if(ADRC_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  # The project's own strict warnings; not part of what adrc::core imposes.
  add_library(adrc_warnings INTERFACE)
  target_compile_options(adrc_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)
endif()

# ---- The C API (include/adrc/adrc.h): compiled C++, a static library --------
# adrc::c, for C firmware; adrc::core stays header-only. Built only where
# something links it (EXCLUDE_FROM_ALL). Needs no C++ run-time library: a C
# project links it with its C compiler (docs/c-api.md).
add_library(adrc_c STATIC EXCLUDE_FROM_ALL src/adrc_c.cpp)
add_library(adrc::c ALIAS adrc_c)
target_link_libraries(adrc_c PUBLIC adrc_core)
if(TARGET adrc_warnings)
  target_link_libraries(adrc_c PRIVATE $<BUILD_INTERFACE:adrc_warnings>)
endif()

if(ADRC_BUILD_SIM)
  add_subdirectory(sim)
endif()

if(CMAKE_CROSSCOMPILING AND ADRC_BUILD_BOARDS)
  add_subdirectory(boards)
endif()

if(ADRC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ADRC_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(ADRC_BUILD_BENCH)
  enable_testing()
  add_subdirectory(bench)
endif()

if(ADRC_IS_TOP_LEVEL AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(docs)
endif()

if(ADRC_INSTALL)
  include(CMakePackageConfigHelpers)
  # adrc::c installed as its source: an INTERFACE target that compiles
  # src/adrc_c.cpp into the consumer with the consumer's toolchain and flags
  # (a firmware project's cross compiler), rather than a library built for
  # the machine that ran the install.
  add_library(adrc_c_installed INTERFACE)
  set_target_properties(adrc_c_installed PROPERTIES EXPORT_NAME c)
  target_link_libraries(adrc_c_installed INTERFACE adrc_core)
  target_sources(adrc_c_installed INTERFACE
    $<INSTALL_INTERFACE:$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/adrc/src/adrc_c.cpp>)
  install(TARGETS adrc_core adrc_c_installed EXPORT adrcTargets)
  install(DIRECTORY include/adrc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES src/adrc_c.cpp DESTINATION ${CMAKE_INSTALL_DATADIR}/adrc/src)
  install(EXPORT adrcTargets NAMESPACE adrc:: DESTINATION ${ADRC_INSTALL_CMAKEDIR})
  configure_package_config_file(cmake/adrcConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/adrcConfig.cmake
    INSTALL_DESTINATION ${ADRC_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/adrcConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/adrcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/adrcConfigVersion.cmake
    DESTINATION ${ADRC_INSTALL_CMAKEDIR})
endif()
