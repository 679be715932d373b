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
