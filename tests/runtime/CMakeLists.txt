# The runtime controllers (float/double templates and Q15) against the golden
# data and the double-precision reference models of sim/.
adrc_add_gtest(runtime_golden_test runtime_golden_test.cpp LIBS adrc::sim)
adrc_add_gtest(pidf_discretization_test pidf_discretization_test.cpp LIBS adrc::sim)
adrc_add_gtest(q15_accuracy_test q15_accuracy_test.cpp LIBS adrc::sim)
adrc_add_gtest(pidf_exact_test pidf_exact_test.cpp LIBS adrc::sim)
# Random designs: every family in float and Q15 against double.
adrc_add_gtest(property_test property_test.cpp LIBS adrc::sim)
# Float against double from 1 ms down to wo h = 1e-4, and no dead band.
adrc_add_gtest(float_accuracy_test float_accuracy_test.cpp LIBS adrc::sim)
# The delay-aware ADRC against its definitions over random designs.
adrc_add_gtest(delay_aware_test delay_aware_test.cpp LIBS adrc::sim)
# Millions of ticks per case: optimised in every preset (the Debug host build
# took 53 s for these; the arithmetic under test is the same). GCC 12 at -O2
# reports a use-after-free inside Eigen's aligned realloc that is not one.
foreach(t IN ITEMS float_accuracy_test delay_aware_test property_test q15_accuracy_test pidf_discretization_test)
  target_compile_options(${t} PRIVATE -O2 $<$<CXX_COMPILER_ID:GNU>:-Wno-use-after-free>)
endforeach()
# The sympy derivation of the exact discrete PI (docs/theory.md section 9).
add_test(NAME exact_discrete_pidf_derivation
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/sim/experiments/exact_discrete_pidf.py)
set_tests_properties(exact_discrete_pidf_derivation PROPERTIES
  PASS_REGULAR_EXPRESSION "checked: order 2 Cy\\(z\\) and filter structure" TIMEOUT 300)
# The accuracy map's targets over the design space.
adrc_add_gtest(accuracy_map_test accuracy_map_test.cpp LIBS adrc::sim)
# Typical firmware designs (current, speed, position loops) against golden
# data from tests/golden/firmware/generate.py.
adrc_add_gtest(firmware_golden_test firmware_golden_test.cpp LIBS adrc::sim)
