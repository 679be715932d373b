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
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/discretization.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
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
    {AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 2000,
     Q15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}}, 6.0},
    {AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 15000,
     Q15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{4.0}}, 3.0},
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
  constexpr Plant(int order, double sample_period_s) {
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
  [[nodiscard]] constexpr T y() const { return x0_; }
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
// Coefficient sets computed at compile time (docs/controllers.md, "Design,
// then apply"): the firmware links no double arithmetic for them.

/// Which set: the scenario's; the scenario's design with half the settling
/// time (the other set of the apply() benchmark); the scenario at the fast
/// row's h.
enum class Variant { kScenario, kFaster, kFastRate };

template <typename Ctrl>
struct Design;

/// The delay-aware rows: capacity 16, d = 10 samples (10 ms) in the
/// scenario's loop. The plant has no dead time: the step's instructions do
/// not depend on it, and the loop still settles at r (the observer's
/// mismatch of d samples is a disturbance it removes).
inline constexpr std::size_t kDelayCapacity = 16;
inline constexpr int kDelaySamples = 10;

template <typename T, int N, std::size_t C>
struct Design<BasicAdrc<T, N, C>> {
  static constexpr auto of(const AdrcDesign& d, double h, double u_limit, const Q15Scaling&) {
    return BasicAdrc<T, N, C>::design(d, adrc::Seconds{h},
                                      OutputLimits<T>{static_cast<T>(-u_limit), static_cast<T>(u_limit)},
                                      DelayCompensation{C > 0 ? kDelaySamples : 0});
  }
};

template <typename T, int N>
struct Design<Pidf<T, N>> {
  static constexpr auto of(const AdrcDesign& d, double h, double u_limit, const Q15Scaling&) {
    PidfOptions<T> options;
    options.limits = OutputLimits<T>{static_cast<T>(-u_limit), static_cast<T>(u_limit)};
    return Pidf<T, N>::design(d, adrc::Seconds{h}, options);
  }
};

template <int N, Q15Precision P>
struct Design<Q15Adrc<N, P>> {
  static constexpr auto of(const AdrcDesign& d, double h, double u_limit, const Q15Scaling& scaling) {
    return Q15Adrc<N, P>::design(d, adrc::Seconds{h}, scaling, OutputLimits<double>{-u_limit, u_limit});
  }
};

template <int N, std::size_t C, Q15Precision P>
struct Design<Q15DelayAwareAdrc<N, C, P>> {
  static constexpr auto of(const AdrcDesign& d, double h, double u_limit, const Q15Scaling& scaling) {
    return Q15DelayAwareAdrc<N, C, P>::design(d, adrc::Seconds{h}, scaling, OutputLimits<double>{-u_limit, u_limit},
                                              DelayCompensation{kDelaySamples});
  }
};

template <int N>
struct Design<Q15Pidf<N>> {
  static constexpr auto of(const AdrcDesign& d, double h, double u_limit, const Q15Scaling& scaling) {
    return Q15Pidf<N>::design(d, adrc::Seconds{h}, scaling, OutputLimits<double>{-u_limit, u_limit});
  }
};

template <int N, Q15Precision P>
struct Design<Q15PidfExact<N, P>> {
  static constexpr auto of(const AdrcDesign& d, double h, double u_limit, const Q15Scaling& scaling) {
    return Q15PidfExact<N, P>::design(d, adrc::Seconds{h}, scaling, OutputLimits<double>{-u_limit, u_limit});
  }
};

/// The coefficient set of `Ctrl` (of order N) for a variant.
template <typename Ctrl, int N>
constexpr auto designed(Variant v) {
  const OrderScenario& s = kScenarios[N - 1];
  AdrcDesign d = s.design;
  if (v == Variant::kFaster) d.settling_time_s *= 0.5;
  const double h = v == Variant::kFastRate ? kFastSamplePeriod_s : kSamplePeriod_s;
  return Design<Ctrl>::of(d, h, s.u_limit, s.scaling);
}

/// The sets, evaluated at compile time (a set that fails its design does not
/// compile: every benchmark configuration is valid).
template <typename Ctrl, int N, Variant V>
inline constexpr auto kSet = designed<Ctrl, N>(V);

template <typename Ctrl, int N, Variant V>
constexpr bool valid_set() {
  static_assert(kSet<Ctrl, N, V>.status == Status::kOk, "a benchmark design is refused");
  return true;
}

/// The float controllers (ADRC, PIDF, exact PIDF of either order).
template <typename Ctrl>
[[nodiscard]] Status configure(Ctrl& c, Variant v = Variant::kScenario) {
  constexpr int N = Ctrl::kOrder;
  static_assert(valid_set<Ctrl, N, Variant::kScenario>() && valid_set<Ctrl, N, Variant::kFaster>());
  return c.configure(v == Variant::kFaster ? kSet<Ctrl, N, Variant::kFaster> : kSet<Ctrl, N, Variant::kScenario>);
}

/// The Q15 controllers (Ctrl::kOrder): the scenario's set, the faster one,
/// or the fast-rate row's (the order-2 ADRC of the extended precision).
template <typename Ctrl>
[[nodiscard]] Status configure_q15(Ctrl& c, Variant v = Variant::kScenario) {
  constexpr int N = Ctrl::kOrder;
  static_assert(valid_set<Ctrl, N, Variant::kScenario>() && valid_set<Ctrl, N, Variant::kFaster>());
  if constexpr (std::is_same_v<Ctrl, Q15Adrc<2, Q15Precision::kExtended>>) {
    static_assert(valid_set<Ctrl, N, Variant::kFastRate>());
    if (v == Variant::kFastRate) return c.configure(kSet<Ctrl, N, Variant::kFastRate>);
  }
  return c.configure(v == Variant::kFaster ? kSet<Ctrl, N, Variant::kFaster> : kSet<Ctrl, N, Variant::kScenario>);
}
template <int N, Q15Precision P>
[[nodiscard]] Status configure(Q15Adrc<N, P>& c, Variant v = Variant::kScenario) {
  return configure_q15(c, v);
}
template <int N, std::size_t C, Q15Precision P>
[[nodiscard]] Status configure(Q15DelayAwareAdrc<N, C, P>& c, Variant v = Variant::kScenario) {
  return configure_q15(c, v);
}
template <int N>
[[nodiscard]] Status configure(Q15Pidf<N>& c, Variant v = Variant::kScenario) {
  return configure_q15(c, v);
}
template <int N, Q15Precision P>
[[nodiscard]] Status configure(Q15PidfExact<N, P>& c, Variant v = Variant::kScenario) {
  return configure_q15(c, v);
}

// ---- Samples: what step() takes and returns ----------------------------------

/// The Q15 full scales in float (for the samples' conversions: no double at
/// run time). constexpr: float_scaling(scenario<N>().scaling) in a constant.
struct FloatScaling {
  float y_full_scale = 1.0F;
  float u_full_scale = 1.0F;
};
constexpr FloatScaling float_scaling(const Q15Scaling& s) {
  return {static_cast<float>(s.y_full_scale), static_cast<float>(s.u_full_scale)};
}

/// Float controllers take engineering units.
struct FloatSamples {
  using Sample = float;
  [[nodiscard]] static Sample from_value(float v, const FloatScaling&) { return v; }
  [[nodiscard]] static float to_value(Sample s, const FloatScaling&) { return s; }
};

/// Q15 controllers take raw Q15 of the full scales (y and r: Y, u: U),
/// rounded to nearest.
/// Double controllers too (the double rows run on cores with a double FPU;
/// the plant stays in float).
struct DoubleSamples {
  using Sample = double;
  [[nodiscard]] static Sample from_value(float v, const FloatScaling&) { return static_cast<double>(v); }
  [[nodiscard]] static float to_value(Sample s, const FloatScaling&) { return static_cast<float>(s); }
};

/// In float (the firmware links no double arithmetic): v / Y * 2^15
/// rounded half away from zero and saturated; raw / 2^15 * U.
struct Q15Samples {
  using Sample = std::int16_t;
  [[nodiscard]] static Sample from_value(float v, const FloatScaling& s) {
    const float x = v / s.y_full_scale * 32768.0F;
    if (!(x < 32767.0F)) return 32767;  // and NaN
    if (x <= -32768.0F) return -32768;
    return static_cast<Sample>(x < 0.0F ? x - 0.5F : x + 0.5F);
  }
  [[nodiscard]] static float to_value(Sample raw, const FloatScaling& s) {
    return static_cast<float>(raw) / 32768.0F * s.u_full_scale;
  }
};

}  // namespace adrc::bench
