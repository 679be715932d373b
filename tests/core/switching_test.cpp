// One switching contract, over random designs and switch
// times in transients, for every family and arithmetic:
// - the first automatic tick after manual mode continues from the manual
//   command (with and without feed-forward): |u - u_manual| <= 1e-6 of the
//   largest command (float, double) or 1 LSB (Q15);
// - re-tuning in a transient does not bump the command: the law at the
//   switch instant (the last reference and the current state, read through
//   the public accessors) gives the last command before and after
//   (float: 1e-6 of the largest command, the order-2 PIDF 5e-6; double:
//   1e-11; Q15: 1 LSB).
// The controllers' wrappers and the random cases: controller_wrappers.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "controller_wrappers.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::Status;
using adrc::test::Case;
using adrc::test::draw;
using adrc::test::order_of;

template <typename W>
class Switching : public ::testing::Test {};
TYPED_TEST_SUITE(Switching, adrc::test::AllControllers, adrc::test::TypeIndexNames);

TYPED_TEST(Switching, TheFirstAutomaticTickContinuesFromTheManualCommand) {
  constexpr int kOrder = order_of<TypeParam>();
  std::mt19937_64 rng(2000 + kOrder);
  int checked = 0;
  for (int i = 0; i < 60; ++i) {
    const Case k = draw(rng, kOrder);
    TypeParam w;
    if (w.configure(k) != Status::kOk) continue;  // a Q15 design refused (the Q15 floor): nothing to switch
    adrc::test::Plant plant(kOrder, k.plant_gain, k.plant_time_s, 1.0, k.h);
    double largest = std::fabs(k.u_manual);
    for (int t = 0; t < k.ticks_before; ++t) {
      const double u = w.step(k.r, plant.y(), k.u_ff);
      largest = std::max(largest, std::fabs(u));
      plant.advance(u);
    }
    w.set_manual(k.u_manual);
    double u_manual = 0.0;
    for (int t = 0; t < k.manual_ticks; ++t) {
      u_manual = w.step(k.r, plant.y(), k.u_ff);
      plant.advance(u_manual);
    }
    w.set_automatic();
    const double first = w.step(k.r, plant.y(), k.u_ff);  // r != y: an error is pending
    const double bound = TypeParam::lsb() > 0.0 ? TypeParam::lsb() : 1e-6 * std::max(largest, 1.0);
    EXPECT_LE(std::fabs(first - u_manual), bound)
        << "case " << i << ": manual " << u_manual << ", first automatic " << first << ", ff " << k.u_ff;
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

/// The law's command (without u_ff) at reference r and the controller's
/// current state, from its public accessors: what a re-tune must keep.
template <typename T, int N>
double law(const adrc::Adrc<T, N>& c, double r) {
  const auto k = c.coefficients();
  const auto x = c.state();
  double u = static_cast<double>(k.law.kr) * (r - static_cast<double>(x[0])) -
             static_cast<double>(x[N]) / static_cast<double>(k.b0);
  if constexpr (N == 2) u -= static_cast<double>(k.law.kd) * static_cast<double>(x[1]);
  return u;
}
template <typename T, int N>
double law(const adrc::Pidf<T, N>& c, double r) {
  const auto k = c.coefficients().law;
  const double yf = static_cast<double>(c.filtered_measurement());
  double u = static_cast<double>(k.kp_b_minus_1) * r + static_cast<double>(k.kp) * (r - yf) + static_cast<double>(c.integral());
  if constexpr (N == 2) u -= static_cast<double>(k.kd) * static_cast<double>(c.filtered_derivative());
  return u;
}
template <typename T, int N>
double law(const adrc::PidfExact<T, N>& c, double r) {
  const auto k = c.coefficients();
  return static_cast<double>(k.kr) * r + static_cast<double>(c.integral()) -
         static_cast<double>(k.kp) * static_cast<double>(c.filtered_measurement()) -
         static_cast<double>(k.kd) * static_cast<double>(c.filtered_derivative());
}

// The Q15 laws in units of the Q15 LSB of u, from the raw states and the
// coefficients in force (Coefficient::value(): exact in double), at the Q15
// reference r: what the integer step would compute at that instant. r, y and
// the estimates are in the signal format (2^28 = full scale), commands in the
// command format (2^(30 - command_exp) = U: 2^(15 - command_exp) units per LSB).
inline double signal_of(adrc::Q15 r) { return static_cast<double>(adrc::q15_to_signal(r.raw())); }
inline double per_lsb(int command_exp) { return std::ldexp(1.0, 15 - command_exp); }
template <int N, adrc::Q15Precision P>
double law_lsb(const adrc::Q15Adrc<N, P>& c, adrc::Q15 r) {
  const auto k = c.coefficients();
  double u = k.kr.value() * (signal_of(r) - c.x1()) + static_cast<double>(c.w());
  if constexpr (N == 2) u -= k.kv.value() * c.x2();
  return u / per_lsb(k.command_exp);
}
template <int N, adrc::Q15Precision P>
double law_lsb(const adrc::Q15Pidf<N, P>& c, adrc::Q15 r) {
  const auto k = c.coefficients();
  // The integrator holds I + ki h/2 e: the law's I is that less the half step at the current state.
  const double e = std::floor((signal_of(r) - c.filtered_measurement()) / std::ldexp(1.0, k.error_shift));
  double u = k.kpb.value() * signal_of(r) - k.kp.value() * c.filtered_measurement() +
             static_cast<double>(c.integral()) - k.ki_h.value() * e;
  if constexpr (N == 2) u -= k.kv.value() * c.filtered_derivative();
  return u / per_lsb(k.command_exp);
}
// The exact PID runs the ADRC's law on the ADRC's state (its PID
// coordinates are read through rounded conversions).
template <int N, adrc::Q15Precision P>
double law_lsb(const adrc::Q15PidfExact<N, P>& c, adrc::Q15 r) {
  const auto k = c.coefficients().adrc;
  double u = k.kr.value() * (signal_of(r) - c.x1()) + static_cast<double>(c.w());
  if constexpr (N == 2) u -= k.kv.value() * c.x2();
  return u / per_lsb(k.command_exp);
}

// The law at the switch instant (the last reference, the current state)
// gives the last command, before and after a re-tune in a transient: the
// command has no jump to take at the next tick (what the next tick adds is
// the new law's answer to the new measurement). Float 1e-6 (Pidf<float, 2>
// 5e-6), double 1e-11 of the largest command; Q15 1 LSB of u (and the law before reproduces the
// applied command less u_ff within 1 LSB: the reading is the controller's).
TYPED_TEST(Switching, RetuningInATransientKeepsTheCommandAtTheSwitch) {
  constexpr int kOrder = order_of<TypeParam>();
  std::mt19937_64 rng(3000 + kOrder);
  int checked = 0;
  for (int i = 0; i < 60; ++i) {
    const Case k = draw(rng, kOrder);
    TypeParam w;
    if (w.configure(k) != Status::kOk) continue;  // a Q15 design refused (the Q15 floor)
    adrc::test::Plant plant(kOrder, k.plant_gain, k.plant_time_s, 1.0, k.h);
    double u = 0.0, largest = 0.0;
    for (int t = 0; t < k.ticks_before; ++t) {
      u = w.step(k.r, plant.y(), k.u_ff);
      largest = std::max(largest, std::fabs(u));
      plant.advance(u);
    }
    if constexpr (TypeParam::lsb() != 0.0) {
      const adrc::Q15 r = adrc::Q15::from_double(k.r / TypeParam::kY);
      const double u_lsb = w.c.applied_command().raw() - adrc::Q15::from_double(k.u_ff / TypeParam::kU).raw();
      const double before = law_lsb(w.c, r);
      const Status retuned = w.retune(k);
      if (retuned != Status::kOk) continue;  // the new design refused in Q15
      const double after = law_lsb(w.c, r);
      EXPECT_NEAR(before, u_lsb, 1.0) << "case " << i << " (the law reproduces the last command)";
      EXPECT_NEAR(after, before, 1.0) << "case " << i << ": the law at the switch moved (LSB of u)";
    } else {
      const double before = law(w.c, k.r);
      ASSERT_EQ(w.retune(k), Status::kOk);
      const double after = law(w.c, k.r);
      // Float: 1e-6 of the largest command, except the order-2 PIDF, whose
      // derivative term (up to ~50 times the command in these transients)
      // is rounded in float where the integrator absorbs it: 5e-6 (worst
      // measured 3.1e-6).
      constexpr bool kFloat = std::is_same_v<decltype(w.c.applied_command()), float>;
      constexpr bool kPidf2f = std::is_same_v<decltype(w.c), adrc::Pidf<float, 2>>;
      const double tol = (kFloat ? (kPidf2f ? 5e-6 : 1e-6) : 1e-11) * std::max(largest, 1.0);
      EXPECT_NEAR(before, u - k.u_ff, tol) << "case " << i << " (the law reproduces the last command)";
      EXPECT_NEAR(after, before, tol) << "case " << i << ": the law at the switch moved";
    }
    ++checked;
  }
  EXPECT_GE(checked, TypeParam::lsb() != 0.0 ? 30 : 60);
}

// The order-2 PIDF's filter lag is carried over by a re-tune: on a ramp of
// y, a controller re-tuned from design A to B moves its command, tick for
// tick afterwards, as a controller that ran B all along (their filters then
// hold the same state: the ramp's fixed point of B's filter; the commands
// differ by a constant, the integrators'). Before, the re-tuned filter
// started from A's lag and its command moved up to 8 times faster than
// B's for tens of ticks (the gain-scheduling target test). Float 1e-5,
// double 1e-10 of the largest command per tick; Q15 3 LSB.
template <typename W>
class PidfRetune : public ::testing::Test {};
using OrderTwoPidfs = ::testing::Types<adrc::test::Floating<adrc::Pidf<float, 2>>, adrc::test::Floating<adrc::Pidf<double, 2>>,
                                       adrc::test::Fixed<adrc::Q15Pidf<2>>>;
TYPED_TEST_SUITE(PidfRetune, OrderTwoPidfs, adrc::test::TypeIndexNames);

TYPED_TEST(PidfRetune, OnARampTheReTunedFilterMovesAsTheNewOne) {
  std::mt19937_64 rng(5100);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 30; ++i) {
    Case k = draw(rng, 2);
    k.u_ff = 0.0;
    TypeParam retuned;
    TypeParam fresh;
    Case fresh_case = k;
    fresh_case.design = k.retuned;
    if (retuned.configure(k) != Status::kOk || fresh.configure(fresh_case) != Status::kOk) continue;
    const double tf_ticks = k.design.settling_time_s / k.h;  // long enough for both filters to reach the ramp
    const int ramp_ticks = static_cast<int>(std::min(4.0 * tf_ticks, 20000.0));
    const double slope_per_tick = (0.5 + u01(rng)) / ramp_ticks;  // y from 0 to about 1
    const double r = 2.0;
    double y = 0.0, last_a = 0.0, last_b = 0.0, largest = 0.0;
    for (int t = 0; t < ramp_ticks; ++t, y += slope_per_tick) {
      last_a = retuned.step(r, y, 0.0);
      last_b = fresh.step(r, y, 0.0);
    }
    if (retuned.retune(k) != Status::kOk) continue;  // a Q15 design refused
    double worst = 0.0;
    for (int t = 0; t < 50; ++t, y += slope_per_tick) {
      const double a = retuned.step(r, y, 0.0);
      const double b = fresh.step(r, y, 0.0);
      largest = std::max({largest, std::fabs(a), std::fabs(b)});
      worst = std::max(worst, std::fabs((a - last_a) - (b - last_b)));
      last_a = a;
      last_b = b;
    }
    const double tol = TypeParam::lsb() > 0.0 ? 3.0 * TypeParam::lsb()
                       : (std::is_same_v<decltype(retuned.c.applied_command()), float> ? 1e-5 : 1e-10) * std::max(largest, 1.0);
    EXPECT_LE(worst, tol) << "case " << i << ": the re-tuned command moves unlike the new controller's";
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

// The contract's first rule: the command lies inside the limits from the
// start (limits that exclude 0), before the first tick and at it.
TYPED_TEST(Switching, TheCommandIsInsideTheLimitsFromTheStart) {
  constexpr int kOrder = order_of<TypeParam>();
  std::mt19937_64 rng(4000 + kOrder);
  int checked = 0;
  for (int i = 0; i < 20; ++i) {
    const Case k = draw(rng, kOrder);
    TypeParam w;
    if (w.configure_limited(k, 0.5, 2.0) != Status::kOk) continue;
    EXPECT_GE(w.applied(), 0.5 - TypeParam::lsb()) << "case " << i << " before the first tick";
    EXPECT_LE(w.applied(), 2.0 + TypeParam::lsb()) << "case " << i;
    const double u = w.step(k.r, 0.0, 0.0);
    EXPECT_GE(u, 0.5 - TypeParam::lsb()) << "case " << i << " at the first tick";
    EXPECT_LE(u, 2.0 + TypeParam::lsb()) << "case " << i;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
