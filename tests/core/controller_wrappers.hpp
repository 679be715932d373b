// Every controller (18: three families, two orders, float, double and Q15)
// behind one interface, and the random cases, for the typed tests of the
// common contract (switching_test.cpp, contract_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc/units.hpp"

namespace adrc::test {

using adrc::AdrcDesign;
using adrc::Status;


/// What every random case of the property tests draws first, in this
/// order: the loop's sign (b0 and the plant's gain of either sign), the 2 %
/// settling time (order 1: 0.5 to 2 s, order 2: 3 to 7 s), g from 4 to 16
/// and |b0| from 0.5 to 2.
struct RandomDesign {
  AdrcDesign design;
  double sign = 1.0;
};
inline RandomDesign draw_design(std::mt19937_64& rng, int order) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  RandomDesign d;
  d.sign = u01(rng) < 0.5 ? -1.0 : 1.0;
  const double tsettle = order == 1 ? 0.5 + 1.5 * u01(rng) : 3.0 + 4.0 * u01(rng);
  const double g = 4.0 + 12.0 * u01(rng);
  const double b0 = d.sign * (0.5 + 1.5 * u01(rng));
  d.design = {order, adrc::Seconds{tsettle}, adrc::ObserverFactor{g}, adrc::InputGain{b0}};
  return d;
}
/// The plant's gain K (K / T^n with T = 1 s): the design's sign, 0.5 to 2
/// times |b0| (plants slower and faster than the model).
inline double draw_plant_gain(std::mt19937_64& rng, const RandomDesign& d) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  return d.sign * (0.5 + 1.5 * u01(rng)) * std::fabs(d.design.b0);
}
/// A sample period from 1 us to 10 ms, log-uniform, s.
inline double draw_sample_period_s(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  return std::pow(10.0, -6.0 + 4.0 * u01(rng));
}
/// The half span of symmetric command limits for a steady command u_ss:
/// off (infinite), loose (6 u_ss + 1) or tight (1.3 u_ss + 0.05), a third each.
inline double draw_limit_span(std::mt19937_64& rng, double u_ss) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int kind = static_cast<int>(u01(rng) * 3.0);
  return kind == 0 ? std::numeric_limits<double>::infinity() : (kind == 1 ? 6.0 * u_ss + 1.0 : 1.3 * u_ss + 0.05);
}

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
  const RandomDesign d = draw_design(rng, order);
  const double tsettle = d.design.settling_time_s, g = d.design.observer_factor, b0 = d.design.b0;
  c.design = d.design;
  c.retuned = {order, adrc::Seconds{tsettle * (0.5 + u01(rng))}, adrc::ObserverFactor{g * (0.7 + 0.6 * u01(rng))},
               adrc::InputGain{b0 * (0.8 + 0.4 * u01(rng))}};
  const double wo = g * (order == 1 ? 4.0 : 6.0) / tsettle;
  c.h = std::pow(10.0, -2.0 - 2.0 * u01(rng)) / wo * 10.0;  // wo h from 1e-3 to 0.1
  c.plant_gain = draw_plant_gain(rng, d);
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
  Status configure_limited(const Case& k, double lo, double hi) { return c.configure(designed(k.design, k.h, lo, hi)); }
  double applied() const { return static_cast<double>(c.applied_command()); }
  double step(double r, double y, double ff) {
    return static_cast<double>(c.step(static_cast<T>(r), static_cast<T>(y), static_cast<T>(ff)));
  }
  void set_manual(double u) { c.set_manual(static_cast<T>(u)); }
  void set_automatic() { c.set_automatic(); }
  Status retune(const Case& k) { return c.retune(k.retuned, adrc::Seconds{k.h}); }
  /// apply() of the re-tuned design's set, with limits [lo, hi].
  Status apply_limited(const Case& k, double lo, double hi) { return c.apply(designed(k.retuned, k.h, lo, hi)); }
  /// The set of `design` with limits [lo, hi] (configure(set) is
  /// configure(design, h, limits) bit for bit: design_apply_test).
  static auto designed(const adrc::AdrcDesign& design, double h, double lo, double hi) {
    const adrc::OutputLimits<T> lim{static_cast<T>(lo), static_cast<T>(hi)};
    if constexpr (std::is_same_v<Ctrl, adrc::Pidf<T, Ctrl::kOrder>>) {
      adrc::PidfOptions<T> o;
      o.limits = lim;
      return Ctrl::design(design, adrc::Seconds{h}, o);
    } else {
      return Ctrl::design(design, adrc::Seconds{h}, lim);
    }
  }
  Status set_limits(const Case&, double lo, double hi) {
    return c.set_limits(adrc::OutputLimits<T>{static_cast<T>(lo), static_cast<T>(hi)});
  }
  /// A set the design refused (b0 = 0), handed to apply() anyway.
  Status apply_refused(const Case& k) {
    AdrcDesign bad = k.retuned;
    bad.b0 = 0.0;
    return c.apply(Ctrl::design(bad, adrc::Seconds{k.h}));
  }
  static constexpr double lsb() { return 0.0; }
};

