// include/adrc/internal/constexpr_math.hpp against the standard library, in
// ulp (units in the last place of the std:: result), over the ranges the
// tuning uses: exp on [-50, 10], expm1 on [-0.35, 0.35], sqrt on [1e-10, 1e10].
// Tolerance 4 ulp; the measured worst is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "adrc/internal/constexpr_math.hpp"

namespace {

using adrc::internal::cexp;
using adrc::internal::cexpm1;
using adrc::internal::csqrt;

// Usable in constant expressions.
static_assert(cexp(0.0) == 1.0);
static_assert(cexpm1(0.0) == 0.0);
static_assert(csqrt(4.0) == 2.0);
static_assert(csqrt(0.25) == 0.5);
static_assert(cexp(1.0) > 2.718281828459045 - 1e-15 && cexp(1.0) < 2.718281828459045 + 1e-15);
static_assert(cexpm1(1e-20) == 1e-20);
static_assert(cexp(-1000.0) == 0.0);
static_assert(!(csqrt(-1.0) == csqrt(-1.0)));  // NaN

// Distance in representable doubles between a and b (same sign assumed).
std::int64_t ulp_distance(double a, double b) {
  if (a == b) return 0;
  std::int64_t ia = 0;
  std::int64_t ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  // Map the sign-magnitude bit patterns onto a monotonic integer line.
  if (ia < 0) ia = std::numeric_limits<std::int64_t>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<std::int64_t>::min() - ib;
  return ia > ib ? ia - ib : ib - ia;
}

template <class Mine, class Std, class Sample>
std::int64_t worst_ulp(Mine mine, Std ref, Sample sample, int n, double* at) {
  std::int64_t worst = 0;
  for (int i = 0; i < n; ++i) {
    const double x = sample(i);
    const std::int64_t d = ulp_distance(mine(x), ref(x));
    if (d > worst) {
      worst = d;
      *at = x;
    }
  }
  return worst;
}

constexpr int kSamples = 400000;

TEST(SimConstexprMath, ExpWithin4UlpOnMinus50To10) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> dist(-50.0, 10.0);
  double at = 0.0;
  const std::int64_t grid = worst_ulp([](double x) { return cexp(x); }, [](double x) { return std::exp(x); },
                                      [](int i) { return -50.0 + 60.0 * i / (kSamples - 1); }, kSamples, &at);
  const std::int64_t random = worst_ulp([](double x) { return cexp(x); }, [](double x) { return std::exp(x); },
                                        [&](int) { return dist(rng); }, kSamples, &at);
  std::printf("exp: worst %lld ulp (grid), %lld ulp (random), last worst at %.17g\n", static_cast<long long>(grid),
              static_cast<long long>(random), at);
  EXPECT_LE(grid, 4);
  EXPECT_LE(random, 4);
}

TEST(SimConstexprMath, Expm1Within4UlpOnMinus035To035) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> dist(-0.35, 0.35);
  std::uniform_real_distribution<double> expo(-300.0, -0.46);
  double at = 0.0;
  const auto mine = [](double x) { return cexpm1(x); };
  const auto ref = [](double x) { return std::expm1(x); };
  const std::int64_t grid =
      worst_ulp(mine, ref, [](int i) { return -0.35 + 0.7 * i / (kSamples - 1); }, kSamples, &at);
  const std::int64_t random = worst_ulp(mine, ref, [&](int) { return dist(rng); }, kSamples, &at);
  // Small magnitudes, both signs: |x| = 10^e for e in [-300, -0.46].
  const std::int64_t small = worst_ulp(
      mine, ref, [&](int i) { return (i % 2 == 0 ? 1.0 : -1.0) * std::pow(10.0, expo(rng)); }, kSamples, &at);
  std::printf("expm1: worst %lld ulp (grid), %lld (random), %lld (small |x|), last worst at %.17g\n",
              static_cast<long long>(grid), static_cast<long long>(random), static_cast<long long>(small), at);
  EXPECT_LE(grid, 4);
  EXPECT_LE(random, 4);
  EXPECT_LE(small, 4);
}

TEST(SimConstexprMath, SqrtWithin4UlpOn1eMinus10To1e10) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> expo(-10.0, 10.0);
  double at = 0.0;
  const auto mine = [](double x) { return csqrt(x); };
  const auto ref = [](double x) { return std::sqrt(x); };
  const std::int64_t random = worst_ulp(mine, ref, [&](int) { return std::pow(10.0, expo(rng)); }, kSamples, &at);
  const std::int64_t grid = worst_ulp(mine, ref, [](int i) { return 1.0 + 3.0 * i / (kSamples - 1); }, kSamples, &at);
  std::printf("sqrt: worst %lld ulp (log-uniform), %lld ulp ([1, 4] grid), last worst at %.17g\n",
              static_cast<long long>(random), static_cast<long long>(grid), at);
  EXPECT_LE(random, 4);
  EXPECT_LE(grid, 4);
}

TEST(SimConstexprMath, SpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(cexp(nan)));
  EXPECT_TRUE(std::isnan(cexpm1(nan)));
  EXPECT_TRUE(std::isnan(csqrt(nan)));
  EXPECT_EQ(cexp(800.0), inf);
  EXPECT_EQ(cexp(-800.0), 0.0);
  EXPECT_EQ(csqrt(inf), inf);
  EXPECT_EQ(csqrt(0.0), 0.0);
  EXPECT_FALSE(adrc::internal::is_finite(inf));
  EXPECT_FALSE(adrc::internal::is_finite(nan));
  EXPECT_TRUE(adrc::internal::is_finite(std::numeric_limits<double>::max()));
}

}  // namespace
