// Q15/Q31 number types and the coefficient product against their definitions.
#include "adrc/fixed_point.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace {

using adrc::Q15;
using adrc::Q31;

static_assert(Q15::from_double(0.5).raw() == 16384);
static_assert(Q15::from_double(1.0).raw() == 32767);       // saturates
static_assert(Q15::from_double(-2.0).raw() == -32768);
static_assert(Q15::from_double(1.0 / 65536.0).raw() == 1);  // half an LSB rounds away from zero
static_assert(adrc::mul(Q15::from_raw(-32768), Q15::from_raw(-32768)).raw() == 32767);
static_assert(adrc::add_sat(Q15::from_raw(30000), Q15::from_raw(10000)).raw() == 32767);

TEST(FixedPoint, Q15ArithmeticMatchesExactModel) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> d(-32768, 32767);
  for (int i = 0; i < 100000; ++i) {
    const int a = d(rng), b = d(rng);
    const Q15 qa = Q15::from_raw(static_cast<std::int16_t>(a)), qb = Q15::from_raw(static_cast<std::int16_t>(b));
    EXPECT_EQ(adrc::add_sat(qa, qb).raw(), std::clamp(a + b, -32768, 32767));
    EXPECT_EQ(adrc::sub_sat(qa, qb).raw(), std::clamp(a - b, -32768, 32767));
    const double exact = std::floor(a * static_cast<double>(b) / 32768.0 + 0.5);
    EXPECT_EQ(adrc::mul(qa, qb).raw(), std::clamp(static_cast<int>(exact), -32768, 32767));
  }
}

TEST(FixedPoint, Q31ArithmeticSaturates) {
  const Q31 big = Q31::from_raw(INT32_MAX - 5);
  EXPECT_EQ(adrc::add_sat(big, Q31::from_raw(100)).raw(), INT32_MAX);
  EXPECT_EQ(adrc::sub_sat(Q31::from_raw(INT32_MIN + 5), Q31::from_raw(100)).raw(), INT32_MIN);
  EXPECT_EQ(adrc::mul(Q31::from_double(0.5), Q31::from_double(0.5)).raw(), Q31::from_double(0.25).raw());
  EXPECT_EQ(Q31::from_double(std::nan("")).raw(), 0);
}

TEST(FixedPoint, CoefficientKeepsFifteenSignificantBits) {
  for (double c : {1e-8, 3.7e-5, 0.0769, 1.537, 4.0, 22.857, 2400.0, -0.3}) {
    const auto k = adrc::make_coefficient(c);
    EXPECT_GE(std::abs(static_cast<int>(k.mantissa)), 16384) << c;
    EXPECT_LE(std::fabs(k.value() - c), std::fabs(c) * std::ldexp(1.0, -15)) << c;
  }
}

TEST(FixedPoint, CoefficientProductIsRoundedExactProduct) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<std::int32_t> x(INT32_MIN, INT32_MAX);
  std::uniform_int_distribution<int> m(-32767, 32767), s(0, 62);
  for (int i = 0; i < 200000; ++i) {
    const adrc::Coefficient c{static_cast<std::int16_t>(m(rng)), static_cast<std::uint8_t>(s(rng))};
    const std::int32_t v = x(rng);
    // Definition: round(v * m / 2^s), ties towards +infinity, saturated; in long double (64-bit mantissa: exact).
    const long double exact = std::floor(static_cast<long double>(v) * c.mantissa / std::ldexp(1.0L, c.shift) + 0.5L);
    const long double sat = std::fmin(std::fmax(exact, static_cast<long double>(INT32_MIN)), static_cast<long double>(INT32_MAX));
    ASSERT_EQ(adrc::mul_coefficient(c, v), static_cast<std::int32_t>(sat)) << v << " " << c.mantissa << " " << int(c.shift);
  }
}

}  // namespace

