# The runtime controllers (float/double templates and Q15) against the golden
# data and the double-precision reference models of sim/.
adrc_add_gtest(runtime_golden_test runtime_golden_test.cpp LIBS adrc::sim)
adrc_add_gtest(pidf_discretization_test pidf_discretization_test.cpp LIBS adrc::sim)
adrc_add_gtest(q15_accuracy_test q15_accuracy_test.cpp LIBS adrc::sim)
adrc_add_gtest(pidf_exact_test pidf_exact_test.cpp LIBS adrc::sim)
# Random designs: every family in float and Q15 against double (issue 16).
adrc_add_gtest(property_test property_test.cpp LIBS adrc::sim)
# Float against double from 1 ms down to wo h = 1e-4, and no dead band (issue 17).
adrc_add_gtest(float_accuracy_test float_accuracy_test.cpp LIBS adrc::sim)
# The sympy derivation of the exact discrete PI (docs/theory.md section 9).
add_test(NAME exact_discrete_pidf_derivation
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/sim/experiments/exact_discrete_pidf.py)
set_tests_properties(exact_discrete_pidf_derivation PROPERTIES
  PASS_REGULAR_EXPRESSION "checked: order 2 Cy\\(z\\) and filter structure" TIMEOUT 300)
