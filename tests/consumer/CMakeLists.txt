# The library consumed as a user would: install + find_package,
# add_subdirectory, and FetchContent (from this git checkout).
foreach(mode IN ITEMS find_package add_subdirectory fetchcontent)
  add_test(NAME consumer_${mode}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(consumer_${mode} PROPERTIES TIMEOUT 300 LABELS consumer)
endforeach()
if(NOT EXISTS "${PROJECT_SOURCE_DIR}/.git")
  set_tests_properties(consumer_fetchcontent PROPERTIES DISABLED TRUE)
endif()
