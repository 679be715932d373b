# The `adrc` command line (adrc tune, adrc sim) and the library it shares with
# sim/experiments (closed-loop runs with the runtime controllers, design
# reports). Host only; CLI11 and nlohmann-json are dependencies of these
# tools, never of the core.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)

add_library(adrc_tools STATIC
  src/usage_error.cpp
  src/closed_loop_run.cpp
  src/design_report.cpp
  src/loop_check.cpp
  src/process_model.cpp
  src/suggest.cpp
  src/identify.cpp
  src/plot.cpp
  src/assistant_eval.cpp
  src/relay_experiment.cpp
  src/pil_link.cpp
  src/pil_run.cpp)
# The identification fits thousands of simulated responses: optimised.
# The closed-loop runs of the tests take hundreds of thousands of ticks: optimised too.
# The design search runs thousands of loops: optimised as well.
set_source_files_properties(src/identify.cpp src/closed_loop_run.cpp src/process_model.cpp src/suggest.cpp src/assistant_eval.cpp
  src/relay_experiment.cpp PROPERTIES COMPILE_OPTIONS "-O2")
target_include_directories(adrc_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# adrc pil: the PIL protocol, one header shared with the image (docs/pil.md).
target_include_directories(adrc_tools PUBLIC ${PROJECT_SOURCE_DIR}/pil)
# The pictures: plot_adrc.py run by /usr/bin/python3 from the source tree.
set_source_files_properties(src/plot.cpp PROPERTIES COMPILE_DEFINITIONS
  "ADRC_PLOT_SCRIPT=\"${CMAKE_CURRENT_SOURCE_DIR}/plot_adrc.py\"")
target_link_libraries(adrc_tools PUBLIC adrc::sim nlohmann_json::nlohmann_json)
if(TARGET adrc_warnings)
  target_link_libraries(adrc_tools PRIVATE adrc_warnings)
endif()

add_executable(adrc main.cpp cli_options.cpp autotune.cpp)
target_link_libraries(adrc PRIVATE adrc_tools CLI11::CLI11)
if(TARGET adrc_warnings)
  target_link_libraries(adrc PRIVATE adrc_warnings)
endif()

if(ADRC_INSTALL)
  install(TARGETS adrc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
