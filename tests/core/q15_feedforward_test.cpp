// Feed-forward in the Q15 controllers: u_ff is
// added to the command before limiting, and what the ADRC's observer and
// the exact PID's feed v see is the command the control law is responsible
// for, u_applied - u_ff. So a constant u_ff leaves the steady state at y = r,
// the ADRC with u_ff equals the exact PID with u_ff, and re-tuning is
// bumpless with u_ff active.
#include <gtest/gtest.h>

#include "typed_test_names.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "plant.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Q15;
using adrc::Status;

constexpr double kH = 0.001;
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}};
constexpr double kLsbY = 2.0 / 32768.0, kLsbU = 8.0 / 32768.0;

template <int N>
AdrcDesign design() {
  return N == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}

/// One closed-loop tick with the paper's plant (double), y quantised.
template <typename Ctrl>
Q15 tick(Ctrl& c, adrc::test::Plant& p, double r, double u_ff) {
  const Q15 u = c.step(Q15::from_double(r / kScaling.y_full_scale), Q15::from_double(p.y() / kScaling.y_full_scale),
                       Q15::from_double(u_ff / kScaling.u_full_scale));
  p.advance(u.to_double() * kScaling.u_full_scale);
  return u;
}

/// Settles with r = 0.5 and a constant u_ff = 0.4 (an observer that sees u_ff
/// settles the order-1 ADRC at y = 0.600) and returns the worst |y - r| over
/// the last quarter of the run.
template <typename Ctrl, int order, typename Design>
double steady_state_error(const Design& d) {
  Ctrl c;
  EXPECT_EQ(c.configure(d), Status::kOk);
  adrc::test::Plant p{order, 1.0, 1.0, 1.0, kH};
  const int ticks = order == 1 ? 10000 : 60000;
  double worst = 0.0;
  for (int k = 0; k < ticks; ++k) {
    (void)tick(c, p, 0.5, 0.4);
    if (k >= ticks - ticks / 4) worst = std::fmax(worst, std::fabs(p.y() - 0.5));
  }
  return worst;
}

// |y - r| within 2 LSB of y plus |P(0)| = 1 times 1 LSB of u (the bound of
// q15_accuracy_test's steady-state check).
constexpr double kSteadyBound = 2.0 * kLsbY + 1.0 * kLsbU;

TEST(Q15FeedForward, ConstantFeedForwardLeavesNoSteadyStateErrorAdrc1) {
  const double e =
      steady_state_error<adrc::Q15Adrc<1>, 1>(adrc::design_q15_adrc<1>(design<1>(), adrc::Seconds{kH}, kScaling));
  std::printf("ADRC 1, u_ff = 0.4: steady-state |y - r| = %.3g\n", e);
  EXPECT_LE(e, kSteadyBound);
}
TEST(Q15FeedForward, ConstantFeedForwardLeavesNoSteadyStateErrorAdrc2) {
  const double e =
      steady_state_error<adrc::Q15Adrc<2>, 2>(adrc::design_q15_adrc<2>(design<2>(), adrc::Seconds{kH}, kScaling));
  std::printf("ADRC 2, u_ff = 0.4: steady-state |y - r| = %.3g\n", e);
  EXPECT_LE(e, kSteadyBound);
}
TEST(Q15FeedForward, ConstantFeedForwardLeavesNoSteadyStateErrorPidfExact1) {
  const double e = steady_state_error<adrc::Q15PidfExact<1>, 1>(
      adrc::design_q15_pidf_exact<1>(design<1>(), adrc::Seconds{kH}, kScaling));
  std::printf("exact PID 1, u_ff = 0.4: steady-state |y - r| = %.3g\n", e);
  EXPECT_LE(e, kSteadyBound);
}
TEST(Q15FeedForward, ConstantFeedForwardLeavesNoSteadyStateErrorPidfExact2) {
  const double e = steady_state_error<adrc::Q15PidfExact<2>, 2>(
      adrc::design_q15_pidf_exact<2>(design<2>(), adrc::Seconds{kH}, kScaling));
  std::printf("exact PID 2, u_ff = 0.4: steady-state |y - r| = %.3g\n", e);
  EXPECT_LE(e, kSteadyBound);
}
TEST(Q15FeedForward, ConstantFeedForwardLeavesNoSteadyStateErrorPidf) {
  // The PIDF already had these semantics (u_ff outside the integrator): a reference.
  const double e1 =
      steady_state_error<adrc::Q15Pidf<1>, 1>(adrc::design_q15_pidf<1>(design<1>(), adrc::Seconds{kH}, kScaling));
  const double e2 =
      steady_state_error<adrc::Q15Pidf<2>, 2>(adrc::design_q15_pidf<2>(design<2>(), adrc::Seconds{kH}, kScaling));
  EXPECT_LE(e1, kSteadyBound);
  EXPECT_LE(e2, kSteadyBound);
}

