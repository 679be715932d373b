// Behaviour of the Q15 controllers beyond accuracy: limits and rate limit,
// windup protection, manual mode and bumpless transfer, re-tuning, the
// external command input, refused designs.
#include "adrc/q15_controllers.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <type_traits>

#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Q15;
using adrc::Status;

constexpr double kH = 0.001;
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}};

template <int N>
AdrcDesign design() {
  return N == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}

template <typename Ctrl>
struct Kind;
template <int N, adrc::Q15Precision P>
struct Kind<adrc::Q15Adrc<N, P>> {
  static constexpr int kOrder = N;
  static auto make(const adrc::OutputLimits<double>& l) {
    return adrc::design_q15_adrc<N>(design<N>(), adrc::Seconds{kH}, kScaling, l);
  }
  static auto make(const AdrcDesign& d) { return adrc::design_q15_adrc<N>(d, adrc::Seconds{kH}, kScaling); }
};
template <int N, adrc::Q15Precision P>
struct Kind<adrc::Q15Pidf<N, P>> {
  static constexpr int kOrder = N;
  static auto make(const adrc::OutputLimits<double>& l) {
    return adrc::design_q15_pidf<N>(design<N>(), adrc::Seconds{kH}, kScaling, l);
  }
  static auto make(const AdrcDesign& d) { return adrc::design_q15_pidf<N>(d, adrc::Seconds{kH}, kScaling); }
};

template <typename Ctrl>
class Q15Runtime : public ::testing::Test {};
using Controllers = ::testing::Types<adrc::Q15Adrc<1>, adrc::Q15Adrc<2>, adrc::Q15Pidf<1>, adrc::Q15Pidf<2>,
                                     adrc::Q15Adrc<1, adrc::Q15Precision::kExtended>, adrc::Q15Adrc<2, adrc::Q15Precision::kExtended>,
                                     adrc::Q15Pidf<1, adrc::Q15Precision::kExtended>, adrc::Q15Pidf<2, adrc::Q15Precision::kExtended>>;
TYPED_TEST_SUITE(Q15Runtime, Controllers, adrc::test::TypeIndexNames);

/// One closed-loop tick with the paper's plant (double), y quantised.
template <typename Ctrl>
Q15 tick(Ctrl& c, adrc::test::Plant& p, double r) {
  const Q15 u = c.step(Q15::from_double(r / kScaling.y_full_scale), Q15::from_double(p.y() / kScaling.y_full_scale));
  p.advance(u.to_double() * kScaling.u_full_scale);
  return u;
}

TYPED_TEST(Q15Runtime, OutputStaysWithinMagnitudeAndRateLimits) {
  using K = Kind<TypeParam>;
  TypeParam c;
  const adrc::OutputLimits<double> limits{-1.0, 2.0, adrc::PerSecond{50.0}};  // 0.05 units (204.8 LSB) per tick
  ASSERT_EQ(c.configure(K::make(limits)), Status::kOk);
  adrc::test::Plant p{K::kOrder, 1.0, 1.0, 1.0, kH};
  const std::int16_t lo = Q15::from_double(-1.0 / 8.0).raw(), hi = Q15::from_double(2.0 / 8.0).raw();
  std::int16_t prev = 0;
  for (int k = 0; k < 6000; ++k) {
    const Q15 u = tick(c, p, (k / 1000) % 2 == 0 ? 1.0 : -0.5);
    ASSERT_GE(u.raw(), lo);
    ASSERT_LE(u.raw(), hi);
    ASSERT_LE(std::abs(u.raw() - prev), 204) << k;  // the rate limit: never more than it allows (whole LSB)
    prev = u.raw();
  }
}

TYPED_TEST(Q15Runtime, ExternalClampActsLikeAnInternalLimit) {
  using K = Kind<TypeParam>;
  TypeParam told, internal;
  ASSERT_EQ(told.configure(K::make(adrc::OutputLimits<double>{})), Status::kOk);
  ASSERT_EQ(internal.configure(K::make(adrc::OutputLimits<double>{-8.0, 1.0})), Status::kOk);
  adrc::test::Plant p1{K::kOrder, 1.0, 1.0, 1.0, kH}, p2 = p1;
  const Q15 clamp = Q15::from_double(1.0 / 8.0);
  for (int k = 0; k < 4000; ++k) {
    const Q15 r = Q15::from_double(0.5), y1 = Q15::from_double(p1.y() / 2.0), y2 = Q15::from_double(p2.y() / 2.0);
    Q15 u1 = told.step(r, y1);
    if (clamp < u1) {
      u1 = clamp;
      told.set_applied_command(clamp);
    }
    const Q15 u2 = internal.step(r, y2);
    ASSERT_EQ(u1, u2) << "tick " << k;
    p1.advance(u1.to_double() * 8.0);
    p2.advance(u2.to_double() * 8.0);
  }
}

