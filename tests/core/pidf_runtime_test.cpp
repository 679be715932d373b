// Behaviour of the floating-point PIDF: configuration errors, anti-windup,
// bad input, bumpless transfer and re-tuning.
#include "adrc/pidf.hpp"
#include "adrc/adrc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fast_path_check.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::AntiWindup;
using adrc::OutputLimits;
using adrc::PidfGains;
using adrc::PidfOptions;
using adrc::Status;

template <typename T, int N>
struct Case {
  using Real = T;
  static constexpr int kOrder = N;
};

template <typename C>
class PidfRuntime : public ::testing::Test {
 public:
  using Real = typename C::Real;
  static constexpr int kOrder = C::kOrder;
  using Ctrl = adrc::Pidf<Real, kOrder>;
  static constexpr double kH = 0.001;
  static AdrcDesign design() {
    return kOrder == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                       : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  }
  static adrc::test::Plant plant() { return {kOrder, 1.0, 1.0, 1.0, kH}; }
  static int settle_ticks() { return kOrder == 1 ? 6000 : 30000; }
};

using Cases = ::testing::Types<Case<float, 1>, Case<float, 2>, Case<double, 1>, Case<double, 2>>;
TYPED_TEST_SUITE(PidfRuntime, Cases, adrc::test::TypeIndexNames);

TYPED_TEST(PidfRuntime, RejectsInvalidGains) {
  typename TestFixture::Ctrl c;
  PidfGains g = adrc::pidf_equivalent(TestFixture::design());
  EXPECT_EQ(c.configure(g, adrc::Seconds{TestFixture::kH}), Status::kOk);
  PidfGains bad = g;
  bad.kp = -1.0;
  EXPECT_EQ(c.configure(bad, adrc::Seconds{TestFixture::kH}), Status::kMixedGainSigns);
  bad = g;
  bad.ki = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.configure(bad, adrc::Seconds{TestFixture::kH}), Status::kInvalidGain);
  bad = g;
  bad.tf_s = 0.0;
  EXPECT_EQ(c.configure(bad, adrc::Seconds{TestFixture::kH}), Status::kInvalidFilter);
  EXPECT_EQ(c.configure(g, adrc::Seconds{0.0}), Status::kInvalidSamplePeriod);
  if (TestFixture::kOrder == 2) {
    bad = g;
    bad.d = 0.0;
    EXPECT_EQ(c.configure(bad, adrc::Seconds{TestFixture::kH}), Status::kInvalidFilter);
  }
}

TYPED_TEST(PidfRuntime, FastPathGivesTheGeneralPathsCommands) {
  using T = typename TestFixture::Real;
  // As AdrcRuntime's test: a rate limit that never binds sends every tick
  // through the general path; the same bits are required, through the limit
  // (tracking anti-windup), manual mode and the resume after it.
  const T inf = std::numeric_limits<T>::infinity();
  typename TestFixture::Ctrl fast, general;
  PidfOptions<T> o_fast;
  o_fast.limits = adrc::OutputLimits<T>{-inf, T(1.05)};
  PidfOptions<T> o_general = o_fast;
  o_general.limits.rate_per_s = T(1e30);
  ASSERT_EQ(fast.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}, o_fast), Status::kOk);
  ASSERT_EQ(general.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}, o_general), Status::kOk);
  const auto same_state = [](const auto& a, const auto& b) {
    return a.integral() == b.integral() && a.filtered_measurement() == b.filtered_measurement();
  };
  const int limited = adrc::test::expect_fast_path_matches_general(fast, general, TestFixture::plant(),
                                                                  TestFixture::plant(), T(1.05), same_state);
  EXPECT_GT(limited, 0);
}

TYPED_TEST(PidfRuntime, TracksStepWithoutSteadyStateError) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  auto p = TestFixture::plant();
  for (int k = 0; k < TestFixture::settle_ticks(); ++k) {
    p.advance(static_cast<double>(c.step(T(1), static_cast<T>(p.y()))));
  }
  EXPECT_NEAR(p.y(), 1.0, 1e-4);
}

