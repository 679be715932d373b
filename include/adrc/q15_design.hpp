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

#include <cstdint>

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
struct Q15Limits {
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
inline constexpr int kMinCommandExp = 2;
inline constexpr int kMaxCommandExp = 14;

namespace internal {

/// Smallest e >= 0 with 2^e >= x (0 for x <= 1).
constexpr int ceil_log2(double x) {
  int e = 0;
  while (pow2(e) < x && e < 62) ++e;
  return e;
}
/// Largest e with 2^e <= x, for x > 0 (x below 2^-62: -63).
constexpr int floor_log2(double x) {
  int e = 0;
  while (e < 62 && pow2(e + 1) <= x) ++e;
  while (e > -63 && pow2(e) > x) --e;
  return e;
}

/// A gain the controllers multiply with, value c scaled down by 2^post
/// (the slot's shift after the product): |c| / 2^post in [2^-18, 2^-2), or
/// zero. Otherwise `status` becomes kQ15CoefficientOverflow (too large) or
/// kQ15CoefficientUnderflow (too small), unless it is already an error.
constexpr Coefficient gain(double c, int post, Status& status) {
  if (c == 0.0) return Coefficient{};
  const double v = c / pow2(post);
  const Coefficient k = make_coefficient(v);
  if (status != Status::kOk) return k;
  if (!is_finite(v) || cabs(v) >= 0.25 || k.shift < kGainMinShift) status = Status::kQ15CoefficientOverflow;
  else if (k.shift > kGainMaxShift || k.mantissa == 0) status = Status::kQ15CoefficientUnderflow;
  return k;
}

/// A gain whose value below the format's smallest (2^-18 after the
/// post-shift) is negligible: rounded to zero there instead of refused.
constexpr Coefficient gain_or_zero(double c, int post, Status& status) {
  if (cabs(c) / pow2(post) < pow2(-(kGainMaxShift - 14))) return Coefficient{};
  return gain(c, post, status);
}

/// log2 of the largest c / 2^post a gain slot can hold: c / 2^post < 2^-2.
constexpr bool gain_fits(double c, int post) { return cabs(c) / pow2(post) < 0.25; }
/// A gain that is not below the format's smallest (2^-18 after the post-shift), or 0.
constexpr bool gain_resolved(double c, int post) {
  return c == 0.0 || cabs(c) / pow2(post) >= pow2(-(kGainMaxShift - 14));
}

/// Limits in engineering units to Q15Limits (bounds rounded to nearest Q15,
/// the rate's step per tick floored to whole LSB). A finite limit outside
/// full scale, or a rate below one LSB per tick, cannot be represented.
constexpr Status make_q15_limits(const OutputLimits<double>& lim, double u_fs, double h, Q15Limits& out) {
  Status status = validate(lim);
  if (status != Status::kOk) return status;
  const double lo = lim.u_min / u_fs, hi = lim.u_max / u_fs;
  // A finite limit whose ratio to U overflows is far outside full scale, not "no limit".
  if ((is_finite(lim.u_min) && !is_finite(lo)) || (is_finite(lim.u_max) && !is_finite(hi))) {
    return Status::kLimitBeyondFullScale;
  }
  if ((is_finite(lo) && lo < -1.0) || (is_finite(hi) && hi > 1.0)) return Status::kLimitBeyondFullScale;
  const std::int64_t lo_q15 = is_finite(lo) ? round_saturate(lo, 15, INT16_MIN, INT16_MAX) : INT16_MIN;
  const std::int64_t hi_q15 = is_finite(hi) ? round_saturate(hi, 15, INT16_MIN, INT16_MAX) : INT16_MAX;
  if (lo_q15 >= hi_q15) return Status::kInvalidLimits;
  Q15Limits l;
  l.u_min = static_cast<std::int16_t>(lo_q15);
  l.u_max = static_cast<std::int16_t>(hi_q15);
  const double step_lsb = lim.rate_per_s * h / u_fs * 32768.0;
  if (is_finite(step_lsb)) {
    if (step_lsb < 1.0) return Status::kRateLimitTooSmall;
    // Floored: the command never moves by more than the rate allows. A step
    // of two full scales or more never binds.
    l.max_step = step_lsb >= 65535.0 ? std::uint16_t{0} : static_cast<std::uint16_t>(step_lsb);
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

/// Which arithmetic a coefficient set needs. kStandard: every state one
/// 32-bit word. kExtended: the state that integrates the smallest increments
/// (the order-2 ADRC's estimates of y and y', a PIDF's integrator) carries 16
/// more fraction bits. A design function marks the sets that need it: high
/// sample rates, where one unit of that state would stand for more than an
/// LSB of u (docs/fixed-point.md). A controller of kStandard refuses such a
/// set (kQ15NeedsExtendedPrecision); one of kExtended takes every set.
enum class Q15Precision : std::uint8_t { kStandard, kExtended };

// ---- ADRC ---------------------------------------------------------------

/// The gains of a Q15 ADRC (docs/fixed-point.md has the equations and the
/// shifts after the products). States: x1 = y/Y (signal format), x2 =
/// y'/(Y sigma) (order 2, signal format scaled by sigma = 2^sigma_exp), w =
/// -f/(b0 U) (the disturbance in units of the command, command format).
template <int Order>
struct Q15AdrcCoefficients;

/// Order 1.
template <>
struct Q15AdrcCoefficients<1> {
  Coefficient c1{};  ///< b0 h U/Y 2^(command_exp - 2): the model's input gain
  Coefficient l1{};  ///< L1 / 4: the observer gain of x1 (product << 2)
  Coefficient lw{};  ///< L2 Y/(b0 U) 2^(2 - command_exp): the observer gain of w
  Coefficient kr{};  ///< KP Y/(b0 U) 2^(2 - command_exp): the control law's gain
  std::uint8_t command_exp = kMinCommandExp;  ///< the command format: raw / 2^(30 - command_exp) of U
  Q15Limits limits{};
};

/// Order 2.
template <>
struct Q15AdrcCoefficients<2> {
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
  Q15Limits limits{};
};

/// The precision a coefficient set needs (only order-2 ADRC sets can need kExtended).
template <typename Coefficients>
[[nodiscard]] constexpr Q15Precision precision_of(const Coefficients& /*c*/) {
  return Q15Precision::kStandard;
}
[[nodiscard]] constexpr Q15Precision precision_of(const Q15AdrcCoefficients<2>& c) { return c.precision; }

namespace internal {

/// The largest disturbance estimate (|w| in full scales of U) the observer
/// reaches from inputs within full scale: a rail-to-rail step of y (twice
/// the peak of a full-scale step, 0.368 wo Y/(b0 U) for order 1 and 0.231
/// wo^2 Y/(b0 U) for order 2, measured on the discrete observer), once more
/// for the swing back, and the command's own +-2 full scales (w follows
/// u_applied - u_ff in steady state).
constexpr double adrc_disturbance_bound(int order, double wo, double yu_over_b0) {
  const double step_peak = (order == 1 ? 0.368 * wo : 0.231 * wo * wo) * cabs(yu_over_b0);
  return 4.0 * step_peak + 2.5;
}

/// The smallest command_exp for which `need` (a value in full scales of U
/// that must fit 2^command_exp) fits, at least kMinCommandExp.
constexpr int command_exp_for(double need) {
  const int e = ceil_log2(need);
  return e < kMinCommandExp ? kMinCommandExp : e;
}

/// The command_exp at which a gain g 2^(2 - E) (a gain from the signal
/// format into the command format) is below 2^-2: E > 4 + log2 |g|.
constexpr int command_exp_above(double g) {
  if (g == 0.0) return kMinCommandExp;
  return floor_log2(cabs(g)) + 5;
}

}  // namespace internal

/// Designs a Q15 ADRC of the given order for sample period h and the scaling.
/// Rejects what validate(design, h) rejects, invalid scales or limits, and
/// gains or state ranges the formats cannot hold (docs/fixed-point.md).
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15AdrcCoefficients<Order>> design_q15_adrc(
    const AdrcDesign& design, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}) {
  static_assert(Order == 1 || Order == 2, "ADRC order must be 1 or 2");
  const double h = sample_period.value();
  Q15Design<Q15AdrcCoefficients<Order>> out;
  Status st = validate_for_order(design, sample_period, Order);
  if (st == Status::kOk) st = validate(scaling);
  if (st == Status::kOk) st = internal::make_q15_limits(limits, scaling.u_full_scale, h, out.coefficients.limits);
  if (st != Status::kOk) { out.status = st; return out; }
  using internal::pow2;
  const double b0 = design.b0;
  const double yu = scaling.y_full_scale / scaling.u_full_scale;  // Y / U
  const AdrcGains g = adrc_gains(design);
  const DiscreteObserver obs = discrete_observer(design, h);
  const double wo = g.wo_rad_s;
  auto& c = out.coefficients;
  // The command format: w's reachable range, and every gain into the
  // command format below 2^-2 (its product then cannot overflow a sum).
  const double w_bound = internal::adrc_disturbance_bound(Order, wo, yu / b0);
  if constexpr (Order == 1) {
    const double lw = obs.observer_gains[1] * yu / b0, kr = g.k_p * yu / b0, c1 = b0 * h / yu;
    int e = internal::command_exp_for(w_bound);
    e = internal::cmax(e, internal::cmax(internal::command_exp_above(lw), internal::command_exp_above(kr))) > e
            ? static_cast<int>(internal::cmax(internal::command_exp_above(lw), internal::command_exp_above(kr)))
            : e;
    if (e > kMaxCommandExp) { out.status = Status::kQ15StateOverflow; return out; }
    c.command_exp = static_cast<std::uint8_t>(e);
    const double up = pow2(e - 2), down = pow2(2 - e);
    c.c1 = internal::gain(c1 * up, 0, st);
    c.l1 = internal::gain(obs.observer_gains[0], 2, st);
    c.lw = internal::gain(lw * down, 0, st);
    c.kr = internal::gain(kr * down, 0, st);
  } else {
    const double lw = obs.observer_gains[2] * yu / b0, kr = g.k_p * yu / b0;
    const double l2 = obs.observer_gains[1];
    // x2 = y'/(Y sigma): sigma from x2's range (y' of a rail-to-rail step,
    // 1.6 wo Y, within the four full scales of a state) and from l2 = L2 /
    // sigma below 2^-2 (its product then needs no shift after it).
    int sigma_exp = internal::ceil_log2(internal::cmax(0.4 * wo, 4.0 * l2 * 1.0000001));
    int e = 0;
    for (;; ++sigma_exp) {
      const double sigma = pow2(sigma_exp);
      const double kv = g.k_d * sigma * yu / b0;
      e = internal::command_exp_for(w_bound);
      const int e_gains = static_cast<int>(internal::cmax(
          internal::cmax(internal::command_exp_above(lw), internal::command_exp_above(kr)),
          internal::command_exp_above(kv)));
      e = e_gains > e ? e_gains : e;
      // c2 = b0 h U/(Y sigma) 2^(e - 2) below 2^-2: a larger sigma if not.
      const double c2 = b0 * h / (yu * sigma) * pow2(e - 2);
      if (internal::gain_fits(c2, 0) || sigma_exp > 62 || e > kMaxCommandExp) break;
    }
    if (e > kMaxCommandExp) { out.status = Status::kQ15StateOverflow; return out; }
    const double sigma = pow2(sigma_exp);
    c.command_exp = static_cast<std::uint8_t>(e);
    c.sigma_exp = static_cast<std::uint8_t>(sigma_exp);
    const double up = pow2(e - 2), down = pow2(2 - e);
    const double c2 = b0 * h / (yu * sigma);
    c.a12 = internal::gain(h * sigma, 0, st);
    c.c2 = internal::gain(c2 * up, 0, st);
    c.l1 = internal::gain(obs.observer_gains[0], 2, st);
    c.l2 = internal::gain(l2 / sigma, 0, st);
    c.lw = internal::gain(lw * down, 0, st);
    c.kr = internal::gain(kr * down, 0, st);
    c.kv = internal::gain(g.k_d * sigma * yu / b0 * down, 0, st);
    // One unit of x2 stands for 1 / (c2 2^(e - 2)) units of the command in
    // the disturbance estimate; at 2^-13 of an LSB of U per unit (c2 below
    // 2^-14) the 32-bit x2 rounds away increments that move u by more than
    // an LSB: x1 and x2 then need 16 more fraction bits.
    c.precision = internal::cabs(c2) < pow2(-14) ? Q15Precision::kExtended : Q15Precision::kStandard;
  }
  if (st == Status::kOk && wo * h < kQ15MinObserverStep) st = Status::kQ15SampleRateTooHigh;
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
struct Q15PidfCoefficients<1> {
  Coefficient fb{};     ///< (1 - exp(-h/Tf)) / 4: the filter's gain (product << 2)
  Coefficient ki_h{};   ///< ki h Y/(2U) 2^(2 - command_exp + error_shift): the trapezoid's half step, of e >> error_shift
  Coefficient kpb{};    ///< kp b Y/U 2^(2 - command_exp)
  Coefficient kp{};     ///< kp Y/U 2^(2 - command_exp)
  Coefficient track{};  ///< kTracking: h / Tt / 4 (product << 2); zero otherwise
  std::uint8_t command_exp = kMinCommandExp;
  std::uint8_t error_shift = 0;  ///< the integrator's input is e >> error_shift (0 .. 13: small ki h)
  AntiWindup anti_windup = AntiWindup::kTracking;
  Q15Limits limits{};
};

template <>
struct Q15PidfCoefficients<2> {
  Coefficient fb{};      ///< Bd[0] / (Ad[0][1] sigma): the measurement's direct share, through a01
  Coefficient a01{};     ///< Ad[0][1] sigma
  Coefficient a11m1{};   ///< (Ad[1][1] - 1) / 8 (product << 3)
  Coefficient b1{};      ///< Bd[1] / sigma
  Coefficient ki_h{};    ///< ki h Y/(2U) 2^(2 - command_exp + error_shift), of e >> error_shift
  Coefficient kpb{};     ///< kp b Y/U 2^(2 - command_exp)
  Coefficient kp{};      ///< kp Y/U 2^(2 - command_exp)
  Coefficient kv{};      ///< kd sigma Y/U 2^(2 - command_exp)
  Coefficient track{};   ///< kTracking: h / Tt / 4 (product << 2)
  Coefficient lag{};     ///< R sigma / 2^7, R = (Ad[1][1] - 1) / Bd[1]: the filter's ramp lag (apply())
  Coefficient slope{};   ///< K sigma / 2^7, K = Ad[0][1] - Bd[0] R: yf' = s h / K on a ramp (apply(); 0: none)
  Coefficient inv_slope{};  ///< 1 / (K sigma) / 2^7 (apply(); 0: none)
  std::uint8_t command_exp = kMinCommandExp;
  std::uint8_t sigma_exp = 0;  ///< v = yf'/(Y 2^sigma_exp)
  std::uint8_t error_shift = 0;  ///< the integrator's input is e >> error_shift
  AntiWindup anti_windup = AntiWindup::kTracking;
  Q15Limits limits{};
};

namespace internal {

/// design_q15_pidf() with `default_tt` as the tracking time where tracking_time_s is 0.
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
  if (st == Status::kOk) st = make_q15_limits(limits, scaling.u_full_scale, h, out.coefficients.limits);
  if (st != Status::kOk) { out.status = st; return out; }
  const double yu = scaling.y_full_scale / scaling.u_full_scale;
  auto& c = out.coefficients;
  c.anti_windup = anti_windup;
  // kTracking's time: tracking_time_s, or the default of PidfOptions (float Pidf: the same rule).
  const double tt = tracking_time_s != 0.0 ? tracking_time_s : (default_tt == 0.0 ? 0.0 : cmax(default_tt, h));
  const double track = anti_windup != AntiWindup::kTracking ? 0.0 : (tt == 0.0 ? 1.0 : (is_finite(tt) ? h / tt : 0.0));
  const double kp = gains.kp * yu, kpb = gains.kp * gains.b * yu, ki_h = gains.ki * h / 2.0 * yu;
  double sigma = 1.0;
  SecondOrderFilter f{};
  if constexpr (Order == 2) {
    f = discretize_second_order(gains.tf_s, gains.d, h);
    // v = yf'/(Y sigma): yf' of a rail-to-rail step peaks below 2/Tf, within
    // the four full scales of a state; and b1 = Bd[1]/sigma below 2^-2.
    const int sigma_exp = ceil_log2(cmax(0.5 / gains.tf_s, 4.0 * f.bd[1] * 1.0000001));
    c.sigma_exp = static_cast<std::uint8_t>(sigma_exp);
    sigma = pow2(sigma_exp);
  }
  const double kv = gains.kd * sigma * yu;
  // The command format: every gain into it below 2^-2.
  int e = command_exp_above(kp);
  e = command_exp_above(kpb) > e ? command_exp_above(kpb) : e;
  e = command_exp_above(kv) > e ? command_exp_above(kv) : e;
  e = e < kMinCommandExp ? kMinCommandExp : e;
  if (e > kMaxCommandExp) { out.status = Status::kQ15StateOverflow; return out; }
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
  c.kpb = gain(kpb * down, 0, st);
  c.kp = gain(kp * down, 0, st);
  c.track = gain(track, 2, st);
  if constexpr (Order == 1) {
    c.fb = gain(discretize_first_order(gains.tf_s, h).b, 2, st);
  } else {
    c.fb = gain(f.bd[0] / (f.ad[0][1] * sigma), 0, st);
    c.a01 = gain(f.ad[0][1] * sigma, 0, st);
    c.a11m1 = gain(f.ad[1][1] - 1.0, 3, st);
    c.b1 = gain(f.bd[1] / sigma, 0, st);
    c.kv = gain(kv * down, 0, st);
    const double lag = (f.ad[1][1] - 1.0) / f.bd[1];
    Status ramp = Status::kOk;  // for apply() only: left 0 where the format cannot hold them
    const Coefficient lag_c = gain(lag * sigma, 7, ramp);
    const double slope = (f.ad[0][1] - f.bd[0] * lag) * sigma;
    const Coefficient slope_c = gain(slope, 7, ramp);
    const Coefficient inv_c = slope != 0.0 ? gain(1.0 / slope, 7, ramp) : Coefficient{};
    if (ramp == Status::kOk && slope > 0.0) {
      c.lag = lag_c;
      c.slope = slope_c;
      c.inv_slope = inv_c;
    }
  }
  // Last check (the ADRC-design overload below relies on it): the floor.
  if (st == Status::kOk && h < kQ15MinFilterStep * gains.tf_s) st = Status::kQ15SampleRateTooHigh;
  out.status = st;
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
  return internal::design_q15_pidf_with<Order>(gains, sample_period.value(), scaling, limits, anti_windup,
                                               tracking_time.value(), default_tracking_time_s(gains, Order));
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
  // An ADRC design's floor is its wo h (h / Tf stands in for it with raw gains
  // only); the floor is the raw function's last check, the gains are made.
  if (out.status == Status::kOk || out.status == Status::kQ15SampleRateTooHigh) {
    const bool below = adrc_gains(design).wo_rad_s * sample_period_s < kQ15MinObserverStep;
    out.status = below ? Status::kQ15SampleRateTooHigh : Status::kOk;
  }
  return out;
}

}  // namespace adrc
