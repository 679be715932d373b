// The fixed-point primitives as the core compiles them (QADD/QSUB and SMULWB
// on the Cortex-M4, ADDS/SUBS with the overflow flag on the Cortex-M0+)
// against the int64 model, on the target: the rails and 20000 pseudo-random
// pairs each, every shift 0..62 for the products.
#include <cstdint>

#include "adrc/fixed_point.hpp"
#include "board.hpp"
#include "target_check.hpp"

namespace {

using adrc::target_test::check;

std::uint32_t g_lcg = 12345U;
std::int32_t next_raw() {
  g_lcg = g_lcg * 1664525U + 1013904223U;
  return static_cast<std::int32_t>(g_lcg);
}
/// Mostly small values, some near the rails, so that both paths run.
std::int32_t next_value() {
  const std::int32_t v = next_raw();
  switch (static_cast<std::uint32_t>(v) & 3U) {
    case 0: return v >> 16;
    case 1: return v >> 1;
    default: return v;
  }
}

constexpr std::int16_t kMantissas[] = {32767, -32767, 16384, -1};
constexpr std::int32_t kEdges[] = {0, 1, -1, 2, -2, INT32_MAX, INT32_MIN, INT32_MAX - 1, INT32_MIN + 1,
                                   1 << 30, -(1 << 30), (1 << 30) - 1};

bool sums_match(std::int32_t a, std::int32_t b) {
  const std::int64_t sum = static_cast<std::int64_t>(a) + b;
  const std::int64_t difference = static_cast<std::int64_t>(a) - b;
  return adrc::state_add(a, b) == adrc::internal::saturate_i32(sum) &&
         adrc::state_sub(a, b) == adrc::internal::saturate_i32(difference);
}

bool product_matches(adrc::Coefficient c, std::int32_t x) {
  return adrc::mul_coefficient(c, x) == adrc::internal::mul_coefficient_wide(c, x);
}

}  // namespace

int main() {
  adrc::board::init();
  int sum_mismatches = 0;
  for (std::int32_t a : kEdges) {
    for (std::int32_t b : kEdges) sum_mismatches += sums_match(a, b) ? 0 : 1;
  }
  for (int i = 0; i < 20000; ++i) sum_mismatches += sums_match(next_value(), next_value()) ? 0 : 1;
  check(sum_mismatches == 0, "state_add and state_sub saturate as the int64 model");

  int product_mismatches = 0;
  for (int shift = 0; shift <= 62; ++shift) {
    for (std::int32_t x : kEdges) {
      for (std::int16_t m : kMantissas) {
        product_mismatches += product_matches({m, static_cast<std::uint8_t>(shift)}, x) ? 0 : 1;
      }
    }
    for (int i = 0; i < 300; ++i) {
      const auto m = static_cast<std::int16_t>(next_raw() >> 16);
      const adrc::Coefficient c{m == INT16_MIN ? std::int16_t{-32767} : m, static_cast<std::uint8_t>(shift)};
      product_mismatches += product_matches(c, next_value()) ? 0 : 1;
    }
  }
  check(product_mismatches == 0, "mul_coefficient equals the int64 model for every shift");
  return adrc::target_test::finish("fixed_point_target_test");
}
