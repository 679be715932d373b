# vcpkg overlay port of adrc, built from the checkout it sits in
# (packaging/vcpkg/ports/adrc: four levels below the repository's root):
#   vcpkg install adrc --overlay-ports=<adrc>/packaging/vcpkg/ports
# The core is header-only and adrc::c is installed as its source (compiled
# by the consumer), so one release configuration installs everything, for
# any triplet.
get_filename_component(SOURCE_PATH "${CMAKE_CURRENT_LIST_DIR}/../../../.." ABSOLUTE)
set(VCPKG_BUILD_TYPE release)

vcpkg_cmake_configure(
  SOURCE_PATH "${SOURCE_PATH}"
  OPTIONS
    -DADRC_INSTALL=ON
    -DADRC_INSTALL_CMAKEDIR=share/adrc
    -DADRC_BUILD_TESTS=OFF
    -DADRC_BUILD_SIM=OFF
    -DADRC_BUILD_BOARDS=OFF
    -DADRC_BUILD_BENCH=OFF
    -DADRC_BUILD_FUZZ=OFF
)
vcpkg_cmake_install()
vcpkg_cmake_config_fixup(PACKAGE_NAME adrc CONFIG_PATH share/adrc)
vcpkg_install_copyright(FILE_LIST "${SOURCE_PATH}/LICENSE")
