// The Q15 scenarios on the host give the committed hashes that the firmware
// test checks on the Cortex-M4F and Cortex-M0+ (built twice: with the 64-bit
// product and with the Cortex-M0+ split product).
#include <gtest/gtest.h>

#include <cstdio>

#include "q15_expected.hpp"
#include "q15_scenarios.hpp"

TEST(Q15BitExact, HostMatchesCommittedHashes) {
  const auto hashes = adrc::q15_scenarios::run_all();
  for (auto v : hashes) std::printf("0x%08x, ", v);
  std::printf("\n");
  EXPECT_EQ(hashes, adrc::q15_scenarios::kExpectedHashes);
}

// The compile-time form runs the same engine code: the same bits.
TEST(Q15BitExact, CompileTimeControllersGiveTheRuntimeBits) {
  const auto fixed = adrc::q15_scenarios::run_all_fixed();
  const auto runtime = adrc::q15_scenarios::run_all();
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    EXPECT_NE(runtime[i], 0U) << adrc::q15_scenarios::kNames[i] << ": refused";
    EXPECT_EQ(fixed[i], runtime[i]) << adrc::q15_scenarios::kNames[i];
  }
}
