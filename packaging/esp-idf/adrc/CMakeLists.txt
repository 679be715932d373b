# The adrc ESP-IDF component (idf_component.yml): the repository's include/
# for the headers and the C API's one source file. The core needs C++17 or
# later; ESP-IDF 5's default C++ standard is newer.
idf_component_register(SRCS "../../../src/adrc_c.cpp"
                       INCLUDE_DIRS "../../../include")