/// A Q15 controller: y and r at full scale 4, u at full scale 16.
template <typename Ctrl>
struct Fixed {
  static constexpr double kY = 4.0, kU = 16.0;
  Ctrl c;
  static adrc::Q15Scaling scaling() { return {adrc::YFullScale{kY}, adrc::UFullScale{kU}}; }
  Status configure(const Case& k) { return c.configure(Ctrl::design(k.design, adrc::Seconds{k.h}, scaling())); }
  Status configure_limited(const Case& k, double lo, double hi) {
    return c.configure(Ctrl::design(k.design, adrc::Seconds{k.h}, scaling(), adrc::OutputLimits<double>{lo, hi}));
  }
  double applied() const { return c.applied_command().to_double() * kU; }
  double step(double r, double y, double ff) {
    using adrc::Q15;
    return c.step(Q15::from_double(r / kY), Q15::from_double(y / kY), Q15::from_double(ff / kU)).to_double() * kU;
  }
  void set_manual(double u) { c.set_manual(adrc::Q15::from_double(u / kU)); }
  void set_automatic() { c.set_automatic(); }
  Status retune(const Case& k) { return c.retune(Ctrl::design(k.retuned, adrc::Seconds{k.h}, scaling())); }
  Status apply_limited(const Case& k, double lo, double hi) {
    return c.apply(Ctrl::design(k.retuned, adrc::Seconds{k.h}, scaling(), adrc::OutputLimits<double>{lo, hi}));
  }
  Status set_limits(const Case& k, double lo, double hi) {
    return c.set_limits(adrc::design_q15_limits(adrc::OutputLimits<double>{lo, hi}, scaling(), adrc::Seconds{k.h}));
  }
  Status apply_refused(const Case& k) {
    AdrcDesign bad = k.retuned;
    bad.b0 = 0.0;
    return c.apply(Ctrl::design(bad, adrc::Seconds{k.h}, scaling()));
  }
  static constexpr double lsb() { return kU / 32768.0; }
};

/// The order of a wrapped controller.
template <typename Ctrl>
struct OrderOf;
template <template <typename, int> class C, typename T, int N>
struct OrderOf<C<T, N>> {
  static constexpr int kValue = N;
};
template <typename T, int N, std::size_t D>
struct OrderOf<adrc::BasicAdrc<T, N, D>> {
  static constexpr int kValue = N;
};
template <template <int> class C, int N>
struct OrderOf<C<N>> {
  static constexpr int kValue = N;
};
template <template <int, adrc::Q15Precision> class C, int N, adrc::Q15Precision P>
struct OrderOf<C<N, P>> {
  static constexpr int kValue = N;
};
template <typename W>
constexpr int order_of() {
  return OrderOf<decltype(W{}.c)>::kValue;
}

using AllControllers = ::testing::Types<
    Floating<adrc::Adrc<float, 1>>, Floating<adrc::Adrc<float, 2>>, Floating<adrc::Adrc<double, 1>>,
    Floating<adrc::Adrc<double, 2>>, Floating<adrc::Pidf<float, 1>>, Floating<adrc::Pidf<float, 2>>,
    Floating<adrc::Pidf<double, 1>>, Floating<adrc::Pidf<double, 2>>, Floating<adrc::PidfExact<float, 1>>,
    Floating<adrc::PidfExact<float, 2>>, Floating<adrc::PidfExact<double, 1>>, Floating<adrc::PidfExact<double, 2>>,
    Fixed<adrc::Q15Adrc<1>>, Fixed<adrc::Q15Adrc<2>>, Fixed<adrc::Q15Pidf<1>>, Fixed<adrc::Q15Pidf<2>>,
    Fixed<adrc::Q15PidfExact<1>>, Fixed<adrc::Q15PidfExact<2>>,
    // The extended precision's types (docs/fixed-point.md, "Two precisions"): the same contract.
    Fixed<adrc::Q15Adrc<1, adrc::Q15Precision::kExtended>>, Fixed<adrc::Q15Adrc<2, adrc::Q15Precision::kExtended>>,
    Fixed<adrc::Q15Pidf<1, adrc::Q15Precision::kExtended>>, Fixed<adrc::Q15Pidf<2, adrc::Q15Precision::kExtended>>,
    Fixed<adrc::Q15PidfExact<1, adrc::Q15Precision::kExtended>>,
    Fixed<adrc::Q15PidfExact<2, adrc::Q15Precision::kExtended>>>;

}  // namespace adrc::test
