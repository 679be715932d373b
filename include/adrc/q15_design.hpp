// adrc/q15_design.hpp: turning a controller design plus full-scale ranges
// into the gains and formats of the Q15 controllers.
//
// Scaling: a Q15 signal is value / full scale. y and r share y_full_scale,
// u uses u_full_scale (engineering units). Inside a controller a signal is
// raw / 2^28 of its full scale (kSignalFracBits), a command raw /
// 2^(30 - command_exp) of U (the command format), each state a power-of-two
// scale of one of these, and every gain mantissa / 2^shift with 17 <= shift
// <= 32 (adrc/fixed_point.hpp). The design function chooses command_exp and
// the state scales so that every gain is in that format and every state's
// reachable range lies inside its word, and refuses a design where that is
// impossible, with the status that names the cause (docs/fixed-point.md).
// Design functions are constexpr (firmware can keep the result in flash) and
// compute in double.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "adrc/anti_windup.hpp"
#include "adrc/discretization.hpp"
#include "adrc/fixed_point.hpp"
#include "adrc/limits.hpp"
#include "adrc/pidf.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"
#include "adrc/units.hpp"

namespace adrc {

/// Full-scale ranges: Q15 value 1.0 means this many engineering units.
/// Built from named quantities, `Q15Scaling{YFullScale{2.0}, UFullScale{12.0}}`,
/// so that Y and U cannot be swapped (brace-initialisation from bare doubles
/// does not compile); the fields stay plain doubles for the code that reads them.
struct Q15Scaling {
  /// Both full scales 1.
  constexpr Q15Scaling() = default;
  /// Y, the full scale of y and r, and U, that of u (engineering units, > 0).
  constexpr Q15Scaling(YFullScale y, UFullScale u) : y_full_scale(y.value()), u_full_scale(u.value()) {}

  double y_full_scale = 1.0;  ///< measurement and reference, units of y, > 0
  double u_full_scale = 1.0;  ///< command, units of u, > 0
};

[[nodiscard]] constexpr Status validate(const Q15Scaling& s) {
  using internal::is_finite;
  if (!is_finite(s.y_full_scale) || s.y_full_scale <= 0.0) return Status::kInvalidScale;
  if (!is_finite(s.u_full_scale) || s.u_full_scale <= 0.0) return Status::kInvalidScale;
  return Status::kOk;
}

/// Command limits of a Q15 controller, in Q15 of U: the bounds (whole Q15
/// values, so the command never rounds past them) and the largest change of
/// the Q15 command per tick in LSB (0: no rate limit). The applied command
/// moves by at most max_step LSB from one tick to the next: a rate of
/// R units/s at sample period h is max_step = floor(R h / U 2^15), so the
/// output never exceeds R (docs/fixed-point.md, "Limits").
struct alignas(4) Q15Limits {
  std::int16_t u_min = INT16_MIN;  ///< lowest command, Q15 raw of U
  std::int16_t u_max = INT16_MAX;  ///< highest command, Q15 raw of U, > u_min
  std::uint16_t max_step = 0;      ///< largest |change| of the command per tick, Q15 LSB; 0: none

