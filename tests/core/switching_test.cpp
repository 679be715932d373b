// One switching contract (issue 20, item 1), over random designs and switch
// times in transients, for every family and arithmetic:
// - the first automatic tick after manual mode continues from the manual
//   command (with and without feed-forward): |u - u_manual| <= 1e-6 of the
//   largest command (float, double) or 1 LSB (Q15);
// - re-tuning in a transient does not bump the command: the law at the
//   switch instant (the last reference and the current state, read through
//   the public accessors) gives the last command before and after
//   (float: 1e-5, double: 1e-11 of the largest command).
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
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Status;

/// A random case: design (b0 of both signs), sample period, plant off the
/// model by up to 2x, reference, feed-forward, switch tick in the transient.
struct Case {
  AdrcDesign design;
  AdrcDesign retuned;
  double h = 1e-3;
  double plant_gain = 1.0;
  double plant_time_s = 1.0;
  double r = 1.0;
  double u_ff = 0.0;
  double u_manual = 0.0;
  int ticks_before = 0;  // automatic ticks before the switch (in the transient)
  int manual_ticks = 0;
};

Case draw(std::mt19937_64& rng, int order) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Case c;
  const double sign = u01(rng) < 0.5 ? -1.0 : 1.0;
  const double tsettle = order == 1 ? 0.5 + 1.5 * u01(rng) : 3.0 + 4.0 * u01(rng);
  const double g = 4.0 + 12.0 * u01(rng);
  const double b0 = sign * (0.5 + 1.5 * u01(rng));
  c.design = {order, adrc::Seconds{tsettle}, adrc::ObserverFactor{g}, adrc::InputGain{b0}};
  c.retuned = {order, adrc::Seconds{tsettle * (0.5 + u01(rng))}, adrc::ObserverFactor{g * (0.7 + 0.6 * u01(rng))},
               adrc::InputGain{b0 * (0.8 + 0.4 * u01(rng))}};
  const double wo = g * (order == 1 ? 4.0 : 6.0) / tsettle;
  c.h = std::pow(10.0, -2.0 - 2.0 * u01(rng)) / wo * 10.0;  // wo h from 1e-3 to 0.1
  c.plant_gain = sign * (0.5 + 1.5 * u01(rng)) * std::fabs(b0);  // K / T^n near b0 with T = 1
  c.plant_time_s = 1.0;
  c.r = (u01(rng) < 0.5 ? -1.0 : 1.0) * (0.2 + u01(rng));
  c.u_ff = u01(rng) < 0.5 ? 0.0 : 0.3 * (u01(rng) - 0.5);
  c.u_manual = 2.0 * (u01(rng) - 0.5);
  const int settle_ticks = static_cast<int>(tsettle / c.h);
  c.ticks_before = 1 + static_cast<int>(u01(rng) * 0.3 * settle_ticks);
  c.manual_ticks = 1 + static_cast<int>(u01(rng) * 0.1 * settle_ticks);
  return c;
}

/// A float or double controller behind a common interface.
template <typename Ctrl, typename T = typename std::decay_t<decltype(std::declval<Ctrl>().applied_command())>>
struct Floating {
  Ctrl c;
  double u_scale = 1.0;  // unused for floating point
  Status configure(const Case& k) { return c.configure(k.design, adrc::Seconds{k.h}); }
  Status configure_limited(const Case& k, double lo, double hi) {
    const adrc::OutputLimits<T> lim{static_cast<T>(lo), static_cast<T>(hi)};
    if constexpr (std::is_same_v<Ctrl, adrc::Pidf<T, Ctrl::kOrder>>) {
      adrc::PidfOptions<T> o;
      o.limits = lim;
      return c.configure(k.design, adrc::Seconds{k.h}, o);
    } else {
      return c.configure(k.design, adrc::Seconds{k.h}, lim);
    }
  }
  double applied() const { return static_cast<double>(c.applied_command()); }
  double step(double r, double y, double ff) {
    return static_cast<double>(c.step(static_cast<T>(r), static_cast<T>(y), static_cast<T>(ff)));
  }
  void set_manual(double u) { c.set_manual(static_cast<T>(u)); }
  void set_automatic() { c.set_automatic(); }
  Status retune(const Case& k) { return c.retune(k.retuned, adrc::Seconds{k.h}); }
  static constexpr double lsb() { return 0.0; }
};