namespace {

// The Cortex-M0+ variant of the coefficient product (16x16 products only)
// equals the int64 model bit for bit, on random and on edge inputs.
TEST(FixedPoint, SplitProductEqualsWideProduct) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::int32_t> x(INT32_MIN, INT32_MAX);
  std::uniform_int_distribution<int> m(-32767, 32767), s(0, 62);
  const std::int32_t edge_x[] = {0, 1, -1, 65535, 65536, -65536, -65537, INT32_MAX, INT32_MIN, INT32_MIN + 1};
  const int edge_m[] = {0, 1, -1, 16384, 32767, -32767};
  for (std::int32_t v : edge_x)
    for (int mm : edge_m)
      for (int sh = 0; sh <= 62; ++sh) {
        const adrc::Coefficient c{static_cast<std::int16_t>(mm), static_cast<std::uint8_t>(sh)};
        ASSERT_EQ(adrc::internal::mul_coefficient_split(c, v), adrc::internal::mul_coefficient_wide(c, v))
            << v << " " << mm << " " << sh;
      }
  for (int i = 0; i < 2000000; ++i) {
    const adrc::Coefficient c{static_cast<std::int16_t>(m(rng)), static_cast<std::uint8_t>(s(rng))};
    const std::int32_t v = x(rng);
    ASSERT_EQ(adrc::internal::mul_coefficient_split(c, v), adrc::internal::mul_coefficient_wide(c, v))
        << v << " " << c.mantissa << " " << int(c.shift);
  }
}

}  // namespace

namespace {

// The dispatching product (with its fast paths) equals the int64 model on
// every shift; this executable is also built with ADRC_Q15_SPLIT_MULTIPLY
// (q15_bit_exact_split_test covers the controllers that way).
TEST(FixedPoint, DispatchedProductEqualsWideProduct) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<std::int32_t> x(INT32_MIN, INT32_MAX);
  std::uniform_int_distribution<int> m(-32767, 32767), s(0, 62);
  for (int i = 0; i < 2000000; ++i) {
    const adrc::Coefficient c{static_cast<std::int16_t>(m(rng)), static_cast<std::uint8_t>(s(rng))};
    const std::int32_t v = (i % 7 == 0) ? (i % 2 == 0 ? INT32_MAX : INT32_MIN) : x(rng);
    ASSERT_EQ(adrc::mul_coefficient(c, v), adrc::internal::mul_coefficient_wide(c, v))
        << v << " " << c.mantissa << " " << int(c.shift);
  }
}

TEST(FixedPoint, SaturatingStateSumsMatchTheWideSums) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int32_t> x(INT32_MIN, INT32_MAX);
  for (int i = 0; i < 1000000; ++i) {
    const std::int32_t a = x(rng), b = x(rng);
    ASSERT_EQ(adrc::state_add(a, b), adrc::internal::saturate_i32(static_cast<std::int64_t>(a) + b));
    ASSERT_EQ(adrc::state_sub(a, b), adrc::internal::saturate_i32(static_cast<std::int64_t>(a) - b));
  }
}

}  // namespace

// The largest double below 0.5 rounds to 0: a rounding by adding 0.5 gives 1
// (0.49999999999999994 + 0.5 rounds to 1.0 in double); found by fuzz_fixed_point.
TEST(RoundSaturate, JustBelowOneHalfRoundsDown) {
  const double below_half = std::nextafter(0.5, 0.0);
  EXPECT_EQ(adrc::internal::round_saturate(below_half, 0, INT32_MIN, INT32_MAX), 0);
  EXPECT_EQ(adrc::internal::round_saturate(-below_half, 0, INT32_MIN, INT32_MAX), 0);
  EXPECT_EQ(adrc::internal::round_saturate(0.5, 0, INT32_MIN, INT32_MAX), 1);
  EXPECT_EQ(adrc::internal::round_saturate(-0.5, 0, INT32_MIN, INT32_MAX), -1);
  EXPECT_EQ(adrc::Q15::from_double(below_half / 32768.0).raw(), 0);
  EXPECT_EQ(adrc::Q15::from_double(1.5 / 32768.0).raw(), 2);
  EXPECT_EQ(adrc::Q15::from_double(-1.5 / 32768.0).raw(), -2);
}
