// The paper's order-1 case as a closed loop, for the target tests: Herbst's
// discrete ADRC (current observer) on the first-order plant y' = (K u - y)/T
// with an exact zero-order hold, in T = double or float. Reproduces
// tests/golden/o1_paper_discrete_step.csv (K = 1, T = 1 s, h = 1 ms).
#pragma once

#include "adrc/internal/constexpr_math.hpp"
#include "adrc/tuning.hpp"

namespace adrc::target_test {

inline constexpr AdrcDesign kPaperDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0},
                                         adrc::InputGain{1.0}};  // order, Tset, g, b0
inline constexpr double kPaperSamplePeriod_s = 0.001;

/// The controller: u(k) from r(k) and y(k); the observer sees the u it gave.
template <typename T>
struct PaperAdrc {
  T k_p, b0, h, l1, l2;
  T x1 = 0, x2 = 0, u_previous = 0;

  PaperAdrc(const AdrcGains& gains, const DiscreteObserver& observer, double b0_value)
      : k_p(static_cast<T>(gains.k_p)),
        b0(static_cast<T>(b0_value)),
        h(static_cast<T>(observer.sample_period_s)),
        l1(static_cast<T>(observer.observer_gains[0])),
        l2(static_cast<T>(observer.observer_gains[1])) {}

  T update(T r, T y) {
    const T predicted1 = x1 + h * x2 + b0 * h * u_previous;
    const T error = y - predicted1;
    x1 = predicted1 + l1 * error;
    x2 = x2 + l2 * error;
    u_previous = (k_p * (r - x1) - x2) / b0;
    return u_previous;
  }
};

/// y(k+1) = a y(k) + (1 - a) K u(k), a = exp(-h/T): exact for u held over h.
template <typename T>
struct FirstOrderPlant {
  T a, gain;
  T y = 0;
  FirstOrderPlant(double gain_value, double time_constant_s, double h)
      : a(static_cast<T>(internal::cexp(-h / time_constant_s))),
        gain(static_cast<T>(-internal::cexpm1(-h / time_constant_s) * gain_value)) {}
  void apply(T u) { y = a * y + gain * u; }
};

}  // namespace adrc::target_test