  friend constexpr bool operator==(const Q15Limits& a, const Q15Limits& b) {
    return a.u_min == b.u_min && a.u_max == b.u_max && a.max_step == b.max_step;
  }
  friend constexpr bool operator!=(const Q15Limits& a, const Q15Limits& b) { return !(a == b); }
};

/// The command format's headroom: a command is raw / 2^(30 - command_exp)
/// of U, so that a state of the command format (the ADRC's disturbance
/// estimate, the PIDF's integrator) holds +-2^command_exp full scales.
/// The standard precision keeps at least two raw units per LSB of the Q15
/// command (command_exp <= 14); the extended one, whose values carry 16
/// fraction bits more, goes to one (15), where the Q15 command is the raw
/// word itself.
inline constexpr int kMinCommandExp = 2;
inline constexpr int kMaxCommandExp = 14;
inline constexpr int kMaxWideCommandExp = 15;

namespace internal {

// The helpers of the Q15 designs are templates of the real type R (double
// for the design functions; float for a set a target without a double FPU
// designs itself: the relay tuner's Q15 hand-over).

/// Smallest e >= 0 with 2^e >= x (0 for x <= 1).
template <typename R>
constexpr int ceil_log2(R x) {
  int e = 0;
  while (pow2<R>(e) < x && e < 62) ++e;
  return e;
}
/// Largest e with 2^e <= x, for x > 0 (x below 2^-62: -63).
template <typename R>
constexpr int floor_log2(R x) {
  int e = 0;
  while (e < 62 && pow2<R>(e + 1) <= x) ++e;
  while (e > -63 && pow2<R>(e) > x) --e;
  return e;
}

/// A gain the controllers multiply with, value c scaled down by 2^post
/// (the slot's shift after the product): |c| / 2^post in [2^-18, 2^-2), or
/// zero. Otherwise `status` becomes kQ15CoefficientOverflow (too large) or
/// kQ15CoefficientUnderflow (too small), unless it is already an error.
template <typename R>
constexpr Coefficient gain(R c, int post, Status& status) {
  if (c == R(0)) return Coefficient{};
  const R v = c / pow2<R>(post);
  const Coefficient k = make_coefficient(v);
  if (status != Status::kOk) return k;
  if (!is_finite(v) || cabs(v) >= R(0.25) || k.shift < kGainMinShift) status = Status::kQ15CoefficientOverflow;
  else if (k.shift > kGainMaxShift || k.mantissa == 0) status = Status::kQ15CoefficientUnderflow;
  return k;
}

/// A gain whose value below the format's smallest (2^-18 after the
/// post-shift) is negligible: rounded to zero there instead of refused.
constexpr Coefficient gain_or_zero(double c, int post, Status& status) {
  if (cabs(c) / pow2(post) < pow2(-(kGainMaxShift - 14))) return Coefficient{};
  return gain(c, post, status);
}

/// A value a WideCoefficient holds to 31 significant bits: finite, below
/// 2^31 and not below 2^-31 (or 0).
constexpr bool wide_resolved(double c) {
  return c == 0.0 || (is_finite(c) && cabs(c) < 2147483647.0 && cabs(c) >= pow2(-31));
}

/// log2 of the largest c / 2^post a gain slot can hold: c / 2^post < 2^-2.
template <typename R>
constexpr bool gain_fits(R c, int post) {
  return cabs(c) / pow2<R>(post) < R(0.25);
}
/// A gain that is not below the format's smallest (2^-18 after the post-shift), or 0.
constexpr bool gain_resolved(double c, int post) {
  return c == 0.0 || cabs(c) / pow2(post) >= pow2(-(kGainMaxShift - 14));
}

/// Limits in engineering units to Q15Limits (bounds rounded to nearest Q15,
/// the rate's step per tick floored to whole LSB). A finite limit outside
/// full scale, or a rate below one LSB per tick, cannot be represented.
template <typename R>
constexpr Status make_q15_limits(const OutputLimits<R>& lim, R u_fs, R h, Q15Limits& out) {
  Status status = validate(lim);
  if (status != Status::kOk) return status;
  const R lo = lim.u_min / u_fs, hi = lim.u_max / u_fs;
  // A finite limit whose ratio to U overflows is far outside full scale, not "no limit".
  if ((is_finite(lim.u_min) && !is_finite(lo)) || (is_finite(lim.u_max) && !is_finite(hi))) {
    return Status::kLimitBeyondFullScale;
  }
  if ((is_finite(lo) && lo < R(-1)) || (is_finite(hi) && hi > R(1))) return Status::kLimitBeyondFullScale;
  const std::int64_t lo_q15 = is_finite(lo) ? round_saturate(lo, 15, INT16_MIN, INT16_MAX) : INT16_MIN;
  const std::int64_t hi_q15 = is_finite(hi) ? round_saturate(hi, 15, INT16_MIN, INT16_MAX) : INT16_MAX;
  if (lo_q15 >= hi_q15) return Status::kInvalidLimits;
  Q15Limits l;
  l.u_min = static_cast<std::int16_t>(lo_q15);
  l.u_max = static_cast<std::int16_t>(hi_q15);
  const R step_lsb = lim.rate_per_s * h / u_fs * R(32768);
  if (is_finite(step_lsb)) {
    if (step_lsb < R(1)) return Status::kRateLimitTooSmall;
    // Floored: the command never moves by more than the rate allows. A step
    // of two full scales or more never binds.
    l.max_step = step_lsb >= R(65535) ? std::uint16_t{0}
                                      : static_cast<std::uint16_t>(static_cast<std::int32_t>(step_lsb));
  }
  out = l;
  return Status::kOk;
}

}  // namespace internal

/// Output limits for a Q15 controller's set_limits(), designed in double
/// (start-up code, or constexpr at compile time): u_min, u_max in engineering
/// units of u (rounded to nearest Q15 of U), the rate in units of u per
/// second, as whole LSB per tick of sample_period (floored). Refuses what the
/// design functions refuse for their limits argument (with the same status):
/// invalid scaling or sample period, invalid limits, a finite limit beyond
/// full scale (kLimitBeyondFullScale), a rate below one LSB per tick
/// (kRateLimitTooSmall). A Q15 controller's set_limits() also takes
/// Q15Limits made directly from Q15 values (no double arithmetic at all).
[[nodiscard]] constexpr Designed<Q15Limits> design_q15_limits(const OutputLimits<double>& limits,
                                                              const Q15Scaling& scaling, Seconds sample_period) {
  const double sample_period_s = sample_period.value();
  Designed<Q15Limits> out;
  Status st = validate(scaling);
  if (st == Status::kOk && !(internal::is_finite(sample_period_s) && sample_period_s > 0.0)) {
    st = Status::kInvalidSamplePeriod;
  }
  if (st == Status::kOk) st = internal::make_q15_limits(limits, scaling.u_full_scale, sample_period_s, out.coefficients);
  out.status = st;
  return out;
}

/// The Q15 floor: below wo h = 1e-3 the 16-bit gains and the Q15 interfaces
/// no longer keep a Q15 loop within 2 LSB of y of the double one (measured
/// by the accuracy map, docs/fixed-point.md). Every Q15 design function
/// refuses such designs with kQ15SampleRateTooHigh. Raw PIDF gains, which
/// carry no wo, are held to h / Tf >= 2e-3, the same floor (an ADRC's
/// equivalent PIDF has wo Tf between 0.43 and 0.58).
inline constexpr double kQ15MinObserverStep = 1e-3;
inline constexpr double kQ15MinFilterStep = 2e-3;

/// What the Q15 design functions return (the same as the float ones').
template <typename Coefficients>
using Q15Design = Designed<Coefficients>;

/// Which arithmetic a coefficient set needs. kStandard: every value one
/// 32-bit word, every gain below 2^-2 in its format. kExtended: 64-bit
/// values (16 fraction bits and 16 integer bits more: the ADRC's states and
/// sums, the PIDF's command sum) and gains up to 2^13. A design function
/// takes the standard precision where its formats hold the design and marks
/// the others: high sample rates, where one unit of a state would stand for
/// more than an LSB of u, and designs whose gains the word cannot hold (a
/// derivative kick of thousands of full scales of U), docs/fixed-point.md.
/// A controller of kStandard refuses an extended set
/// (kQ15NeedsExtendedPrecision); one of kExtended takes every set.
enum class Q15Precision : std::uint8_t { kStandard, kExtended };

/// Calls f with std::integral_constant<Q15Precision, p> (p as a
/// compile-time value), for code that picks a controller type from a set's
/// precision at run time (host tools, tests):
///   with_q15_precision(set.coefficients.precision, [&](auto p) {
///     adrc::Q15Adrc<2, p.value> c;  ...  });
/// An out-of-range value is taken as kExtended (whose check() then refuses it).
template <typename F>
constexpr decltype(auto) with_q15_precision(Q15Precision p, F&& f) {
  if (p == Q15Precision::kStandard) return f(std::integral_constant<Q15Precision, Q15Precision::kStandard>{});
  return f(std::integral_constant<Q15Precision, Q15Precision::kExtended>{});
}

// ---- ADRC ---------------------------------------------------------------

/// The gains of a Q15 ADRC (docs/fixed-point.md has the equations and the
/// shifts after the products). States: x1 = y/Y (signal format), x2 =
/// y'/(Y sigma) (order 2, signal format scaled by sigma = 2^sigma_exp), w =
/// -f/(b0 U) (the disturbance in units of the command, command format).
template <int Order>
struct Q15AdrcCoefficients;

/// The largest dead-time compensation of a Q15 ADRC set, in samples (one
/// byte of the set; a longer dead time is compensated at a longer sample
/// period, which the dead-time rule asks for anyway: docs/tuning.md).
inline constexpr int kMaxQ15DelaySamples = 255;

/// Order 1.
template <>
struct alignas(4) Q15AdrcCoefficients<1> {
  Coefficient c1{};  ///< b0 h U/Y 2^(command_exp - 2): the model's input gain
  Coefficient l1{};  ///< L1 / 4: the observer gain of x1 (product << 2)
  Coefficient lw{};  ///< L2 Y/(b0 U) 2^(2 - command_exp): the observer gain of w
  Coefficient kr{};  ///< KP Y/(b0 U) 2^(2 - command_exp): the control law's gain
  std::uint8_t command_exp = kMinCommandExp;  ///< the command format: raw / 2^(30 - command_exp) of U
  Q15Precision precision = Q15Precision::kStandard;  ///< the arithmetic the set needs
  std::uint8_t delay_samples = 0;  ///< d: the observer is driven by the command of d ticks ago (0: the plain ADRC)
  Q15Limits limits{};
};

/// Order 2.
template <>
struct alignas(4) Q15AdrcCoefficients<2> {
  Coefficient a12{};  ///< h sigma: the model's y' into y
  Coefficient c2{};   ///< b0 h U/(Y sigma) 2^(command_exp - 2): the model's input gain into y'
  Coefficient l1{};   ///< L1 / 4 (product << 2)
  Coefficient l2{};   ///< L2 / sigma: the observer gain of x2
  Coefficient lw{};   ///< L3 Y/(b0 U) 2^(2 - command_exp)
  Coefficient kr{};   ///< KP Y/(b0 U) 2^(2 - command_exp)
  Coefficient kv{};   ///< KD sigma Y/(b0 U) 2^(2 - command_exp)
  std::uint8_t command_exp = kMinCommandExp;
  std::uint8_t sigma_exp = 0;  ///< x2 = y'/(Y 2^sigma_exp)
  Q15Precision precision = Q15Precision::kStandard;
  std::uint8_t delay_samples = 0;  ///< d (Q15DelayAwareAdrc), at most kMaxQ15DelaySamples
  Q15Limits limits{};
};
static_assert(sizeof(Q15AdrcCoefficients<1>) == 28 && sizeof(Q15AdrcCoefficients<2>) == 40,
              "delay_samples lies in what was padding: the sets keep their size");

/// The precision a coefficient set needs.
template <typename Coefficients>
[[nodiscard]] constexpr Q15Precision precision_of(const Coefficients& c) {
  return c.precision;
}

namespace internal {

/// The largest disturbance estimate (|w| in full scales of U) the observer
/// can reach from inputs within full scale (|y| <= Y, |u_applied - u_ff| <=
/// 2 U): the discrete observer's gain from y to w in the l1 sense (the sum of
/// |w| over its impulse response, the exact bound over all input sequences)
/// is at most 0.815 wo Y/(b0 U) for order 1 and 0.684 wo^2 Y/(b0 U) for
/// order 2 over 0 < wo h <= 10 (tests/core/q15_headroom_test.cpp sums it on
/// a grid), and from the command it is 1 (a positive impulse response of
/// DC gain 1): 0.82 (0.69) wo^N Y/(|b0| U) + 2, with a margin.
template <typename R>
constexpr R adrc_disturbance_bound(int order, R wo, R yu_over_b0) {
  const R from_y = (order == 1 ? R(0.82) * wo : R(0.69) * wo * wo) * cabs(yu_over_b0);
  return (from_y + R(2)) * R(1.0001);
}

/// kOk or a status of the Q15 formats (a gain or a state they cannot hold):
/// where the floor is crossed too, the floor's status replaces it.
constexpr bool q15_format_status(Status s) {
  return s == Status::kOk || s == Status::kQ15CoefficientUnderflow || s == Status::kQ15CoefficientOverflow ||
         s == Status::kQ15StateOverflow;
}

/// The smallest command_exp for which `need` (a value in full scales of U
/// that must fit 2^command_exp) fits, at least kMinCommandExp.
template <typename R>
constexpr int command_exp_for(R need) {
  const int e = ceil_log2(need);
  return e < kMinCommandExp ? kMinCommandExp : e;
}

/// The command_exp at which a gain g 2^(2 - E) (a gain from the signal
/// format into the command format) is below 2^-2: E > 4 + log2 |g|.
template <typename R>
constexpr int command_exp_above(R g) {
  if (g == R(0)) return kMinCommandExp;
  return floor_log2(cabs(g)) + 5;
}

}  // namespace internal

namespace internal {

/// A gain of the extended precision (Q15Wide): c 2^post, any shift with
/// 2 <= shift - post <= 62 (below 2^13 after the post-shift), or 0.
template <typename R>
constexpr Coefficient wide_gain(R c, int post, Status& status) {
  if (c == R(0)) return Coefficient{};
  const R v = c / pow2<R>(post);
  const Coefficient k = make_coefficient(v);
  if (status != Status::kOk) return k;
  // The rounded coefficient decides: a gain just below 2^13 rounds to it.
  if (!is_finite(v) || cabs(c) >= pow2<R>(13) || k.shift - post < kWideGainMinShift) {
    status = Status::kQ15CoefficientOverflow;
  } else if (k.mantissa == 0 || k.shift - post > kWideGainMaxShift) {
    status = Status::kQ15CoefficientUnderflow;
  }
  return k;
}
/// The gain of a precision: in the standard format (internal::gain) or the extended one.
template <typename R>
constexpr Coefficient gain_for(Q15Precision p, R c, int post, Status& status) {
  return p == Q15Precision::kExtended ? wide_gain(c, post, status) : gain(c, post, status);
}

/// What a Q15 ADRC set is made from, in the arithmetic R of its design:
/// b0, h, the scales' ratio Y/U, wo, the law's gains KP and KD (adrc_gains)
/// and the discrete observer's gains L (discrete_observer, formulas of
/// docs/theory.md section 4).
template <typename R>
struct Q15AdrcSetInputs {
  R b0 = R(1);
  R h = R(0);
  R yu = R(1);  ///< Y / U
  R wo = R(0);
  R kp = R(0);
  R kd = R(0);
  std::array<R, 3> l{};
};

/// The inputs of a design, in double.
constexpr Q15AdrcSetInputs<double> adrc_set_inputs(const AdrcDesign& design, double h, const Q15Scaling& scaling) {
  const AdrcGains g = adrc_gains(design);
  const DiscreteObserver obs = discrete_observer(design, h);
  Q15AdrcSetInputs<double> in;
  in.b0 = design.b0;
  in.h = h;
  in.yu = scaling.y_full_scale / scaling.u_full_scale;
  in.wo = g.wo_rad_s;
  in.kp = g.k_p;
  in.kd = g.k_d;
  for (std::size_t i = 0; i < 3; ++i) in.l[i] = obs.observer_gains[i];
  return in;
}

/// The Q15 ADRC's set in one precision (the limits aside). The standard
/// precision fits every gain below 2^-2 in its format: the command format
/// (command_exp) holds w's reachable range and keeps the gains into it
/// below 2^-2, sigma holds x2's range and keeps l2 and c2 below 2^-2. The
/// extended one holds the ranges alone (its gains may reach 2^13) and 16
/// fraction bits more. kOk, or the status of what the precision cannot hold.
template <int Order, typename R>
constexpr Status adrc_set(const Q15AdrcSetInputs<R>& in, Q15Precision precision, Q15AdrcCoefficients<Order>& c) {
  Status st = Status::kOk;
  const bool wide = precision == Q15Precision::kExtended;
  const R b0 = in.b0, h = in.h, yu = in.yu, wo = in.wo;
  const R w_bound = adrc_disturbance_bound(Order, wo, yu / b0);
  const auto exp_for_gains = [&](R a, R b, R d) {
    return wide ? kMinCommandExp : cmax(cmax(command_exp_above(a), command_exp_above(b)), command_exp_above(d));
  };
  c.precision = precision;
  const int max_exp = wide ? kMaxWideCommandExp : kMaxCommandExp;
  if constexpr (Order == 1) {
    const R lw = in.l[1] * yu / b0, kr = in.kp * yu / b0, c1 = b0 * h / yu;
    int e = command_exp_for(w_bound);
    const int e_gains = exp_for_gains(lw, kr, R(0));
    e = e_gains > e ? e_gains : e;
    if (e > max_exp) return Status::kQ15StateOverflow;
    c.command_exp = static_cast<std::uint8_t>(e);
    const R up = pow2<R>(e - 2), down = pow2<R>(2 - e);
    c.c1 = gain_for(precision, c1 * up, 0, st);
    c.l1 = gain_for(precision, in.l[0], 2, st);
    c.lw = gain_for(precision, lw * down, 0, st);
    c.kr = gain_for(precision, kr * down, 0, st);
  } else {
    const R lw = in.l[2] * yu / b0, kr = in.kp * yu / b0;
    const R l2 = in.l[1];
    // x2 = y'/(Y sigma): sigma from x2's range (y' of a rail-to-rail step,
    // 1.6 wo Y, within the four full scales of a state) and, in the standard
    // format, from l2 = L2 / sigma below 2^-2 (its product then needs no
    // shift after it) and c2 below 2^-2.
    int sigma_exp = ceil_log2(wide ? R(0.4) * wo : cmax(R(0.4) * wo, R(4) * l2 * R(1.0000001)));
    int e = 0;
    for (;; ++sigma_exp) {
      const R kv = in.kd * pow2<R>(sigma_exp) * yu / b0;
      e = command_exp_for(w_bound);
      const int e_gains = exp_for_gains(lw, kr, kv);
      e = e_gains > e ? e_gains : e;
      const R c2 = b0 * h / (yu * pow2<R>(sigma_exp)) * pow2<R>(e - 2);
      if (wide || gain_fits(c2, 0) || sigma_exp > 62 || e > max_exp) break;
    }
    if (e > max_exp) return Status::kQ15StateOverflow;
    if (sigma_exp > 62) return Status::kQ15StateOverflow;
    const R sigma = pow2<R>(sigma_exp);
    c.command_exp = static_cast<std::uint8_t>(e);
    c.sigma_exp = static_cast<std::uint8_t>(sigma_exp);
    const R up = pow2<R>(e - 2), down = pow2<R>(2 - e);
    const R c2 = b0 * h / (yu * sigma);
    c.a12 = gain_for(precision, h * sigma, 0, st);
    c.c2 = gain_for(precision, c2 * up, 0, st);
    c.l1 = gain_for(precision, in.l[0], 2, st);
    c.l2 = gain_for(precision, l2 / sigma, 0, st);
    c.lw = gain_for(precision, lw * down, 0, st);
    c.kr = gain_for(precision, kr * down, 0, st);
    c.kv = gain_for(precision, in.kd * sigma * yu / b0 * down, 0, st);
    // One unit of x2 stands for 1 / (c2 2^(e - 2)) units of the command in
    // the disturbance estimate; at 2^-13 of an LSB of U per unit (c2 below
    // 2^-14) the 32-bit x2 rounds away increments that move u by more than
    // an LSB: x1 and x2 then need the extended precision's fraction bits.
    if (!wide && st == Status::kOk && cabs(c2) < pow2<R>(-14)) st = Status::kQ15NeedsExtendedPrecision;
  }
  return st;
}

/// The Q15 ADRC set of validated inputs and limits: the standard precision
/// where its formats hold the design, else the extended one; the Q15 floor
/// (wo h below kQ15MinObserverStep) named over a format's status. d is
/// recorded (it changes no gain or format).
template <int Order, typename R>
constexpr Status q15_adrc_set_of(const Q15AdrcSetInputs<R>& in, const Q15Limits& limits, int delay_samples,
                                 Q15AdrcCoefficients<Order>& out) {
  Status st = adrc_set<Order>(in, Q15Precision::kStandard, out);
  if (st != Status::kOk) {
    Q15AdrcCoefficients<Order> wide{};
    const Status wide_status = adrc_set<Order>(in, Q15Precision::kExtended, wide);
    if (wide_status == Status::kOk || st == Status::kQ15NeedsExtendedPrecision) {
      out = wide;
      st = wide_status;
    }
  }
  out.limits = limits;
  out.delay_samples = static_cast<std::uint8_t>(delay_samples);
  // The floor first: below it the formats fail for that reason (a gain
  // underflows), and the status says so.
  if (q15_format_status(st) && in.wo * in.h < R(kQ15MinObserverStep)) st = Status::kQ15SampleRateTooHigh;
  return st;
}

}  // namespace internal

/// Designs a Q15 ADRC of the given order for sample period h and the scaling.
/// Rejects what validate(design, h) rejects, invalid scales or limits, and
/// gains or state ranges the formats cannot hold (docs/fixed-point.md). The
/// set is of the standard precision where its formats hold the design, else
/// of the extended one (coefficients.precision says which). A delay
/// compensation d (Q15DelayAwareAdrc) outside 0 .. kMaxQ15DelaySamples is
/// refused with kInvalidDelayCompensation; d changes no gain or format (the
/// observer is the same linear system, fed the command of d ticks ago, and
/// its state bounds hold for every input sequence within range).
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15AdrcCoefficients<Order>> design_q15_adrc(
    const AdrcDesign& design, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}, DelayCompensation delay = {}) {
  static_assert(Order == 1 || Order == 2, "ADRC order must be 1 or 2");
  const double h = sample_period.value();
  Q15Design<Q15AdrcCoefficients<Order>> out;
  Status st = validate_for_order(design, sample_period, Order);
  if (st == Status::kOk && (delay.samples < 0 || delay.samples > kMaxQ15DelaySamples)) {
    st = Status::kInvalidDelayCompensation;
  }
  if (st == Status::kOk) st = validate(scaling);
  Q15Limits q15_limits{};
  if (st == Status::kOk) st = internal::make_q15_limits(limits, scaling.u_full_scale, h, q15_limits);
  if (st != Status::kOk) { out.status = st; return out; }
  st = internal::q15_adrc_set_of<Order>(internal::adrc_set_inputs(design, h, scaling), q15_limits, delay.samples,
                                        out.coefficients);
  out.status = st;
  return out;
}

