# The vcpkg port (packaging/vcpkg/ports/adrc/portfile.cmake) under stand-ins
# for the vcpkg helpers it calls, which do what vcpkg would with them here:
#
#   cmake -DSOURCE_DIR=<adrc> -DWORK_DIR=<scratch> -DCONSUMERS=<project>[|<project>...]
#         -P vcpkg_port_test.cmake
#
# vcpkg_cmake_configure: every -DADRC_* option the port passes must be an
#   option or cache variable of the project's CMakeLists.txt, ADRC_INSTALL=ON
#   and ADRC_BUILD_TESTS=OFF among them; then the real configure (Release,
#   prefix = the package directory, as vcpkg's CURRENT_PACKAGES_DIR).
# vcpkg_cmake_install: the real build of the install target.
# vcpkg_cmake_config_fixup: the package's CMake files must already lie in
#   share/<name> (where vcpkg keeps them), and name no absolute path of the
#   package directory (a vcpkg package is relocated into installed/).
# vcpkg_install_copyright: the licence as share/<name>/copyright.
# Then the installed tree is checked (headers, the C API's source, the
# package version = the port's version, no debug/ and no lib/), copied
# elsewhere (as vcpkg copies a package into installed/<triplet>), and each
# consumer project (tests/consumer) configured with find_package(adrc)
# against the copy, built and run. vcpkg itself is not run.
cmake_minimum_required(VERSION 3.22)
foreach(var SOURCE_DIR WORK_DIR CONSUMERS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "vcpkg_port_test.cmake: -D${var}=... is required")
  endif()
endforeach()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
set(port_dir "${SOURCE_DIR}/packaging/vcpkg/ports/adrc")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

# What vcpkg sets for a portfile.
file(READ "${port_dir}/vcpkg.json" manifest)
string(JSON PORT GET "${manifest}" name)
string(JSON VERSION GET "${manifest}" version)
set(CURRENT_PACKAGES_DIR "${WORK_DIR}/packages/${PORT}_x64-linux")
set(CURRENT_BUILDTREES_DIR "${WORK_DIR}/buildtrees/${PORT}")
set(TARGET_TRIPLET x64-linux)

# The project's options and cache variables named ADRC_*.
file(STRINGS "${SOURCE_DIR}/CMakeLists.txt" declarations REGEX "^ *(option|set)\\(ADRC_[A-Z0-9_]+ ")
set(project_options "")
foreach(d IN LISTS declarations)
  if(d MATCHES "^ *option\\((ADRC_[A-Z0-9_]+) ")  # (CMake's if() evaluates both sides of an OR)
    list(APPEND project_options "${CMAKE_MATCH_1}")
  elseif(d MATCHES "^ *set\\((ADRC_[A-Z0-9_]+) .*CACHE")
    list(APPEND project_options "${CMAKE_MATCH_1}")
  endif()
endforeach()

