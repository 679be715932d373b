// Expected hashes of tests/target/q15_scenarios.hpp, produced on x86-64 by
// tests/core/q15_bit_exact_test (it prints new values when the arithmetic
// changes on purpose; paste them here). The firmware test compares against
// the same numbers, so host and targets are bit-identical when both pass.
#pragma once

#include <array>
#include <cstdint>

namespace adrc::q15_scenarios {
inline constexpr std::array<std::uint32_t, 7> kExpectedHashes = {0x6fa818e1, 0x7f97fdd3, 0x115ed5d0, 0x22c3f6ac,
                                                                 0x61e9a0a3, 0x4ad3d8d2, 0x68f20db0};
}  // namespace adrc::q15_scenarios
