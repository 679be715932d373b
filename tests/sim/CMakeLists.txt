# Tests of the host reference models (adrc::sim) against their definitions,
# against each other and against the independent golden data in tests/golden.
# All carry the label "sim": ctest -L sim.
set_property(DIRECTORY PROPERTY LABELS sim)

adrc_add_gtest(sim_state_space_test state_space_test.cpp LIBS adrc::sim)
adrc_add_gtest(sim_equivalence_test equivalence_test.cpp LIBS adrc::sim)
adrc_add_gtest(sim_golden_test golden_test.cpp LIBS adrc::sim)
adrc_add_gtest(sim_discrete_observer_test discrete_observer_test.cpp LIBS adrc::sim)
adrc_add_gtest(sim_validate_test validate_test.cpp)
adrc_add_gtest(sim_constexpr_math_test constexpr_math_test.cpp)
adrc_add_gtest(sim_sample_period_margins_test sample_period_margins_test.cpp LIBS adrc::sim)
# Hundreds of margin computations and ticks: optimised (the arithmetic is the same).
set_source_files_properties(sample_period_margins_test.cpp PROPERTIES COMPILE_OPTIONS "-O2")
