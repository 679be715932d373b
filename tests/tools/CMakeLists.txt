# Tests of the host tools: the `adrc` command line (output formats, the golden
# cases through `adrc sim`, one-line errors), the C++ it emits, and the paper's
# figure pipeline (sim/experiments/paper_figures.sh).
adrc_add_gtest(cli_test cli_test.cpp LIBS adrc_tools adrc::sim)
target_compile_definitions(cli_test PRIVATE ADRC_CLI="$<TARGET_FILE:adrc>")
add_dependencies(cli_test adrc)

# `adrc tune --emit cpp` compiles with the project's strict warnings.
add_test(NAME cli_emit_cpp_compiles
  COMMAND ${CMAKE_COMMAND}
    -DADRC_CLI=$<TARGET_FILE:adrc> -DCXX=${CMAKE_CXX_COMPILER}
    -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/emit_cpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/emit_cpp_compiles.cmake)

# `adrc tune --emit c` over random designs: the generated sets, compiled
# with the strict warnings, equal the run-time C designs (the same statuses
# and bit-identical closed-loop commands, every family and arithmetic).
# (The host build enables no C language: the C compiler is looked up.)
find_program(ADRC_EMIT_C_CC NAMES gcc cc clang REQUIRED)
add_test(NAME cli_emit_c_sets
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/c_sets_test.py $<TARGET_FILE:adrc>
    ${ADRC_EMIT_C_CC} ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src/adrc_c.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/emit_c --designs 40)
set_tests_properties(cli_emit_c_sets PROPERTIES TIMEOUT 300)
# The committed outputs of --emit c are what the tool writes now: the
# firmware test's sets (tests/c_api/build_time_sets, run on the M4F and the
# M0+) and the CubeMX example's (examples/stm32cube_c/Core/Src/loop_sets.*).
add_test(NAME cli_emit_c_sets_sources_current
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/c_sets_test.py $<TARGET_FILE:adrc>
    ${CMAKE_CURRENT_BINARY_DIR}/emit_c_current --compare-with ${PROJECT_SOURCE_DIR}/tests/c_api/build_time_sets
    --designs 6 --seed 3)
add_test(NAME cli_emit_c_example_current
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_sets.py $<TARGET_FILE:adrc>
    ${CMAKE_CURRENT_BINARY_DIR}/emit_c_example ${PROJECT_SOURCE_DIR}/examples/stm32cube_c/Core/Src/loop_sets.h)

# The figure pipeline writes every data file and figure (PNG and SVG).
# Skipped (77) when /usr/bin/python3 has no matplotlib.
if(ADRC_BUILD_EXPERIMENTS)
  add_test(NAME paper_figures_pipeline
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_paper_figures.sh
      ${PROJECT_SOURCE_DIR}/sim/experiments/paper_figures.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paper)
  set_tests_properties(paper_figures_pipeline PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS figures)
endif()

# adrc check against closed-loop simulation, adrc identify on synthetic tests,
# the scenario options of adrc sim (library level; the command line in cli_test).
adrc_add_gtest(check_test check_test.cpp LIBS adrc_tools adrc::sim)
adrc_add_gtest(identify_test identify_test.cpp LIBS adrc_tools adrc::sim)
adrc_add_gtest(sim_scenario_test sim_scenario_test.cpp LIBS adrc_tools adrc::sim)
set_source_files_properties(check_test.cpp identify_test.cpp sim_scenario_test.cpp PROPERTIES COMPILE_OPTIONS "-O2")

# docs/tuning.md runs as shown: its commands, their output against the page
# (the 10-minute sample_period_margins, the matplotlib figure and the
# design assistant's sweeps of several minutes excepted).
if(ADRC_BUILD_EXPERIMENTS)
  add_test(NAME tuning_doc_example
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_examples.py ${PROJECT_SOURCE_DIR}/docs/tuning.md
      ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR} --skip sample_period_margins plot_tuning.py
      "design_assistant compare" "design_assistant deadtime" "design_assistant delay-aware")
endif()

# The design assistant: the step-test corpus with its true plants, random
# plants against SIMC, the dead-time rule on a grid (reduced versions of
# sim/experiments/design_assistant; docs/tuning.md shows the full ones).
adrc_add_gtest(design_assistant_test design_assistant_test.cpp LIBS adrc_tools adrc::sim)
target_compile_definitions(design_assistant_test PRIVATE ADRC_STEP_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/step_tests")
set_source_files_properties(design_assistant_test.cpp PROPERTIES COMPILE_OPTIONS "-O2")

# The relay experiment over random plants (adrc/relay_tuner.hpp; docs/tuning.md,
# "Tuning on the target").
adrc_add_gtest(relay_tuner_tools_test relay_tuner_test.cpp LIBS adrc_tools adrc::sim)
set_source_files_properties(relay_tuner_test.cpp PROPERTIES COMPILE_OPTIONS "-O2")
adrc_add_gtest(autotune_cli_test autotune_cli_test.cpp LIBS adrc_tools adrc::sim)
target_compile_definitions(autotune_cli_test PRIVATE ADRC_CLI="$<TARGET_FILE:adrc>")
add_dependencies(autotune_cli_test adrc)