TYPED_TEST(Q15Runtime, ManualToAutomaticIsBumpless) {
  using K = Kind<TypeParam>;
  TypeParam c;
  ASSERT_EQ(c.configure(K::make(adrc::OutputLimits<double>{})), Status::kOk);
  adrc::test::Plant p{K::kOrder, 1.0, 1.0, 1.0, kH};
  const Q15 u_manual = Q15::from_double(0.7 / 8.0);
  c.set_manual(u_manual);
  for (int k = 0; k < 20000; ++k) {
    ASSERT_EQ(tick(c, p, 0.0), u_manual);
  }
  c.set_automatic();
  const Q15 y = Q15::from_double(p.y() / kScaling.y_full_scale);
  const Q15 u = c.step(y, y);  // r = y at the switch
  EXPECT_LE(std::abs(u.raw() - u_manual.raw()), 1);  // one LSB of u at most
}

TYPED_TEST(Q15Runtime, RetuneInSteadyStateMovesTheCommandByAtMostOneLsb) {
  using K = Kind<TypeParam>;
  TypeParam c;
  ASSERT_EQ(c.configure(K::make(adrc::OutputLimits<double>{})), Status::kOk);
  adrc::test::Plant p{K::kOrder, 2.0, 1.0, 1.0, kH};
  Q15 u_before{};
  for (int k = 0; k < (K::kOrder == 1 ? 12000 : 60000); ++k) u_before = tick(c, p, 1.0);
  AdrcDesign other = design<K::kOrder>();
  other.observer_factor = 5.0;
  other.settling_time_s *= 0.8;
  ASSERT_EQ(c.retune(K::make(other)), Status::kOk);
  const Q15 u_after = tick(c, p, 1.0);
  EXPECT_LE(std::abs(u_after.raw() - u_before.raw()), 1);
}

TYPED_TEST(Q15Runtime, RefusedDesignKeepsTheController) {
  using K = Kind<TypeParam>;
  TypeParam c;
  ASSERT_EQ(c.configure(K::make(adrc::OutputLimits<double>{})), Status::kOk);
  adrc::test::Plant p{K::kOrder, 1.0, 1.0, 1.0, kH};
  for (int k = 0; k < 100; ++k) tick(c, p, 1.0);
  TypeParam before = c;
  AdrcDesign bad = design<K::kOrder>();
  bad.b0 = 0.0;
  EXPECT_EQ(c.configure(K::make(bad)), Status::kInvalidB0);
  EXPECT_EQ(c.retune(K::make(bad)), Status::kInvalidB0);
  EXPECT_EQ(c.configure(K::make(adrc::OutputLimits<double>{-20.0, 1.0})), Status::kLimitBeyondFullScale);
  // The refused calls changed nothing: both copies answer alike from here on.
  adrc::test::Plant p2 = p;
  for (int k = 0; k < 500; ++k) ASSERT_EQ(tick(c, p, 1.0), tick(before, p2, 1.0)) << k;
}

template <int N>
bool same(const adrc::Q15AdrcCoefficients<N>& a, const adrc::Q15AdrcCoefficients<N>& b) {
  bool s = a.l1 == b.l1 && a.lw == b.lw && a.kr == b.kr && a.command_exp == b.command_exp && a.limits == b.limits;
  if constexpr (N == 1) {
    s = s && a.c1 == b.c1;
  } else {
    s = s && a.a12 == b.a12 && a.c2 == b.c2 && a.l2 == b.l2 && a.kv == b.kv && a.sigma_exp == b.sigma_exp;
  }
  return s;
}
template <int N>
bool same(const adrc::Q15PidfCoefficients<N>& a, const adrc::Q15PidfCoefficients<N>& b) {
  bool s = a.fb == b.fb && a.ki_h == b.ki_h && a.kpb == b.kpb && a.kp == b.kp && a.track == b.track &&
           a.command_exp == b.command_exp && a.error_shift == b.error_shift && a.anti_windup == b.anti_windup &&
           a.limits == b.limits;
  if constexpr (N == 2) {
    s = s && a.a01 == b.a01 && a.a11m1 == b.a11m1 && a.b1 == b.b1 && a.kv == b.kv && a.lag == b.lag &&
        a.slope == b.slope && a.inv_slope == b.inv_slope && a.sigma_exp == b.sigma_exp;
  }
  return s;
}

