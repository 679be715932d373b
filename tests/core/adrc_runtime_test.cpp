// Behaviour of the floating-point discrete ADRC: configuration errors, limits,
// bad input, bumpless transfer, re-tuning, external commands.
#include "adrc/adrc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fast_path_check.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::OutputLimits;
using adrc::Status;

template <typename T, int N>
struct Case {
  using Real = T;
  static constexpr int kOrder = N;
};

template <typename C>
class AdrcRuntime : public ::testing::Test {
 public:
  using Real = typename C::Real;
  static constexpr int kOrder = C::kOrder;
  using Ctrl = adrc::Adrc<Real, kOrder>;
  static constexpr double kH = 0.001;
  static AdrcDesign design() {
    return kOrder == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                       : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  }
  static adrc::test::Plant plant() { return {kOrder, 1.0, 1.0, 1.0, kH}; }
  /// Runs the closed loop for n ticks at reference r; returns the last command.
  static Real run(Ctrl& c, adrc::test::Plant& p, Real r, int n) {
    Real u = Real(0);
    for (int k = 0; k < n; ++k) {
      u = c.step(r, static_cast<Real>(p.y()));
      p.advance(static_cast<double>(u));
    }
    return u;
  }
  static double settle_ticks() { return kOrder == 1 ? 6000 : 30000; }
};

using Cases = ::testing::Types<Case<float, 1>, Case<float, 2>, Case<double, 1>, Case<double, 2>>;
TYPED_TEST_SUITE(AdrcRuntime, Cases, adrc::test::TypeIndexNames);

TYPED_TEST(AdrcRuntime, RejectsInvalidConfigurationAndKeepsTheOldOne) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  auto p = TestFixture::plant();
  TestFixture::run(c, p, T(1), 100);
  const auto state = c.state();
  AdrcDesign wrong_order = TestFixture::design();
  wrong_order.order = 3 - TestFixture::kOrder;
  EXPECT_EQ(c.configure(wrong_order, adrc::Seconds{TestFixture::kH}), Status::kOrderMismatch);
  EXPECT_EQ(c.configure(TestFixture::design(), adrc::Seconds{1.0}), Status::kSamplePeriodTooLarge);
  EXPECT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}, OutputLimits<T>{T(1), T(1)}),
            Status::kInvalidLimits);
  EXPECT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH},
                        OutputLimits<T>{T(-1), T(1), adrc::PerSecond{0}}),
            Status::kInvalidRateLimit);
  EXPECT_EQ(c.set_limits(OutputLimits<T>{T(2), T(-2)}), Status::kInvalidLimits);
  AdrcDesign bad_b0 = TestFixture::design();
  bad_b0.b0 = 0.0;
  EXPECT_EQ(c.retune(bad_b0, adrc::Seconds{TestFixture::kH}), Status::kInvalidB0);
  EXPECT_EQ(c.state(), state);
}

TYPED_TEST(AdrcRuntime, FastPathGivesTheGeneralPathsCommands) {
  using T = typename TestFixture::Real;
  // A rate limit that never binds sends every tick through the general path
  // (the fast path's gate is NaN); without it, every tick whose command lies
  // strictly inside the limits takes the fast path. Both must give the same
  // bits, through the limit at 1.05 (reached after the step) and manual mode.
  const T inf = std::numeric_limits<T>::infinity();
  typename TestFixture::Ctrl fast, general;
  ASSERT_EQ(fast.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}, OutputLimits<T>{-inf, T(1.05)}),
            Status::kOk);
  ASSERT_EQ(general.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH},
                              OutputLimits<T>{-inf, T(1.05), adrc::PerSecond{1e30}}),
            Status::kOk);
  const auto same_state = [](const auto& a, const auto& b) { return a.state() == b.state(); };
  const int limited = adrc::test::expect_fast_path_matches_general(fast, general, TestFixture::plant(),
                                                                  TestFixture::plant(), T(1.05), same_state);
  EXPECT_GT(limited, 0);  // the limit was reached: both paths were exercised
}

TYPED_TEST(AdrcRuntime, FirstCommandAnswersFirstMeasurementWithoutDelay) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  const auto gains = adrc::adrc_gains(TestFixture::design());
  EXPECT_NEAR(static_cast<double>(c.step(T(1), T(0))), gains.k_p, 1e-6 * gains.k_p);
}

TYPED_TEST(AdrcRuntime, TracksStepAndRejectsLoadDisturbance) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  auto p = TestFixture::plant();
  const int n = static_cast<int>(TestFixture::settle_ticks());
  TestFixture::run(c, p, T(1), n);
  EXPECT_NEAR(p.y(), 1.0, 1e-4);
  // A load at the plant input: the observer's f absorbs it.
  for (int k = 0; k < n; ++k) p.advance(static_cast<double>(c.step(T(1), static_cast<T>(p.y()))) + 0.5);
  EXPECT_NEAR(p.y(), 1.0, 1e-4);
}