/// Overshoot after a long saturation, with and without anti-windup.
template <typename Fixture>
double overshoot_after_saturation(AntiWindup anti_windup) {
  using T = typename Fixture::Real;
  typename Fixture::Ctrl c;
  PidfOptions<T> options;
  options.limits = {T(-1.2), T(1.2)};
  options.anti_windup = anti_windup;
  EXPECT_EQ(c.configure(Fixture::design(), adrc::Seconds{Fixture::kH}, options), Status::kOk);
  // The plant's gain is halved for 3 s (an actuator fault): the command sits
  // at its limit while the error integrates; then the fault clears.
  adrc::test::Plant p = Fixture::plant();
  double peak = 0.0;
  const int n = 3 * Fixture::settle_ticks();
  for (int k = 0; k < n; ++k) {
    const double u = static_cast<double>(c.step(T(1), static_cast<T>(p.y())));
    p.advance(k < n / 3 ? 0.5 * u : u);
    if (k >= n / 3) peak = std::fmax(peak, p.y());
  }
  return peak - 1.0;
}

TYPED_TEST(PidfRuntime, AntiWindupReducesOvershootAfterSaturation) {
  const double with = overshoot_after_saturation<TestFixture>(AntiWindup::kTracking);
  const double without = overshoot_after_saturation<TestFixture>(AntiWindup::kNone);
  std::printf("overshoot after saturation: tracking %.4f, none %.4f\n", with, without);
  EXPECT_LT(with, 0.02);
  EXPECT_GT(without, 0.1);
}

TYPED_TEST(PidfRuntime, NonFiniteInputLeavesStateUntouchedAndRaisesFault) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  auto p = TestFixture::plant();
  for (int k = 0; k < 200; ++k) p.advance(static_cast<double>(c.step(T(1), static_cast<T>(p.y()))));
  const T yf = c.filtered_measurement(), dyf = c.filtered_derivative(), integ = c.integral();
  const T u_before = c.applied_command();
  for (int k = 0; k < 10; ++k) {
    const T bad = k % 2 == 0 ? std::numeric_limits<T>::quiet_NaN() : -std::numeric_limits<T>::infinity();
    EXPECT_EQ(c.step(k % 3 == 0 ? bad : T(1), k % 3 == 0 ? T(0) : bad), u_before);
  }
  EXPECT_EQ(c.filtered_measurement(), yf);
  EXPECT_EQ(c.filtered_derivative(), dyf);
  EXPECT_EQ(c.integral(), integ);
  EXPECT_TRUE(c.fault());
  c.clear_fault();
  EXPECT_TRUE(std::isfinite(static_cast<double>(c.step(T(1), static_cast<T>(p.y())))));
  EXPECT_FALSE(c.fault());
}

TYPED_TEST(PidfRuntime, ManualToAutomaticIsBumpless) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  auto p = TestFixture::plant();
  const T u_manual = T(0.7);
  c.set_manual(u_manual);
  for (int k = 0; k < 20000; ++k) {
    EXPECT_EQ(c.step(T(0), static_cast<T>(p.y())), u_manual);
    p.advance(static_cast<double>(u_manual));
  }
  c.set_automatic();
  const T y = static_cast<T>(p.y());
  EXPECT_LE(std::fabs(static_cast<double>(c.step(y, y) - u_manual)), 1e-6);
}

