// The Q15 scenarios on the target must give the hashes the host produced
// (tests/target/q15_expected.hpp): bit-identical Q15 arithmetic.
#include "q15_expected.hpp"
#include "q15_scenarios.hpp"
#include "target_check.hpp"

int main() {
  using namespace adrc::target_test;
  const auto hashes = adrc::q15_scenarios::run_all();
  for (unsigned i = 0; i < hashes.size(); ++i) {
    check(hashes[i] == adrc::q15_scenarios::kExpectedHashes[i], adrc::q15_scenarios::kNames[i]);
  }
  return finish("q15_bit_exact_target_test");
}