TYPED_TEST(AdrcRuntime, OutputStaysWithinMagnitudeAndRateLimits) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  const OutputLimits<T> limits{T(-0.5), T(1.5), adrc::PerSecond{100}};  // 0.1 per tick
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}, limits), Status::kOk);
  auto p = TestFixture::plant();
  T u_prev = T(0);
  for (int k = 0; k < 3000; ++k) {
    const T r = (k / 500) % 2 == 0 ? T(1) : T(-1);
    const T u = c.step(r, static_cast<T>(p.y()));
    ASSERT_GE(u, limits.u_min);
    ASSERT_LE(u, limits.u_max);
    ASSERT_LE(std::fabs(static_cast<double>(u - u_prev)), 0.1 * (1 + 1e-6));
    u_prev = u;
    p.advance(static_cast<double>(u));
  }
}

TYPED_TEST(AdrcRuntime, NonFiniteInputLeavesStateUntouchedAndRaisesFault) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  auto p = TestFixture::plant();
  TestFixture::run(c, p, T(1), 200);
  const auto state = c.state();
  const T u_before = c.applied_command();
  const T bad[] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                   -std::numeric_limits<T>::infinity()};
  for (int k = 0; k < 10; ++k) {
    const T b = bad[k % 3];
    const T u = (k % 2 == 0) ? c.step(T(1), b) : c.step(b, T(0.5), T(0));
    EXPECT_TRUE(std::isfinite(static_cast<double>(u)));
    EXPECT_EQ(u, u_before);
  }
  EXPECT_EQ(c.step(T(1), T(0.5), bad[0]), u_before);  // bad feed-forward too
  EXPECT_EQ(c.state(), state);
  EXPECT_TRUE(c.fault());
  c.clear_fault();
  EXPECT_FALSE(c.fault());
  const T u = c.step(T(1), static_cast<T>(p.y()));  // recovers on the next valid sample
  EXPECT_TRUE(std::isfinite(static_cast<double>(u)));
  EXPECT_FALSE(c.fault());
  EXPECT_NE(c.state(), state);
}

TYPED_TEST(AdrcRuntime, ManualToAutomaticIsBumpless) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  auto p = TestFixture::plant();
  const T u_manual = T(0.7);
  c.set_manual(u_manual);
  EXPECT_EQ(c.mode(), adrc::Mode::kManual);
  // The operator holds the plant at u_manual until it settles at y = 0.7.
  for (int k = 0; k < 20000; ++k) {
    EXPECT_EQ(c.step(T(0), static_cast<T>(p.y())), u_manual);
    p.advance(static_cast<double>(u_manual));
  }
  c.set_automatic();
  const T y = static_cast<T>(p.y());
  const T u = c.step(y, y);  // r = y at the switch
  const double full_scale = 1.0;
  EXPECT_LE(std::fabs(static_cast<double>(u - u_manual)), 1e-6 * full_scale);
}

TYPED_TEST(AdrcRuntime, RetuneInSteadyStateDoesNotMoveTheCommand) {
  using T = typename TestFixture::Real;

  typename TestFixture::Ctrl c;
  ASSERT_EQ(c.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  adrc::test::Plant p{TestFixture::kOrder, 2.0, 1.0, 1.0, TestFixture::kH};
  const T u_before = TestFixture::run(c, p, T(1), static_cast<int>(2 * TestFixture::settle_ticks()));
  AdrcDesign faster = TestFixture::design();
  faster.settling_time_s *= 0.8;
  faster.observer_factor = 5.0;
  faster.b0 = 1.5;
  ASSERT_EQ(c.retune(faster, adrc::Seconds{TestFixture::kH}), Status::kOk);
  const T u_after = c.step(T(1), static_cast<T>(p.y()));
  EXPECT_LE(std::fabs(static_cast<double>(u_after - u_before)), 1e-6);
}

TYPED_TEST(AdrcRuntime, ExternalClampTellsTheObserverLikeAnInternalLimit) {
  using T = typename TestFixture::Real;
  // A downstream clamp at 1.0 reported through set_applied_command() must act
  // exactly like the controller's own limit: the same trajectory, tick by tick.
  typename TestFixture::Ctrl told, internal;
  ASSERT_EQ(told.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH}), Status::kOk);
  ASSERT_EQ(internal.configure(TestFixture::design(), adrc::Seconds{TestFixture::kH},
                               OutputLimits<T>{-std::numeric_limits<T>::infinity(), T(1)}),
            Status::kOk);
  auto p1 = TestFixture::plant();
  auto p2 = TestFixture::plant();
  for (int k = 0; k < 4000; ++k) {
    const T u1 = std::fmin(told.step(T(1), static_cast<T>(p1.y())), T(1));
    told.set_applied_command(u1);
    p1.advance(static_cast<double>(u1));
    const T u2 = internal.step(T(1), static_cast<T>(p2.y()));
    p2.advance(static_cast<double>(u2));
    ASSERT_EQ(u1, u2) << "tick " << k;
  }
  EXPECT_EQ(told.state(), internal.state());
}

// Constexpr configuration: firmware can keep a checked controller in flash.
constexpr adrc::Adrc1f make_paper_controller() {
  adrc::Adrc1f c;
  (void)c.configure(AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                    adrc::Seconds{0.001});
  return c;
}
constexpr adrc::Adrc1f kPaperController = make_paper_controller();
static_assert(kPaperController.mode() == adrc::Mode::kAutomatic);

TEST(AdrcConstexpr, ConfiguredControllerCanBeAConstant) {
  adrc::Adrc1f c = kPaperController;
  EXPECT_FLOAT_EQ(c.step(1.0F, 0.0F), 4.0F);
}

}  // namespace