function(vcpkg_cmake_configure)
  cmake_parse_arguments(ARG "" "SOURCE_PATH" "OPTIONS;OPTIONS_RELEASE;OPTIONS_DEBUG" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "vcpkg_cmake_configure: unexpected arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  get_filename_component(src "${ARG_SOURCE_PATH}" ABSOLUTE)
  if(NOT src STREQUAL SOURCE_DIR)
    message(FATAL_ERROR "vcpkg_cmake_configure: SOURCE_PATH ${src} is not the checkout ${SOURCE_DIR}")
  endif()
  if(NOT VCPKG_BUILD_TYPE STREQUAL "release")
    message(FATAL_ERROR "vcpkg_cmake_configure: the port should build the release configuration only "
                        "(VCPKG_BUILD_TYPE '${VCPKG_BUILD_TYPE}')")
  endif()
  set(options ${ARG_OPTIONS} ${ARG_OPTIONS_RELEASE})
  foreach(o IN LISTS options)
    if(o MATCHES "^-D(ADRC_[A-Z0-9_]+)(:[A-Z]+)?=")
      if(NOT CMAKE_MATCH_1 IN_LIST project_options)
        message(FATAL_ERROR "vcpkg_cmake_configure: ${CMAKE_MATCH_1} is not an option of the project "
                            "(options: ${project_options})")
      endif()
    elseif(NOT o MATCHES "^-DCMAKE_")
      message(FATAL_ERROR "vcpkg_cmake_configure: unexpected option '${o}'")
    endif()
  endforeach()
  foreach(required -DADRC_INSTALL=ON -DADRC_BUILD_TESTS=OFF)
    if(NOT required IN_LIST options)
      message(FATAL_ERROR "vcpkg_cmake_configure: the port must pass ${required}")
    endif()
  endforeach()
  message(STATUS "vcpkg_cmake_configure: ${options}")
  run(${CMAKE_COMMAND} -S "${src}" -B "${CURRENT_BUILDTREES_DIR}/${TARGET_TRIPLET}-rel" -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_INSTALL_PREFIX=${CURRENT_PACKAGES_DIR}" ${options})
endfunction()

function(vcpkg_cmake_install)
  run(${CMAKE_COMMAND} --build "${CURRENT_BUILDTREES_DIR}/${TARGET_TRIPLET}-rel" --target install)
endfunction()

function(vcpkg_cmake_config_fixup)
  cmake_parse_arguments(ARG "" "PACKAGE_NAME;CONFIG_PATH" "" ${ARGN})
  if(NOT ARG_PACKAGE_NAME)
    set(ARG_PACKAGE_NAME "${PORT}")
  endif()
  if(NOT ARG_CONFIG_PATH)
    set(ARG_CONFIG_PATH "share/${ARG_PACKAGE_NAME}")
  endif()
  if(NOT ARG_CONFIG_PATH STREQUAL "share/${ARG_PACKAGE_NAME}")
    message(FATAL_ERROR "vcpkg_cmake_config_fixup: CONFIG_PATH ${ARG_CONFIG_PATH}: this stand-in expects the "
                        "project to install its CMake files into share/${ARG_PACKAGE_NAME} (ADRC_INSTALL_CMAKEDIR)")
  endif()
  set(dir "${CURRENT_PACKAGES_DIR}/${ARG_CONFIG_PATH}")
  foreach(f adrcConfig.cmake adrcConfigVersion.cmake adrcTargets.cmake)
    if(NOT EXISTS "${dir}/${f}")
      message(FATAL_ERROR "vcpkg_cmake_config_fixup: no ${dir}/${f}")
    endif()
  endforeach()
  file(GLOB cmake_files "${dir}/*.cmake")
  foreach(f IN LISTS cmake_files)
    file(READ "${f}" text)
    string(FIND "${text}" "${CURRENT_PACKAGES_DIR}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "vcpkg_cmake_config_fixup: ${f} names the package directory: not relocatable")
    endif()
  endforeach()
endfunction()

function(vcpkg_install_copyright)
  cmake_parse_arguments(ARG "" "" "FILE_LIST" ${ARGN})
  list(LENGTH ARG_FILE_LIST n)
  if(NOT n EQUAL 1 OR NOT EXISTS "${ARG_FILE_LIST}")
    message(FATAL_ERROR "vcpkg_install_copyright: FILE_LIST '${ARG_FILE_LIST}' is not one existing file")
  endif()
  file(COPY_FILE "${ARG_FILE_LIST}" "${CURRENT_PACKAGES_DIR}/share/${PORT}/copyright")
endfunction()

include("${port_dir}/portfile.cmake")

# ---- The package ---------------------------------------------------------------
set(pkg "${CURRENT_PACKAGES_DIR}")
foreach(f include/adrc/adrc.hpp include/adrc/adrc.h include/adrc/version.h share/${PORT}/src/adrc_c.cpp
          share/${PORT}/copyright share/${PORT}/adrcConfigVersion.cmake)
  if(NOT EXISTS "${pkg}/${f}")
    message(FATAL_ERROR "the package has no ${f}")
  endif()
endforeach()
foreach(d debug lib bin)
  if(EXISTS "${pkg}/${d}")
    message(FATAL_ERROR "the package has a ${d}/ directory (a header-only port installs include/ and share/)")
  endif()
endforeach()
file(READ "${pkg}/share/${PORT}/adrcConfigVersion.cmake" config_version)
if(NOT config_version MATCHES "set\\(PACKAGE_VERSION \"([^\"]*)\"\\)" OR NOT CMAKE_MATCH_1 STREQUAL VERSION)
  message(FATAL_ERROR "the package's version '${CMAKE_MATCH_1}' is not the port's ${VERSION}")
endif()
message(STATUS "package ${PORT} ${VERSION}: include/adrc, share/${PORT} (version ${CMAKE_MATCH_1})")

# ---- Relocated, then consumed ------------------------------------------------------
set(installed "${WORK_DIR}/installed/${TARGET_TRIPLET}")
file(MAKE_DIRECTORY "${installed}")
file(COPY "${pkg}/include" "${pkg}/share" DESTINATION "${installed}")
file(REMOVE_RECURSE "${pkg}")  # nothing may still point into the package directory
string(REPLACE "|" ";" consumers "${CONSUMERS}")
foreach(project IN LISTS consumers)
  get_filename_component(name "${project}" NAME)
  set(build "${WORK_DIR}/consumer-${name}")
  run(${CMAKE_COMMAND} -S "${project}" -B "${build}" -DADRC_CONSUME=find_package "-DCMAKE_PREFIX_PATH=${installed}")
  run(${CMAKE_COMMAND} --build "${build}")
  run("${build}/consumer")
  message(STATUS "consumer ${name}: found adrc in ${installed}, built and ran")
endforeach()
