# The package manifests (docs/packaging.md), tested as far as this machine
# allows without PlatformIO, Zephyr, ESP-IDF or vcpkg: the one version
# everywhere, the manifests' fields and paths, the Zephyr module's and the
# ESP-IDF component's CMake files under recording stand-ins, and the vcpkg
# port's configure + install + find_package under stand-ins that run them.
find_program(ADRC_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

set(version_args --cmake-version ${PROJECT_VERSION})
if(ADRC_INSTALL)
  list(APPEND version_args --config-version ${PROJECT_BINARY_DIR}/adrcConfigVersion.cmake)
endif()
if(TARGET adrc)  # the command line (ADRC_BUILD_SIM)
  list(APPEND version_args --cli $<TARGET_FILE:adrc>)
endif()
add_test(NAME packaging_version
  COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/version_test.py ${PROJECT_SOURCE_DIR} ${version_args})

add_test(NAME packaging_manifests
  COMMAND ${ADRC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/manifest_test.py ${PROJECT_SOURCE_DIR})

add_test(NAME packaging_zephyr_module
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/zephyr_module_test.cmake)

add_test(NAME packaging_esp_idf_component
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/esp_idf_component_test.cmake)

add_test(NAME packaging_vcpkg_port
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/vcpkg
          "-DCONSUMERS=${PROJECT_SOURCE_DIR}/tests/consumer/project|${PROJECT_SOURCE_DIR}/tests/consumer/project_c"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/vcpkg_port_test.cmake)
set_tests_properties(packaging_vcpkg_port PROPERTIES TIMEOUT 300)

set_tests_properties(packaging_version packaging_manifests packaging_zephyr_module packaging_esp_idf_component
  packaging_vcpkg_port PROPERTIES LABELS packaging)
set_tests_properties(packaging_version packaging_manifests packaging_zephyr_module packaging_esp_idf_component
  PROPERTIES TIMEOUT 60)
