// Expected hashes of tests/target/q15_scenarios.hpp, produced on x86-64 by
// tests/core/q15_bit_exact_test (it prints new values when the arithmetic
// changes on purpose; paste them here). The firmware test compares against
// the same numbers, so host and targets are bit-identical when both pass.
#pragma once

#include <array>
#include <cstdint>

namespace adrc::q15_scenarios {
inline constexpr std::array<std::uint32_t, 7> kExpectedHashes = {0xa8098fe3, 0x20d28df4, 0x2cce3169, 0x2c118243,
                                                                 0xc856e021, 0x5858d909, 0xefc3203f};
}  // namespace adrc::q15_scenarios
