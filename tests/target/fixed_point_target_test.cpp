// The fixed-point primitives as the core compiles them (SMMULR / SMMLAR and
// SSAT on the Cortex-M4, M7 and M33; the 64-bit product on the M3 and RV32;
// two 16x16 products on the Cortex-M0+) against their definitions in int64,
// on the target: every gain shift of the format, the rails and pseudo-random
// operands; the exact products of the wide states, the clamps and the
// products of apply()'s conversions, and the extended precision's product.
#include <cstdint>

#include "adrc/fixed_point.hpp"
#include "adrc/internal/q15_arithmetic.hpp"
#include "board.hpp"
#include "target_check.hpp"

namespace {

using adrc::target_test::check;

std::uint32_t g_lcg = 12345U;
std::int32_t next_raw() {
  g_lcg = g_lcg * 1664525U + 1013904223U;
  return static_cast<std::int32_t>(g_lcg);
}
/// Mostly small values, some near the rails, so that every path runs.
std::int32_t next_value() {
  const std::int32_t v = next_raw();
  switch (static_cast<std::uint32_t>(v) & 3U) {
    case 0: return v >> 16;
    case 1: return v >> 1;
    default: return v;
  }
}
std::int16_t next_mantissa() {
  const auto m = static_cast<std::int16_t>(next_raw() >> 16);
  return m == INT16_MIN ? std::int16_t{-32767} : m;
}

constexpr std::int16_t kMantissas[] = {32767, -32767, 16384, -16384, 1, -1};
constexpr std::int32_t kEdges[] = {0,         1,           -1,           2,          -2,          INT32_MAX,
                                   INT32_MIN, INT32_MAX - 1, INT32_MIN + 1, 1 << 30, -(1 << 30), (1 << 30) - 1,
                                   65535,     65536,       -65536,       32767,      -32768};

/// round(x m / 2^s), ties up, in int64: the definition (for 0 <= s <= 62, |x m| < 2^63).
std::int64_t rounded(std::int64_t x, std::int64_t m, int s) {
  const std::int64_t p = x * m;
  return s == 0 ? p : (p + (std::int64_t{1} << (s - 1))) >> s;
}

/// The core's product with a gain in format, and its exact wide product.
bool gain_products_match(adrc::Coefficient g, std::int32_t x) {
  adrc::internal::GainTable<1> t;
  t.set(0, g);
  const std::int64_t want = rounded(x, g.mantissa, g.shift);
  const std::int64_t wide = static_cast<std::int64_t>(x) * g.mantissa * (std::int64_t{1} << (32 - g.shift));
  return adrc::internal::mul(x, t, 0) == want && adrc::internal::mul_add(7, x, t, 0) == want + 7 &&
         adrc::internal::mul_wide(x, t, 0) == wide;
}

/// The clamps: to [-2^30, 2^30) and to 30 bits, reported.
bool clamps_match(std::int32_t v) {
  std::uint32_t clamped = 0;
  const std::int32_t lo = -(1 << 30), hi = (1 << 30) - 1;
  const std::int32_t want = v < lo ? lo : (v > hi ? hi : v);
  const bool state_ok = adrc::internal::clamp_state(v, clamped) == want && ((clamped != 0U) == (want != v));
  clamped = 0;
  const std::int32_t want29 = v < -(1 << 29) ? -(1 << 29) : (v > (1 << 29) - 1 ? (1 << 29) - 1 : v);
  const bool bits_ok = adrc::internal::clamp_bits<30>(v, clamped) == want29 && ((clamped != 0U) == (want29 != v));
  return state_ok && bits_ok;
}

/// The extended precision's product: round(x m / 2^s) for an operand of 47 bits.
bool wide_product_matches(std::int16_t m, int s, std::int64_t x) {
  adrc::internal::WideGainTable<1> t;
  adrc::internal::Q15Wide::set(t, 0, adrc::Coefficient{m, static_cast<std::uint8_t>(s)}, 0);
  return adrc::internal::Q15Wide::mul(x, t, 0) == rounded(x, m, s);
}

}  // namespace

int main() {
  adrc::board::init();
  int mismatches = 0;
  for (int shift = adrc::kGainMinShift; shift <= adrc::kGainMaxShift; ++shift) {
    for (std::int32_t x : kEdges) {
      for (std::int16_t m : kMantissas) mismatches += gain_products_match({m, static_cast<std::uint8_t>(shift)}, x) ? 0 : 1;
    }
    for (int i = 0; i < 400; ++i) {
      mismatches += gain_products_match({next_mantissa(), static_cast<std::uint8_t>(shift)}, next_value()) ? 0 : 1;
    }
  }
  check(mismatches == 0, "the gain products (mul, mul_add, mul_wide) equal their int64 definitions for every shift");

  mismatches = 0;
  for (std::int32_t v : kEdges) mismatches += clamps_match(v) ? 0 : 1;
  for (int i = 0; i < 20000; ++i) mismatches += clamps_match(next_value()) ? 0 : 1;
  check(mismatches == 0, "clamp_state and clamp_bits clamp and report as defined");

  mismatches = 0;
  for (int i = 0; i < 5000; ++i) {
    const adrc::Coefficient c{next_mantissa(), static_cast<std::uint8_t>((static_cast<std::uint32_t>(next_raw()) >> 8) % 63U)};
    const std::int32_t x = next_value();
    const std::int64_t want = rounded(x, c.mantissa, c.shift);
    const std::int32_t saturated = want > INT32_MAX ? INT32_MAX : (want < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(want));
    mismatches += adrc::internal::product_any(x, c) == saturated ? 0 : 1;
  }
  check(mismatches == 0, "product_any (the accessors' product) is the rounded, saturated product");

  mismatches = 0;
  for (int i = 0; i < 5000; ++i) {
    const int s = 2 + static_cast<int>((static_cast<std::uint32_t>(next_raw()) >> 8) % 61U);
    const std::int64_t x = (static_cast<std::int64_t>(next_value()) << 16) + (next_raw() & 0xFFFF);  // |x| < 2^47
    mismatches += wide_product_matches(next_mantissa(), s, x) ? 0 : 1;
  }
  check(mismatches == 0, "the extended precision's product equals round(x m / 2^s) for 47-bit operands");
  return adrc::target_test::finish("fixed_point_target_test");
}