/// A Q15 controller: y and r at full scale 4, u at full scale 16.
template <typename Ctrl>
struct Fixed {
  static constexpr double kY = 4.0, kU = 16.0;
  Ctrl c;
  static adrc::Q15Scaling scaling() { return {adrc::YFullScale{kY}, adrc::UFullScale{kU}}; }
  Status configure(const Case& k);
  Status configure_limited(const Case& k, double lo, double hi);
  double applied() const { return c.applied_command().to_double() * kU; }
  double step(double r, double y, double ff) {
    using adrc::Q15;
    return c.step(Q15::from_double(r / kY), Q15::from_double(y / kY), Q15::from_double(ff / kU)).to_double() * kU;
  }
  void set_manual(double u) { c.set_manual(adrc::Q15::from_double(u / kU)); }
  void set_automatic() { c.set_automatic(); }
  static constexpr double lsb() { return kU / 32768.0; }
};

template <>
Status Fixed<adrc::Q15Adrc<1>>::configure(const Case& k) {
  return c.configure(adrc::design_q15_adrc<1>(k.design, adrc::Seconds{k.h}, scaling()));
}
template <>
Status Fixed<adrc::Q15Adrc<2>>::configure(const Case& k) {
  return c.configure(adrc::design_q15_adrc<2>(k.design, adrc::Seconds{k.h}, scaling()));
}
template <>
Status Fixed<adrc::Q15Pidf<1>>::configure(const Case& k) {
  return c.configure(adrc::design_q15_pidf<1>(k.design, adrc::Seconds{k.h}, scaling()));
}
template <>
Status Fixed<adrc::Q15Pidf<2>>::configure(const Case& k) {
  return c.configure(adrc::design_q15_pidf<2>(k.design, adrc::Seconds{k.h}, scaling()));
}
template <>
Status Fixed<adrc::Q15PidfExact<1>>::configure(const Case& k) {
  return c.configure(adrc::design_q15_pidf_exact<1>(k.design, adrc::Seconds{k.h}, scaling()));
}
template <>
Status Fixed<adrc::Q15PidfExact<2>>::configure(const Case& k) {
  return c.configure(adrc::design_q15_pidf_exact<2>(k.design, adrc::Seconds{k.h}, scaling()));
}
#define ADRC_Q15_LIMITED(Type, design_fn)                                                                       \
  template <>                                                                                                   \
  Status Fixed<Type>::configure_limited(const Case& k, double lo, double hi) {                                  \
    return c.configure(design_fn(k.design, adrc::Seconds{k.h}, scaling(), adrc::OutputLimits<double>{lo, hi})); \
  }
ADRC_Q15_LIMITED(adrc::Q15Adrc<1>, adrc::design_q15_adrc<1>)
ADRC_Q15_LIMITED(adrc::Q15Adrc<2>, adrc::design_q15_adrc<2>)
ADRC_Q15_LIMITED(adrc::Q15Pidf<1>, adrc::design_q15_pidf<1>)
ADRC_Q15_LIMITED(adrc::Q15Pidf<2>, adrc::design_q15_pidf<2>)
ADRC_Q15_LIMITED(adrc::Q15PidfExact<1>, adrc::design_q15_pidf_exact<1>)
ADRC_Q15_LIMITED(adrc::Q15PidfExact<2>, adrc::design_q15_pidf_exact<2>)
#undef ADRC_Q15_LIMITED

template <typename W>
class Switching : public ::testing::Test {};

template <typename Ctrl>
struct OrderOf;
template <template <typename, int> class C, typename T, int N>
struct OrderOf<C<T, N>> {
  static constexpr int kValue = N;
};
template <template <int> class C, int N>
struct OrderOf<C<N>> {
  static constexpr int kValue = N;
};
template <typename W>
constexpr int order_of() {
  return OrderOf<decltype(W{}.c)>::kValue;
}