/// The Q15 ADRC and the Q15 exact PID in the same closed loop with a
/// varying u_ff (a step, then a ramp) and limits: y within 2 LSB.
template <int N>
void adrc_equals_exact_pid_with_feed_forward(const adrc::OutputLimits<double>& limits) {
  adrc::Q15Adrc<N> a;
  adrc::Q15PidfExact<N> e;
  ASSERT_EQ(a.configure(adrc::design_q15_adrc<N>(design<N>(), adrc::Seconds{kH}, kScaling, limits)), Status::kOk);
  ASSERT_EQ(e.configure(adrc::design_q15_pidf_exact<N>(design<N>(), adrc::Seconds{kH}, kScaling, limits)), Status::kOk);
  adrc::test::Plant pa{N, 1.0, 1.0, 1.0, kH}, pe = pa;
  const int ticks = N == 1 ? 6000 : 40000;
  double worst = 0.0;
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kH;
    const double r = t < (N == 1 ? 3.0 : 20.0) ? 0.5 : -0.3;
    const double u_ff = t < 0.5 ? 0.0 : (t < (N == 1 ? 2.0 : 10.0) ? 0.4 : 0.4 - 0.1 * t);
    (void)tick(a, pa, r, std::fmax(-2.0, u_ff));
    (void)tick(e, pe, r, std::fmax(-2.0, u_ff));
    worst = std::fmax(worst, std::fabs(pa.y() - pe.y()));
  }
  std::printf("order %d: max |y_adrc - y_exact| = %.2f LSB of y\n", N, worst / kLsbY);
  EXPECT_LE(worst, 2.0 * kLsbY);
}

TEST(Q15FeedForward, AdrcEqualsExactPidWithFeedForwardOrder1) {
  adrc_equals_exact_pid_with_feed_forward<1>({});
  adrc_equals_exact_pid_with_feed_forward<1>({-1.0, 1.5});
}
TEST(Q15FeedForward, AdrcEqualsExactPidWithFeedForwardOrder2) {
  adrc_equals_exact_pid_with_feed_forward<2>({});
  adrc_equals_exact_pid_with_feed_forward<2>({-1.0, 1.5});
}

template <typename Ctrl>
struct Kind;
template <int N, adrc::Q15Precision P>
struct Kind<adrc::Q15Adrc<N, P>> {
  static constexpr int kOrder = N;
  static auto make(const AdrcDesign& d) { return adrc::design_q15_adrc<N>(d, adrc::Seconds{kH}, kScaling); }
};
template <int N, adrc::Q15Precision P>
struct Kind<adrc::Q15Pidf<N, P>> {
  static constexpr int kOrder = N;
  static auto make(const AdrcDesign& d) { return adrc::design_q15_pidf<N>(d, adrc::Seconds{kH}, kScaling); }
};

template <typename Ctrl>
class Q15RetuneWithFeedForward : public ::testing::Test {};
using Retunable = ::testing::Types<adrc::Q15Adrc<1>, adrc::Q15Adrc<2>, adrc::Q15Pidf<1>, adrc::Q15Pidf<2>,
                                   adrc::Q15Adrc<1, adrc::Q15Precision::kExtended>, adrc::Q15Adrc<2, adrc::Q15Precision::kExtended>,
                                   adrc::Q15Pidf<1, adrc::Q15Precision::kExtended>, adrc::Q15Pidf<2, adrc::Q15Precision::kExtended>>;
TYPED_TEST_SUITE(Q15RetuneWithFeedForward, Retunable, adrc::test::TypeIndexNames);