// ---- PIDF ---------------------------------------------------------------

/// The gains of a Q15 PIDF. States: yf = yf/Y (signal format), v =
/// yf'/(Y sigma) (order 2), the integrator in the command format, held as
/// I + ki h/2 e (the trapezoid's half step, so that no e(k-1) is stored).
template <int Order>
struct Q15PidfCoefficients;

template <>
struct alignas(4) Q15PidfCoefficients<1> {
  Coefficient fb{};     ///< (1 - exp(-h/Tf)) / 4: the filter's gain (product << 2)
  Coefficient ki_h{};   ///< ki h Y/(2U) 2^(2 - command_exp + error_shift): the trapezoid's half step, of e >> error_shift
  Coefficient kpb{};    ///< kp b Y/U 2^(2 - command_exp)
  Coefficient kp{};     ///< kp Y/U 2^(2 - command_exp)
  Coefficient track{};  ///< kTracking: h / Tt / 4 (product << 2); zero otherwise
  std::uint8_t command_exp = kMinCommandExp;
  std::uint8_t error_shift = 0;  ///< the integrator's input is e >> error_shift (0 .. 13: small ki h)
  AntiWindup anti_windup = AntiWindup::kTracking;
  Q15Precision precision = Q15Precision::kStandard;  ///< always kStandard: order 1 has no derivative kick
  Q15Limits limits{};
};

