// Expected hashes of tests/target/q15_scenarios.hpp, produced on x86-64 by
// tests/core/q15_bit_exact_test (it prints new values when the arithmetic
// changes on purpose; paste them here). The firmware test compares against
// the same numbers, so host and targets are bit-identical when both pass.
#pragma once

#include <array>
#include <cstdint>

namespace adrc::q15_scenarios {
inline constexpr std::array<std::uint32_t, 6> kExpectedHashes = {0xb4831f0e, 0x6c5871ab, 0x1004f1d2,
                                                                 0x68912c5d, 0x8fd1db96, 0x4d5482e3};
}  // namespace adrc::q15_scenarios