// Re-tuning with identical coefficients mid-run, u_ff active, changes
// nothing: the next command (and the ones after) equal the run without the
// retune (a re-tuning that ignores u_ff makes the Q15 ADRC jump by u_ff).
TYPED_TEST(Q15RetuneWithFeedForward, IdenticalCoefficientsChangeNothing) {
  using K = Kind<TypeParam>;
  TypeParam c;
  const auto d = K::make(design<K::kOrder>());
  ASSERT_EQ(c.configure(d), Status::kOk);
  adrc::test::Plant p{K::kOrder, 1.0, 1.0, 1.0, kH};
  for (int k = 0; k < 700; ++k) (void)tick(c, p, 0.5, 0.4);  // mid-transient, u_ff = 0.4 (1638 LSB of u)
  TypeParam retuned = c;
  ASSERT_EQ(retuned.retune(d), Status::kOk);
  adrc::test::Plant p2 = p;
  for (int k = 0; k < 200; ++k) {
    const Q15 u = tick(c, p, 0.5, 0.4), u_retuned = tick(retuned, p2, 0.5, 0.4);
    ASSERT_EQ(u.raw(), u_retuned.raw()) << "tick " << k << " after the retune";
  }
}

// With different coefficients in steady state and u_ff active, the command
// moves by at most 1 LSB.
TYPED_TEST(Q15RetuneWithFeedForward, NewCoefficientsInSteadyStateAreBumpless) {
  using K = Kind<TypeParam>;
  TypeParam c;
  ASSERT_EQ(c.configure(K::make(design<K::kOrder>())), Status::kOk);
  adrc::test::Plant p{K::kOrder, 2.0, 1.0, 1.0, kH};
  Q15 u_before{};
  for (int k = 0; k < (K::kOrder == 1 ? 12000 : 60000); ++k) u_before = tick(c, p, 1.0, 0.3);
  AdrcDesign other = design<K::kOrder>();
  other.observer_factor = 5.0;
  other.settling_time_s *= 0.8;
  ASSERT_EQ(c.retune(K::make(other)), Status::kOk);
  const Q15 u_after = tick(c, p, 1.0, 0.3);
  std::printf("retune with u_ff = 0.3: command %d -> %d LSB\n", u_before.raw(), u_after.raw());
  EXPECT_LE(std::abs(u_after.raw() - u_before.raw()), 1);
}

// set_applied_command() with u_ff active: an external clamp acts like an
// internal limit (the observer and the feed see the clamped command minus u_ff).
template <int N>
void external_clamp_with_feed_forward() {
  adrc::Q15Adrc<N> told, internal;
  adrc::Q15PidfExact<N> told_e, internal_e;
  ASSERT_EQ(told.configure(adrc::design_q15_adrc<N>(design<N>(), adrc::Seconds{kH}, kScaling)), Status::kOk);
  ASSERT_EQ(internal.configure(adrc::design_q15_adrc<N>(design<N>(), adrc::Seconds{kH}, kScaling, {-8.0, 1.0})),
            Status::kOk);
  ASSERT_EQ(told_e.configure(adrc::design_q15_pidf_exact<N>(design<N>(), adrc::Seconds{kH}, kScaling)), Status::kOk);
  ASSERT_EQ(internal_e.configure(adrc::design_q15_pidf_exact<N>(design<N>(), adrc::Seconds{kH}, kScaling, {-8.0, 1.0})),
            Status::kOk);
  adrc::test::Plant p1{N, 1.0, 1.0, 1.0, kH}, p2 = p1, p3 = p1, p4 = p1;
  const Q15 clamp = Q15::from_double(1.0 / 8.0);
  const auto clamped = [&](auto& c, adrc::test::Plant& p) {
    Q15 u = c.step(Q15::from_double(0.25), Q15::from_double(p.y() / 2.0), Q15::from_double(0.3 / 8.0));
    if (clamp < u) {
      u = clamp;
      c.set_applied_command(clamp);
    }
    p.advance(u.to_double() * 8.0);
    return u;
  };
  for (int k = 0; k < 4000; ++k) {
    ASSERT_EQ(clamped(told, p1), tick(internal, p2, 0.5, 0.3)) << "adrc, tick " << k;
    ASSERT_EQ(clamped(told_e, p3), tick(internal_e, p4, 0.5, 0.3)) << "exact PID, tick " << k;
  }
}

TEST(Q15FeedForward, ExternalClampActsLikeAnInternalLimit) {
  external_clamp_with_feed_forward<1>();
  external_clamp_with_feed_forward<2>();
}