// The controllers keep their coefficients packed (docs/controllers.md): what
// they read back is the design's set, after configure() and after apply();
// after retune() the set's coefficients with the limits in force (Q15
// values: the same in every command format).
// The precision read back is the controller's: an extended controller runs
// a standard set in its own arithmetic.
template <typename Ctrl>
struct PrecisionOf;
template <template <int, adrc::Q15Precision> class C, int N, adrc::Q15Precision P>
struct PrecisionOf<C<N, P>> {
  static constexpr adrc::Q15Precision kValue = P;
};
TYPED_TEST(Q15Runtime, CoefficientsReadBackAsDesigned) {
  using K = Kind<TypeParam>;
  TypeParam c;
  const auto first = K::make(adrc::OutputLimits<double>{-1.0, 2.0, adrc::PerSecond{50.0}});
  ASSERT_EQ(c.configure(first), Status::kOk);
  EXPECT_TRUE(same(c.coefficients(), first.coefficients));
  EXPECT_EQ(c.coefficients().precision, PrecisionOf<TypeParam>::kValue);
  AdrcDesign other = design<K::kOrder>();
  other.settling_time_s *= 0.7;
  other.b0 = 1.3;
  const auto second = K::make(other);
  ASSERT_EQ(c.apply(second), Status::kOk);
  EXPECT_TRUE(same(c.coefficients(), second.coefficients));
  EXPECT_FALSE(same(first.coefficients, second.coefficients));  // the check can tell two sets apart

  ASSERT_EQ(c.retune(first), Status::kOk);  // first's tuning, second's limits (none)
  auto expected = first.coefficients;
  expected.limits = second.coefficients.limits;
  EXPECT_TRUE(same(c.coefficients(), expected));
  EXPECT_FALSE(same(c.coefficients(), first.coefficients));  // the limits differ
}

TYPED_TEST(Q15Runtime, SensorStuckAtTheRailsKeepsOutputBoundedAndRecovers) {
  using K = Kind<TypeParam>;
  TypeParam c;
  ASSERT_EQ(c.configure(K::make(adrc::OutputLimits<double>{-2.0, 2.0})), Status::kOk);
  const Q15 r = Q15::from_double(0.25);
  for (int k = 0; k < 5000; ++k) (void)c.step(r, Q15::from_raw(INT16_MAX));
  for (int k = 0; k < 5000; ++k) (void)c.step(r, Q15::from_raw(INT16_MIN));
  adrc::test::Plant p{K::kOrder, 1.0, 1.0, 1.0, kH};
  for (int k = 0; k < (K::kOrder == 1 ? 8000 : 60000); ++k) {
    const Q15 u = tick(c, p, 0.5);
    ASSERT_LE(std::abs(u.to_double() * 8.0), 2.0 + 1e-3);
  }
  EXPECT_NEAR(p.y(), 0.5, 2e-3);  // recovered: tracks the reference again
}

}  // namespace

// Q15Limits' defaults are "no limit": the whole Q15 range, no rate limit.
TEST(Q15LimitsDefaults, AreTheFullQ15Range) {
  const adrc::Q15Limits none{};
  EXPECT_TRUE(adrc::internal::limits_in_format(none));
  EXPECT_EQ(none.u_min, INT16_MIN);
  EXPECT_EQ(none.u_max, INT16_MAX);
  EXPECT_EQ(none.max_step, 0);
  // A controller configured without limits returns every command the law asks for.
  adrc::Q15Adrc<1> c;
  ASSERT_EQ(c.configure(adrc::design_q15_adrc<1>(design<1>(), adrc::Seconds{kH}, kScaling)), Status::kOk);
  EXPECT_EQ(c.limits(), none);
}
