// bench/scenario.hpp: the closed-loop scenario that every benchmark steps the
// controllers through (firmware on QEMU and Google Benchmark on the host), and
// the configuration a user ships: output limits on, rate limit off, input
// checks on (the float controllers always check for NaN and infinity).
//
// Scenario: the paper's experiments (docs/theory.md, section 7) at h = 1 ms,
// r = 1 from tick 0 on the nominal plant, order 1 for 2 s (2000 ticks),
// order 2 for 15 s (15000 ticks). The limits (3/4 of the command's full
// scale) are configured but not reached in this scenario.
#pragma once

#include <array>

#include "adrc/adrc.hpp"
#include "adrc/discretization.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"

namespace adrc::bench {

inline constexpr double kSamplePeriod_s = 1e-3;
inline constexpr double kReference = 1.0;

/// The fast-rate row: the order-2 scenario at h = 0.1 ms (a PWM-rate loop),
/// where the order-2 Q15 ADRC's design sets fraction_bits (docs/fixed-point.md).
inline constexpr double kFastSamplePeriod_s = 1e-4;

/// Design, duration, Q15 full scales and command limit of one order.
struct OrderScenario {
  AdrcDesign design;
  int ticks;
  Q15Scaling scaling;   ///< y: twice r; u: about twice the largest command of the loop
  double u_limit;       ///< |u| <= u_limit, 3/4 of the command's full scale
};

/// Order 1: Tset 1 s, g 10, b0 1; the largest command is 4.5 (PIDF, tick 0).
/// Order 2: Tset 5 s, g 10, b0 1; the largest command is 1.65 (PIDF).
inline constexpr std::array<OrderScenario, 2> kScenarios{{
    {AdrcDesign{1, 1.0, 10.0, 1.0}, 2000, Q15Scaling{2.0, 8.0}, 6.0},
    {AdrcDesign{2, 5.0, 10.0, 1.0}, 15000, Q15Scaling{2.0, 4.0}, 3.0},
}};

template <int Order>
constexpr const OrderScenario& scenario() {
  static_assert(Order == 1 || Order == 2, "order 1 or 2");
  return kScenarios[Order - 1];
}

/// The nominal plant K/(T s + 1) or K/(T^2 s^2 + 2 D T s + 1), K = T = D = 1,
/// exact ZOH for h, in T = float or double.
template <typename T>
class Plant {
 public:
  Plant(int order, double sample_period_s) {
    if (order == 1) {
      const FirstOrderFilter f = discretize_first_order(1.0, sample_period_s);
      a00_ = static_cast<T>(f.a);
      b0_ = static_cast<T>(f.b);
    } else {
      const SecondOrderFilter f = discretize_second_order(1.0, 1.0, sample_period_s);
      a00_ = static_cast<T>(f.ad[0][0]);
      a01_ = static_cast<T>(f.ad[0][1]);
      a10_ = static_cast<T>(f.ad[1][0]);
      a11_ = static_cast<T>(f.ad[1][1]);
      b0_ = static_cast<T>(f.bd[0]);
      b1_ = static_cast<T>(f.bd[1]);
    }
  }
  [[nodiscard]] T y() const { return x0_; }
  /// Holds u over one sample period.
  void advance(T u) {
    const T x0 = a00_ * x0_ + a01_ * x1_ + b0_ * u;
    x1_ = a10_ * x0_ + a11_ * x1_ + b1_ * u;
    x0_ = x0;
  }

 private:
  T a00_ = T(0), a01_ = T(0), a10_ = T(0), a11_ = T(0), b0_ = T(0), b1_ = T(0);
  T x0_ = T(0), x1_ = T(0);
};

// ---- Configuration as shipped: limits on, rate limit off ---------------------
// (at the scenario's h unless the fast-rate row gives its own)

// T is float or double (the double rows run on cores with a double FPU).
template <typename T, int N>
[[nodiscard]] Status configure(Adrc<T, N>& c, double sample_period_s = kSamplePeriod_s) {
  const OrderScenario& s = scenario<N>();
  const auto lim = static_cast<T>(s.u_limit);
  return c.configure(s.design, sample_period_s, OutputLimits<T>{-lim, lim});
}

template <typename T, int N>
[[nodiscard]] Status configure(Pidf<T, N>& c, double sample_period_s = kSamplePeriod_s) {
  const OrderScenario& s = scenario<N>();
  const auto lim = static_cast<T>(s.u_limit);
  PidfOptions<T> options;
  options.limits = OutputLimits<T>{-lim, lim};
  return c.configure(s.design, sample_period_s, options);
}

template <int N>
[[nodiscard]] Status configure(Q15Adrc<N>& c, double sample_period_s = kSamplePeriod_s) {
  const OrderScenario& s = scenario<N>();
  return c.configure(design_q15_adrc<N>(s.design, sample_period_s, s.scaling,
                                        OutputLimits<double>{-s.u_limit, s.u_limit}));
}

template <int N>
[[nodiscard]] Status configure(Q15Pidf<N>& c, double sample_period_s = kSamplePeriod_s) {
  const OrderScenario& s = scenario<N>();
  return c.configure(design_q15_pidf<N>(s.design, sample_period_s, s.scaling,
                                        OutputLimits<double>{-s.u_limit, s.u_limit}));
}

// ---- Samples: what step() takes and returns ----------------------------------

/// Float controllers take engineering units.
struct FloatSamples {
  using Sample = float;
  [[nodiscard]] static Sample from_value(float v, const Q15Scaling&) { return v; }
  [[nodiscard]] static float to_value(Sample s, const Q15Scaling&) { return s; }
};

/// Double controllers too (the plant stays in float).
struct DoubleSamples {
  using Sample = double;
  [[nodiscard]] static Sample from_value(float v, const Q15Scaling&) { return static_cast<double>(v); }
  [[nodiscard]] static float to_value(Sample s, const Q15Scaling&) { return static_cast<float>(s); }
};

/// Q15 controllers take raw Q15 of the full scales (y and r: Y, u: U),
/// rounded to nearest.
struct Q15Samples {
  using Sample = std::int16_t;
  [[nodiscard]] static Sample from_value(float v, const Q15Scaling& s) {
    return Q15::from_double(static_cast<double>(v) / s.y_full_scale).raw();
  }
  [[nodiscard]] static float to_value(Sample raw, const Q15Scaling& s) {
    return static_cast<float>(Q15::from_raw(raw).to_double() * s.u_full_scale);
  }
};

}  // namespace adrc::bench