namespace scale {

/// c / 2 and c * 2 with the mantissa kept (exact; the shift stays in the
/// gains' format 17 .. 32 for the designs below: checked).
adrc::Coefficient halved(adrc::Coefficient c) {
  EXPECT_LT(c.shift, adrc::kGainMaxShift);
  return {c.mantissa, static_cast<std::uint8_t>(c.shift + 1)};
}
adrc::Coefficient doubled(adrc::Coefficient c) {
  EXPECT_GT(c.shift, adrc::kGainMinShift);
  return {c.mantissa, static_cast<std::uint8_t>(c.shift - 1)};
}

/// The same for apply()'s conversions (31-bit mantissas, shifts 0 .. 62).
adrc::WideCoefficient halved_any(adrc::WideCoefficient c) {
  EXPECT_LT(c.shift, 62);
  return {c.mantissa, static_cast<std::uint8_t>(c.shift + 1)};
}
adrc::WideCoefficient doubled_any(adrc::WideCoefficient c) {
  EXPECT_GT(c.shift, 0);
  return {c.mantissa, static_cast<std::uint8_t>(c.shift - 1)};
}

/// Runs two copies of a controller through a step, re-tunes one of them
/// mid-transient to `retuned` and returns the largest difference of their
/// commands afterwards, in LSB of u.
template <typename Ctrl, typename Design>
int largest_difference_after_retune(const Design& d, const Design& retuned) {
  Ctrl a, b;
  EXPECT_EQ(a.configure(d), Status::kOk);
  EXPECT_EQ(b.configure(d), Status::kOk);
  adrc::test::Plant pa{2, 1.0, 1.0, 1.0, kH}, pb = pa;
  for (int k = 0; k < 1500; ++k) {
    (void)tick(a, pa, 1.0, 0.2);
    (void)tick(b, pb, 1.0, 0.2);
  }
  EXPECT_EQ(b.retune(retuned), Status::kOk);
  int worst = 0;
  for (int k = 0; k < 3000; ++k) {
    const double r = k < 1000 ? 1.0 : 0.4;  // a second step after the retune
    worst = std::max(worst, std::abs(tick(a, pa, r, 0.2).raw() - tick(b, pb, r, 0.2).raw()));
  }
  return worst;
}

// A re-tune to a design whose derivative state has another power-of-two
// scale (sigma_exp): the state is carried over to the new scale. Here the new
// set is the same controller with sigma halved (every coefficient on x2 or v
// changed to match), so nothing may change beyond the rounding; before the
// fix x2 / v kept their old scale and the command jumped.
TEST(Q15Retune, DerivativeStateFollowsANewScaleAdrc) {
  auto d = adrc::design_q15_adrc<2>(design<2>(), adrc::Seconds{kH}, kScaling);
  auto e = d;
  auto& c = e.coefficients;
  ASSERT_GE(c.sigma_exp, 1);
  c.sigma_exp = static_cast<std::uint8_t>(c.sigma_exp - 1);
  c.a12 = halved(c.a12);  // h sigma
  c.c2 = doubled(c.c2);   // b0 h U / (Y sigma)
  c.l2 = doubled(c.l2);   // L2 / sigma
  c.kv = halved(c.kv);    // KD Y sigma / (b0 U)
  const int worst = largest_difference_after_retune<adrc::Q15Adrc<2>>(d, e);
  std::printf("ADRC 2, sigma halved by retune: max |du| = %d LSB of u\n", worst);
  EXPECT_LE(worst, 2);
}

TEST(Q15Retune, DerivativeStateFollowsANewScalePidf) {
  auto d = adrc::design_q15_pidf<2>(design<2>(), adrc::Seconds{kH}, kScaling);
  auto e = d;
  auto& c = e.coefficients;
  ASSERT_GE(c.sigma_exp, 1);
  c.sigma_exp = static_cast<std::uint8_t>(c.sigma_exp - 1);
  c.a01 = halved(c.a01);  // Ad[0][1] sigma
  c.b1 = doubled(c.b1);   // Bd[1] / sigma
  c.fb = doubled(c.fb);   // Bd[0] / (Ad[0][1] sigma)
  c.kv = halved(c.kv);    // kd sigma Y / U
  // apply()'s conversions (any shift 0 .. 62):
  c.lag = halved_any(c.lag);  // R sigma
  c.slope = halved_any(c.slope);  // K sigma
  c.inv_slope = doubled_any(c.inv_slope);
  const int worst = largest_difference_after_retune<adrc::Q15Pidf<2>>(d, e);
  std::printf("PIDF 2, sigma halved by retune: max |du| = %d LSB of u\n", worst);
  EXPECT_LE(worst, 2);
}

}  // namespace scale

}  // namespace