template <>
struct alignas(4) Q15PidfCoefficients<2> {
  Coefficient fb{};      ///< Bd[0] / (Ad[0][1] sigma) / 4 (product << 2): the measurement's direct share, through a01
  Coefficient a01{};     ///< Ad[0][1] sigma / 4 (product << 2)
  Coefficient a11m1{};   ///< (Ad[1][1] - 1) / 8 (product << 3)
  Coefficient b1{};      ///< Bd[1] / sigma / 2 (product << 1)
  Coefficient ki_h{};    ///< ki h Y/(2U) 2^(2 - command_exp + error_shift), of e >> error_shift
  Coefficient kpb{};     ///< kp b Y/U 2^(2 - command_exp)
  Coefficient kp{};      ///< kp Y/U 2^(2 - command_exp)
  Coefficient kv{};      ///< kd sigma Y/U 2^(2 - command_exp)
  Coefficient track{};   ///< kTracking: h / Tt / 4 (product << 2)
  // apply()'s conversions (31-bit mantissas, not on the step path; all 0: none):
  WideCoefficient lag{};     ///< R sigma, R = (Ad[1][1] - 1) / Bd[1]: the filter's ramp lag, yf = y + R yf'
  WideCoefficient slope{};   ///< K sigma, K = Ad[0][1] - Bd[0] R: yf' = s h / K on a ramp of s per tick
  WideCoefficient inv_slope{};  ///< 1 / (K sigma)
  std::uint8_t command_exp = kMinCommandExp;
  std::uint8_t sigma_exp = 0;  ///< v = yf'/(Y 2^sigma_exp)
  std::uint8_t error_shift = 0;  ///< the integrator's input is e >> error_shift
  AntiWindup anti_windup = AntiWindup::kTracking;
  Q15Precision precision = Q15Precision::kStandard;  ///< kExtended: the command sum in 64 bits
  Q15Limits limits{};
};

