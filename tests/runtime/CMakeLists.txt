# The runtime controllers (float/double templates and Q15) against the golden
# data and the double-precision reference models of sim/.
adrc_add_gtest(runtime_golden_test runtime_golden_test.cpp LIBS adrc::sim)
adrc_add_gtest(pidf_discretization_test pidf_discretization_test.cpp LIBS adrc::sim)
adrc_add_gtest(q15_accuracy_test q15_accuracy_test.cpp LIBS adrc::sim)
