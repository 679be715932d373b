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
template <int N>
struct Kind<adrc::Q15Adrc<N>> {
  static constexpr int kOrder = N;
  static auto make(const adrc::OutputLimits<double>& l) {
    return adrc::design_q15_adrc<N>(design<N>(), adrc::Seconds{kH}, kScaling, l);
  }
  static auto make(const AdrcDesign& d) { return adrc::design_q15_adrc<N>(d, adrc::Seconds{kH}, kScaling); }
};
template <int N>
struct Kind<adrc::Q15Pidf<N>> {
  static constexpr int kOrder = N;
  static auto make(const adrc::OutputLimits<double>& l) {
    return adrc::design_q15_pidf<N>(design<N>(), adrc::Seconds{kH}, kScaling, l);
  }
  static auto make(const AdrcDesign& d) { return adrc::design_q15_pidf<N>(d, adrc::Seconds{kH}, kScaling); }
};

template <typename Ctrl>
class Q15Runtime : public ::testing::Test {};
using Controllers = ::testing::Types<adrc::Q15Adrc<1>, adrc::Q15Adrc<2>, adrc::Q15Pidf<1>, adrc::Q15Pidf<2>>;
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
  const adrc::OutputLimits<double> limits{-1.0, 2.0, adrc::PerSecond{50.0}};  // 0.05 units (205 LSB) per tick
  ASSERT_EQ(c.configure(K::make(limits)), Status::kOk);
  adrc::test::Plant p{K::kOrder, 1.0, 1.0, 1.0, kH};
  const std::int16_t lo = Q15::from_double(-1.0 / 8.0).raw(), hi = Q15::from_double(2.0 / 8.0).raw();
  std::int16_t prev = 0;
  for (int k = 0; k < 6000; ++k) {
    const Q15 u = tick(c, p, (k / 1000) % 2 == 0 ? 1.0 : -0.5);
    ASSERT_GE(u.raw(), lo);
    ASSERT_LE(u.raw(), hi);
    ASSERT_LE(std::abs(u.raw() - prev), 206) << k;  // the rate limit, plus the output's rounding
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

bool same(const adrc::Coefficient& a, const adrc::Coefficient& b) {
  return a.mantissa == b.mantissa && a.shift == b.shift;
}
bool same(const adrc::Q15Limits& a, const adrc::Q15Limits& b) {
  return a.u_min == b.u_min && a.u_max == b.u_max && a.max_step == b.max_step;
}
template <int N>
bool same(const adrc::Q15AdrcCoefficients<N>& a, const adrc::Q15AdrcCoefficients<N>& b) {
  return same(a.a12, b.a12) && same(a.c1, b.c1) && same(a.c2, b.c2) && same(a.l1, b.l1) && same(a.l2, b.l2) &&
         same(a.lw, b.lw) && same(a.kr, b.kr) && same(a.kv, b.kv) && a.sigma_exp == b.sigma_exp &&
         a.tau_exp == b.tau_exp && same(a.limits, b.limits);
}
template <int N>
bool same(const adrc::Q15PidfCoefficients<N>& a, const adrc::Q15PidfCoefficients<N>& b) {
  return same(a.fb, b.fb) && same(a.a01, b.a01) && same(a.a11m1, b.a11m1) && same(a.b1, b.b1) &&
         same(a.kih, b.kih) && same(a.kpb, b.kpb) && same(a.kp, b.kp) && same(a.kv, b.kv) &&
         a.sigma_exp == b.sigma_exp && a.command_exp == b.command_exp && a.anti_windup == b.anti_windup && a.track.mantissa == b.track.mantissa && a.track.shift == b.track.shift &&
         same(a.limits, b.limits);
}

// The controllers keep their coefficients packed (docs/controllers.md): what
// they read back is the design's set, after configure() and after apply();
// after retune() the set's coefficients with the limits in force (in the
// set's command format).
TYPED_TEST(Q15Runtime, CoefficientsReadBackAsDesigned) {
  using K = Kind<TypeParam>;
  TypeParam c;
  const auto first = K::make(adrc::OutputLimits<double>{-1.0, 2.0, adrc::PerSecond{50.0}});
  ASSERT_EQ(c.configure(first), Status::kOk);
  EXPECT_TRUE(same(c.coefficients(), first.coefficients));
  AdrcDesign other = design<K::kOrder>();
  other.settling_time_s *= 0.7;
  other.b0 = 1.3;
  const auto second = K::make(other);
  ASSERT_EQ(c.apply(second), Status::kOk);
  EXPECT_TRUE(same(c.coefficients(), second.coefficients));
  EXPECT_FALSE(same(first.coefficients, second.coefficients));  // the check can tell two sets apart

  ASSERT_EQ(c.retune(first), Status::kOk);  // first's tuning, second's limits (none)
  auto expected = first.coefficients;
  int d = 0;
  if constexpr (!std::is_same_v<TypeParam, adrc::Q15Adrc<K::kOrder>>) {
    d = second.coefficients.command_exp - first.coefficients.command_exp;
  }
  ASSERT_EQ(adrc::internal::convert_limits(second.coefficients.limits, d, expected.limits), Status::kOk);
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

// Q15Limits' defaults are "no limit": every Q15 command passes them unchanged.
TEST(Q15LimitsDefaults, AreTheFullScaleOfTheStateFormat) {
  const adrc::Q15Limits none{};
  EXPECT_TRUE(adrc::internal::limits_in_format(none, adrc::kStateFracBits));
  EXPECT_EQ(none.max_step, 0);
  for (const int q : {-32768, -1, 0, 1, 32767}) {
    const std::int32_t u = adrc::q15_to_state(static_cast<std::int16_t>(q));
    EXPECT_EQ(adrc::internal::limit_command(u, 0, none), u) << q;
  }
}