namespace internal {

/// The order-2 Q15 PIDF's filter keeps its yf line below 2^31: a01' (1 + 0.75 fb') < 1.5, with
/// a01' = a01 4 and fb' = fb 4 (both below 1 in format), in integers:
/// a = a01' 2^30, f = fb' 2^30, a (2^30 + 0.75 f) < 1.5 2^60.
constexpr bool filter_sum_fits(Coefficient a01, Coefficient fb) {
  if (!coefficient_in_format(a01) || !coefficient_in_format(fb)) return false;
  const std::int64_t a = static_cast<std::int64_t>(a01.mantissa < 0 ? -a01.mantissa : a01.mantissa) << (32 - a01.shift);
  const std::int64_t f = static_cast<std::int64_t>(fb.mantissa < 0 ? -fb.mantissa : fb.mantissa) << (32 - fb.shift);
  return a * ((std::int64_t{1} << 30) + ((3 * f) >> 2)) < (std::int64_t{3} << 59);
}

/// The Q15 PIDF's set in one precision (limits, anti-windup mode and
/// tracking gain aside). The standard precision fits every gain below 2^-2
/// in its format (with the slots' post-shifts): the command format keeps
/// the proportional and derivative gains below 2^-2, sigma holds v's range
/// and keeps b1 below 2^-1, and the filter's yf line holds its bound. The
/// extended one forms the filter and the command sum in 64 bits (gains up to
/// 2^13): the command format holds the integrator alone. kOk, or the status
/// of what the precision cannot hold.
template <int Order>
constexpr Status pidf_set(const PidfGains& gains, double h, const Q15Scaling& scaling, double track,
                          Q15Precision precision, Q15PidfCoefficients<Order>& c) {
  Status st = Status::kOk;
  const bool wide = precision == Q15Precision::kExtended;
  c.precision = precision;
  const double yu = scaling.y_full_scale / scaling.u_full_scale;
  const double kp = gains.kp * yu, kpb = gains.kp * gains.b * yu, ki_h = gains.ki * h / 2.0 * yu;
  double sigma = 1.0;
  SecondOrderFilter f{};
  if constexpr (Order == 2) {
    f = discretize_second_order(gains.tf_s, gains.d, h);
    // v = yf'/(Y sigma): yf' of a rail-to-rail step peaks below 2/Tf, within
    // the four full scales of a state; and (standard) b1 = Bd[1]/sigma below
    // 2^-1 (its product << 1).
    const int sigma_exp = ceil_log2(wide ? 0.5 / gains.tf_s : cmax(0.5 / gains.tf_s, 2.0 * f.bd[1] * 1.0000001));
    if (sigma_exp > 62) return Status::kQ15StateOverflow;
    c.sigma_exp = static_cast<std::uint8_t>(sigma_exp);
    sigma = pow2(sigma_exp);
  }
  const double kv = gains.kd * sigma * yu;
  // The command format. Standard: every gain into it below 2^-2. Extended:
  // the integrator's range, the steady-state command less the proportional
  // terms' share, kp (b + 1.25) + kp |b - 1| + 1 full scales.
  int e = 0;
  if (!wide) {
    e = command_exp_above(kp);
    e = command_exp_above(kpb) > e ? command_exp_above(kpb) : e;
    e = command_exp_above(kv) > e ? command_exp_above(kv) : e;
  } else {
    const double kp_mag = cabs(gains.kp);
    e = ceil_log2((kp_mag * (gains.b + 1.25) + kp_mag * cabs(gains.b - 1.0) + 1.0) * yu);
  }
  e = e < kMinCommandExp ? kMinCommandExp : e;
  if (e > kMaxCommandExp) return Status::kQ15StateOverflow;
  c.command_exp = static_cast<std::uint8_t>(e);
  const double down = pow2(2 - e);
  // The integrator's gain with 15 significant bits: where ki h is tiny, the
  // error enters it shifted right (its bits below 2^-20 of Y are of no use
  // to the integrator: the floor's bias of half of that is removed by the
  // integral action itself), and the gain is that much larger.
  int error_shift = 0;
  while (ki_h != 0.0 && error_shift < 13 && !gain_resolved(ki_h * down * pow2(error_shift + 1), 0)) ++error_shift;
  if (ki_h != 0.0 && !gain_resolved(ki_h * down * pow2(error_shift), 0) && error_shift < 13) ++error_shift;
  c.error_shift = static_cast<std::uint8_t>(error_shift);
  c.ki_h = gain(ki_h * down * pow2(error_shift), 0, st);
  c.track = gain(track, 2, st);
  c.kpb = gain_for(precision, kpb * down, 0, st);
  c.kp = gain_for(precision, kp * down, 0, st);
  if constexpr (Order == 1) {
    c.fb = gain_for(precision, discretize_first_order(gains.tf_s, h).b, 2, st);
  } else {
    c.fb = gain_for(precision, f.bd[0] / (f.ad[0][1] * sigma), 2, st);
    c.a01 = gain_for(precision, f.ad[0][1] * sigma, 2, st);
    c.a11m1 = gain_for(precision, f.ad[1][1] - 1.0, 3, st);
    c.b1 = gain_for(precision, f.bd[1] / sigma, 1, st);
    c.kv = gain_for(precision, kv * down, 0, st);
    // apply()'s ramp conversions, where they hold them (31 significant
    // bits, |value| < 2^31); otherwise none (apply() then rescales v by the
    // change of sigma alone).
    const double lag = (f.ad[1][1] - 1.0) / f.bd[1] * sigma;
    const double slope = (f.ad[0][1] - f.bd[0] * lag / sigma) * sigma;
    if (slope > 0.0 && wide_resolved(lag) && wide_resolved(slope) && wide_resolved(1.0 / slope)) {
      c.lag = make_wide_coefficient(lag);
      c.slope = make_wide_coefficient(slope);
      c.inv_slope = make_wide_coefficient(1.0 / slope);
    }
    if (!wide && st == Status::kOk && !filter_sum_fits(c.a01, c.fb)) st = Status::kQ15StateOverflow;
  }
  return st;
}

/// design_q15_pidf() with `default_tt` as the tracking time where
/// tracking_time_s is 0: the standard precision where its formats hold the
/// design, else the extended one.
template <int Order>
constexpr Q15Design<Q15PidfCoefficients<Order>> design_q15_pidf_with(const PidfGains& gains, double h,
                                                                     const Q15Scaling& scaling,
                                                                     const OutputLimits<double>& limits,
                                                                     AntiWindup anti_windup, double tracking_time_s,
                                                                     double default_tt) {
  static_assert(Order == 1 || Order == 2, "PIDF order must be 1 or 2");
  Q15Design<Q15PidfCoefficients<Order>> out;
  Status st = validate(gains, Order);
  if (st == Status::kOk && (!is_finite(h) || h <= 0.0)) st = Status::kInvalidSamplePeriod;
  if (st == Status::kOk) st = validate(scaling);
  if (st == Status::kOk && static_cast<std::uint8_t>(anti_windup) > static_cast<std::uint8_t>(AntiWindup::kNone)) {
    st = Status::kInvalidAntiWindup;
  }
  if (st == Status::kOk &&
      !(is_finite(tracking_time_s) && tracking_time_s >= 0.0 && (tracking_time_s == 0.0 || tracking_time_s >= h))) {
    st = Status::kInvalidTrackingTime;
  }
  Q15Limits q15_limits{};
  if (st == Status::kOk) st = make_q15_limits(limits, scaling.u_full_scale, h, q15_limits);
  if (st != Status::kOk) { out.status = st; return out; }
  // kTracking's time: tracking_time_s, or the default of PidfOptions (float Pidf: the same rule).
  const double tt = tracking_time_s != 0.0 ? tracking_time_s : (default_tt == 0.0 ? 0.0 : cmax(default_tt, h));
  const double track = anti_windup != AntiWindup::kTracking ? 0.0 : (tt == 0.0 ? 1.0 : (is_finite(tt) ? h / tt : 0.0));
  st = pidf_set<Order>(gains, h, scaling, track, Q15Precision::kStandard, out.coefficients);
  if (st != Status::kOk) {
    Q15PidfCoefficients<Order> wide{};
    const Status wide_status = pidf_set<Order>(gains, h, scaling, track, Q15Precision::kExtended, wide);
    if (wide_status == Status::kOk) {
      out.coefficients = wide;
      st = wide_status;
    }
  }
  out.coefficients.anti_windup = anti_windup;
  out.coefficients.limits = q15_limits;
  out.status = st;  // the floor is the callers' (h / Tf for raw gains, wo h for an ADRC design)
  return out;
}

}  // namespace internal

