# API reference: `cmake --build --preset host --target docs` runs Doxygen over
# the public headers (the header comments are the source).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "adrc")
  set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
  set(DOXYGEN_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/api")
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_RECURSIVE YES)
  set(DOXYGEN_WARN_AS_ERROR NO)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_EXCLUDE_PATTERNS "*/internal/*")
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE "${PROJECT_SOURCE_DIR}/docs/api-mainpage.md")
  doxygen_add_docs(docs "${PROJECT_SOURCE_DIR}/include/adrc" "${PROJECT_SOURCE_DIR}/docs/api-mainpage.md"
    COMMENT "API reference into ${CMAKE_CURRENT_BINARY_DIR}/api/html")
endif()
