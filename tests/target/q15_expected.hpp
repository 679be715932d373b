// Expected hashes of tests/target/q15_scenarios.hpp, produced on x86-64 by
// tests/core/q15_bit_exact_test (it prints new values when the arithmetic
// changes on purpose; paste them here). The firmware test compares against
// the same numbers, so host and targets are bit-identical when both pass.
#pragma once

#include <array>
#include <cstdint>

namespace adrc::q15_scenarios {
inline constexpr std::array<std::uint32_t, 11> kExpectedHashes = {
    0x86ee1f8a, 0xdb71523a, 0x3980f2e2, 0xc32655e9, 0x8f0863f6, 0x1e6f21d1,
    0x0da4d0b9, 0x5a8d3fdd, 0x083fb241, 0x6b00e715, 0xfc96182b};
}  // namespace adrc::q15_scenarios
