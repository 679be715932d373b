# The library consumed as a user would: install + find_package,
# add_subdirectory, and FetchContent (from this git checkout).
# consumer_<mode>: C++ with adrc::core (project/); consumer_c_<mode>: C with
# adrc::c, the C API (project_c/).
foreach(mode IN ITEMS find_package add_subdirectory fetchcontent)
  foreach(kind IN ITEMS cpp c)
    if(kind STREQUAL "cpp")
      set(name consumer_${mode})
      set(project_dir ${CMAKE_CURRENT_SOURCE_DIR}/project)
    else()
      set(name consumer_c_${mode})
      set(project_dir ${CMAKE_CURRENT_SOURCE_DIR}/project_c)
    endif()
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_DIR=${project_dir}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
    set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS consumer)
    if(mode STREQUAL "fetchcontent" AND NOT EXISTS "${PROJECT_SOURCE_DIR}/.git")
      set_tests_properties(${name} PROPERTIES DISABLED TRUE)
    endif()
  endforeach()
endforeach()
