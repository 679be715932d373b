# Small programs whose printed output is quoted in docs/theory.md. Each takes no
# arguments and prints a table; rerun them to reproduce the numbers there:
#   cmake --build --preset host --target refpath_error sample_period_bound
#   build/host/sim/experiments/refpath_error
function(adrc_sim_experiment name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE adrc::sim)
  if(TARGET adrc_warnings)
    target_link_libraries(${name} PRIVATE adrc_warnings)
  endif()
endfunction()

adrc_sim_experiment(refpath_error)
adrc_sim_experiment(sample_period_bound)

# The data of the paper's figures (docs/paper-reproduction.md), drawn by
# plot_paper.py; sim/experiments/paper_figures.sh <build-dir> runs both.
adrc_sim_experiment(paper_data)
target_link_libraries(paper_data PRIVATE adrc_tools)
adrc_sim_experiment(exact_vs_paper_pidf)

# The accuracy map of docs/fixed-point.md (float and Q15 against double over
# the design space); sim/experiments/accuracy_map.sh <build-dir> draws it.
adrc_sim_experiment(accuracy_map)
adrc_sim_experiment(sample_period_margins)

# The observer factor's trade-off of docs/tuning.md (settling time, delay
# margin, noise gain against g); plot_tuning.py draws the figure.
adrc_sim_experiment(tuning_tradeoff)
target_link_libraries(tuning_tradeoff PRIVATE adrc_tools)
# The bench step test of docs/tuning.md's worked example (CSV t,u,y on stdout).
adrc_sim_experiment(bench_step_test)

# The design assistant's measurements of docs/tuning.md: the step-test corpus
# (tests/tools/step_tests), the comparison with SIMC on random plants, the
# dead-time rule's derivation and grid (design_assistant --help).
adrc_sim_experiment(design_assistant)
target_link_libraries(design_assistant PRIVATE adrc_tools)
set_source_files_properties(design_assistant.cpp PROPERTIES COMPILE_OPTIONS "-O2")
