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

// mul_exact(): round(x m / 2^shift), ties up, not saturated, against an
// __int128 model, for every shift 0..62, the edges and random values; the
// 64-bit-x variants for |x| <= 2^47 (built twice, like the product above:
// fixed_point_split_test checks the Cortex-M0+'s split form).
namespace {
__extension__ typedef __int128 Int128;
Int128 exact_model(std::int64_t m, std::int64_t x, int s) {
  const Int128 p = static_cast<Int128>(x) * m;
  if (s == 0) return p;
  const Int128 d = static_cast<Int128>(1) << s;
  const Int128 q = p + d / 2;
  return q >= 0 ? q / d : -((-q + d - 1) / d);
}
}  // namespace

TEST(FixedPoint, ExactProductIsTheRoundedUnsaturatedProduct) {
  std::mt19937_64 g(46);
  const std::int32_t edges32[] = {0, 1, -1, 2, -2, 32767, -32768, 65535, 65536, -65536, INT32_MAX, INT32_MIN,
                                  INT32_MAX - 1, INT32_MIN + 1, 1 << 30, -(1 << 30)};
  const std::int64_t edges64[] = {std::int64_t{1} << 31,    -(std::int64_t{1} << 31) - 1, std::int64_t{1} << 40,
                                  -(std::int64_t{1} << 40), std::int64_t{1} << 47,       -(std::int64_t{1} << 47),
                                  3LL * (1LL << 30),        -3LL * (1LL << 30)};
  const std::int16_t mantissas[] = {0, 1, -1, 16384, -16384, 32767, -32767, 12345, -23456};
  int checked = 0;
  for (int s = 0; s <= 62; ++s) {
    for (std::int16_t m : mantissas) {
      const adrc::Coefficient c{m, static_cast<std::uint8_t>(s)};
      for (std::int32_t x : edges32) {
        ASSERT_EQ(adrc::mul_exact(c, x), static_cast<std::int64_t>(exact_model(m, x, s))) << m << " " << x << " " << s;
        ASSERT_EQ(adrc::mul_exact(c, static_cast<std::int64_t>(x)), static_cast<std::int64_t>(exact_model(m, x, s)));
        ++checked;
      }
      for (std::int64_t x : edges64) {
        ASSERT_EQ(adrc::mul_exact(c, x), static_cast<std::int64_t>(exact_model(m, x, s))) << m << " " << x << " " << s;
      }
    }
    for (int i = 0; i < 20000; ++i) {
      const auto m = static_cast<std::int16_t>(static_cast<std::int64_t>(g() % 65535) - 32767);
      const auto x = static_cast<std::int32_t>(static_cast<std::uint32_t>(g()));
      const adrc::Coefficient c{m, static_cast<std::uint8_t>(s)};
      ASSERT_EQ(adrc::mul_exact(c, x), static_cast<std::int64_t>(exact_model(m, x, s))) << m << " " << x << " " << s;
      const std::int64_t x64 = static_cast<std::int64_t>(g() % ((std::uint64_t{1} << 48) + 1)) - (std::int64_t{1} << 47);
      ASSERT_EQ(adrc::mul_exact(c, x64), static_cast<std::int64_t>(exact_model(m, x64, s))) << m << " " << x64 << " " << s;
      // Wide coefficients in their format (|c| < 2^15: shift >= 16) on 64-bit x.
      if (s >= 16) {
        const auto mw = static_cast<std::int32_t>(static_cast<std::uint32_t>(g()) | 1U);
        const adrc::WideCoefficient w{mw == INT32_MIN ? INT32_MIN + 1 : mw, static_cast<std::uint8_t>(s)};
        ASSERT_EQ(adrc::mul_exact(w, x64), static_cast<std::int64_t>(exact_model(w.mantissa, x64, s)))
            << w.mantissa << " " << x64 << " " << s;
        ASSERT_EQ(adrc::mul_exact(w, x), static_cast<std::int64_t>(exact_model(w.mantissa, x, s)));
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000000);
}

// saturate_report(): saturates to int32 and raises the flag exactly when it changed the value.
TEST(FixedPoint, SaturateReportRaisesTheFlagOnlyWhenItSaturates) {
  const std::int64_t values[] = {0, 1, -1, INT32_MAX, INT32_MIN, std::int64_t{INT32_MAX} + 1, std::int64_t{INT32_MIN} - 1,
                                 std::int64_t{1} << 40, -(std::int64_t{1} << 40), INT64_MAX, INT64_MIN};
  for (std::int64_t v : values) {
    bool flag = false;
    const std::int32_t r = adrc::internal::saturate_report(v, flag);
    EXPECT_EQ(r, adrc::internal::saturate_i32(v)) << v;
    EXPECT_EQ(flag, r != v) << v;
  }
}