TYPED_TEST(PidfRuntime, RetuneInSteadyStateDoesNotMoveTheCommand) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  adrc::test::Plant p{TestFixture::kOrder, 2.0, 1.0, 1.0, TestFixture::kH};
  T u_before = T(0);
  double full_scale = 0.0;  // the largest command of the run
  for (int k = 0; k < 2 * TestFixture::settle_ticks(); ++k) {
    u_before = c.step(T(1), static_cast<T>(p.y()));
    full_scale = std::fmax(full_scale, std::fabs(static_cast<double>(u_before)));
    p.advance(static_cast<double>(u_before));
  }
  AdrcDesign other = TestFixture::design();
  other.observer_factor = 4.0;
  other.b0 = 1.7;
  ASSERT_EQ(c.retune(adrc::pidf_equivalent(other), adrc::Seconds{TestFixture::kH}), Status::kOk);
  EXPECT_LE(std::fabs(static_cast<double>(c.step(T(1), static_cast<T>(p.y())) - u_before)), 1e-6 * full_scale);
}

TEST(PidfExactReference, Order1ExactReferencePathTracksLikeAdrc) {
  // With the exact reference path the order-1 PIDF's step response is close
  // to the ADRC's (both paths are equal in continuous time).
  adrc::Pidf1d pidf;
  PidfOptions<double> options;
  options.reference_path = adrc::ReferencePath::kExact;
  const AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  ASSERT_EQ(pidf.configure(d, adrc::Seconds{0.0001}, options), Status::kOk);
  adrc::Adrc1d ctrl;
  ASSERT_EQ(ctrl.configure(d, adrc::Seconds{0.0001}), Status::kOk);
  adrc::test::Plant p1{1, 1.0, 1.0, 1.0, 0.0001}, p2{1, 1.0, 1.0, 1.0, 0.0001};
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    p1.advance(pidf.step(1.0, p1.y()));
    p2.advance(ctrl.step(1.0, p2.y()));
    worst = std::fmax(worst, std::fabs(p1.y() - p2.y()));
  }
  EXPECT_LT(worst, 2e-3);
}

// apply() switches the order-1 PIDF's reference path both ways, bumpless:
// after the switch in steady state the controller answers a reference step
// as one that ran on the new path all along (the filtered reference starts
// at r: a stale r(k-1) or filtered reference would show as a kick).
TEST(PidfExactReference, ApplySwitchesThePathAndAnswersAsTheNewPath) {
  const AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const adrc::Seconds h{0.001};
  PidfOptions<double> exact_options;
  exact_options.reference_path = adrc::ReferencePath::kExact;
  const auto exact_set = adrc::Pidf1d::design(d, h, exact_options);
  const auto weight_set = adrc::Pidf1d::design(d, h);
  ASSERT_EQ(exact_set.status, Status::kOk);
  ASSERT_EQ(weight_set.status, Status::kOk);
  for (const bool to_exact : {true, false}) {
    adrc::Pidf1d switched, reference;
    ASSERT_EQ(switched.configure(to_exact ? weight_set : exact_set), Status::kOk);
    ASSERT_EQ(reference.configure(to_exact ? exact_set : weight_set), Status::kOk);
    adrc::test::Plant p1{1, 1.0, 1.0, 1.0, h.value()}, p2{1, 1.0, 1.0, 1.0, h.value()};
    for (int k = 0; k < 20000; ++k) {  // both settled at r = 0.5
      p1.advance(switched.step(0.5, p1.y()));
      p2.advance(reference.step(0.5, p2.y()));
    }
    const double u_before = switched.applied_command();
    ASSERT_EQ(switched.apply(to_exact ? exact_set : weight_set), Status::kOk);
    double worst = 0.0;
    for (int k = 0; k < 3000; ++k) {  // then a reference step
      const double u1 = switched.step(1.5, p1.y());
      const double u2 = reference.step(1.5, p2.y());
      if (k == 0) {
        EXPECT_GT(std::fabs(u1 - u_before), 0.1) << "the step moves the command";
      }
      worst = std::fmax(worst, std::fabs(u1 - u2));
      p1.advance(u1);
      p2.advance(u2);
    }
    EXPECT_LT(worst, 1e-9) << (to_exact ? "to the exact path" : "to the set-point weight");
  }
}

}  // namespace