/// Designs a Q15 PIDF from raw gains (order 1: PI with a first-order filter,
/// order 2: PID with a second-order filter). tracking_time: kTracking's Tt
/// (>= h), 0 s for the default of PidfOptions.
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15PidfCoefficients<Order>> design_q15_pidf(
    const PidfGains& gains, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}, AntiWindup anti_windup = AntiWindup::kTracking,
    Seconds tracking_time = Seconds{0.0}) {
  auto out = internal::design_q15_pidf_with<Order>(gains, sample_period.value(), scaling, limits, anti_windup,
                                                   tracking_time.value(), default_tracking_time_s(gains, Order));
  // The floor (for raw gains h / Tf stands in for wo h) before the formats' statuses.
  if (internal::q15_format_status(out.status) && sample_period.value() < kQ15MinFilterStep * gains.tf_s) {
    out.status = Status::kQ15SampleRateTooHigh;
  }
  return out;
}

/// From an ADRC design through the paper's PIDF equivalent.
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15PidfCoefficients<Order>> design_q15_pidf(
    const AdrcDesign& design, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}, AntiWindup anti_windup = AntiWindup::kTracking,
    Seconds tracking_time = Seconds{0.0}) {
  const double sample_period_s = sample_period.value();
  Status st = validate_for_order(design, sample_period, Order, Family::kPidf);  // the PIDF's own bound
  if (st != Status::kOk) {
    Q15Design<Q15PidfCoefficients<Order>> out;
    out.status = st;
    return out;
  }
  // kTracking by default with the ADRC's own tracking time (as the float Pidf).
  auto out = internal::design_q15_pidf_with<Order>(pidf_equivalent(design), sample_period_s, scaling, limits,
                                                   anti_windup, tracking_time.value(), adrc_tracking_time_s(design));
  // An ADRC design's floor is its wo h (h / Tf stands in for it with raw gains only).
  if (internal::q15_format_status(out.status) &&
      adrc_gains(design).wo_rad_s * sample_period_s < kQ15MinObserverStep) {
    out.status = Status::kQ15SampleRateTooHigh;
  }
  return out;
}

}  // namespace adrc