using Wrapped = ::testing::Types<
    Floating<adrc::Adrc<float, 1>>, Floating<adrc::Adrc<float, 2>>, Floating<adrc::Adrc<double, 1>>,
    Floating<adrc::Adrc<double, 2>>, Floating<adrc::Pidf<float, 1>>, Floating<adrc::Pidf<float, 2>>,
    Floating<adrc::Pidf<double, 1>>, Floating<adrc::Pidf<double, 2>>, Floating<adrc::PidfExact<float, 1>>,
    Floating<adrc::PidfExact<float, 2>>, Floating<adrc::PidfExact<double, 1>>, Floating<adrc::PidfExact<double, 2>>,
    Fixed<adrc::Q15Adrc<1>>, Fixed<adrc::Q15Adrc<2>>, Fixed<adrc::Q15Pidf<1>>, Fixed<adrc::Q15Pidf<2>>,
    Fixed<adrc::Q15PidfExact<1>>, Fixed<adrc::Q15PidfExact<2>>>;
TYPED_TEST_SUITE(Switching, Wrapped, adrc::test::TypeIndexNames);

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
  double u = static_cast<double>(k.kr) * (r - static_cast<double>(x[0])) -
             static_cast<double>(x[N]) / static_cast<double>(k.b0);
  if constexpr (N == 2) u -= static_cast<double>(k.kd) * static_cast<double>(x[1]);
  return u;
}
template <typename T, int N>
double law(const adrc::Pidf<T, N>& c, double r) {
  const auto k = c.coefficients();
  const double yf = static_cast<double>(c.filtered_measurement());
  return static_cast<double>(k.kpb1) * r + static_cast<double>(k.kp) * (r - yf) + static_cast<double>(c.integral()) -
         static_cast<double>(k.kd) * static_cast<double>(c.filtered_derivative());
}
template <typename T, int N>
double law(const adrc::PidfExact<T, N>& c, double r) {
  const auto k = c.coefficients();
  return static_cast<double>(k.kr) * r + static_cast<double>(c.integral()) -
         static_cast<double>(k.kp) * static_cast<double>(c.filtered_measurement()) -
         static_cast<double>(k.kd) * static_cast<double>(c.filtered_derivative());
}

// The law at the switch instant (the last reference, the current state)
// gives the last command, before and after a re-tune in a transient: the
// command has no jump to take at the next tick (what the next tick adds is
// the new law's answer to the new measurement).
TYPED_TEST(Switching, RetuningInATransientKeepsTheCommandAtTheSwitch) {
  if constexpr (TypeParam::lsb() != 0.0) {
    GTEST_SKIP() << "Q15: q15_runtime_test checks its re-tune";
  } else {
    constexpr int kOrder = order_of<TypeParam>();
    std::mt19937_64 rng(3000 + kOrder);
    int checked = 0;
    for (int i = 0; i < 60; ++i) {
      const Case k = draw(rng, kOrder);
      TypeParam w;
      ASSERT_EQ(w.configure(k), Status::kOk);
      adrc::test::Plant plant(kOrder, k.plant_gain, k.plant_time_s, 1.0, k.h);
      double u = 0.0, largest = 0.0;
      for (int t = 0; t < k.ticks_before; ++t) {
        u = w.step(k.r, plant.y(), k.u_ff);
        largest = std::max(largest, std::fabs(u));
        plant.advance(u);
      }
      const double before = law(w.c, k.r);
      ASSERT_EQ(w.retune(k), Status::kOk);
      const double after = law(w.c, k.r);
      const double tol = (std::is_same_v<decltype(w.c.applied_command()), float> ? 1e-5 : 1e-11) * std::max(largest, 1.0);
      EXPECT_NEAR(before, u - k.u_ff, tol) << "case " << i << " (the law reproduces the last command)";
      EXPECT_NEAR(after, before, tol) << "case " << i << ": the law at the switch moved";
      ++checked;
    }
    EXPECT_EQ(checked, 60);
  }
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
