# The adrc Zephyr module (zephyr/module.yml): the headers of include/ on the
# application's include path and the C API (src/adrc_c.cpp) in a library of
# its own. The C++ core is header-only: CONFIG_ADRC with C++17 is all it needs.
if(CONFIG_ADRC)
  set(ADRC_DIR ${CMAKE_CURRENT_LIST_DIR}/..)
  zephyr_include_directories(${ADRC_DIR}/include)
  zephyr_library()
  zephyr_library_sources(${ADRC_DIR}/src/adrc_c.cpp)
endif()
