// adrc/q15_design.hpp: turning a controller design plus full-scale ranges
// into the coefficients and internal formats of the Q15 controllers.
//
// Scaling: a Q15 signal is value / full scale. y and r share y_full_scale,
// u uses u_full_scale (engineering units). States are in the 32-bit state
// format (fixed_point.hpp: raw / 2^30, range +-2), each with a power-of-two
// scale chosen here so that the observer's response to a full-scale
// measurement step fits in half the range. Design functions are constexpr
// (firmware can keep the result in flash) and compute in double.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <cstdint>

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

/// Command limits in a controller's command format (raw / 2^frac_bits of U,
/// frac_bits = 30 - command_exp): magnitude bounds and the largest change per
/// tick (0 = no rate limit). Kept finer than Q15 so that the observer and the
/// integrator see the limited command before its rounding to Q15.
struct Q15Limits {
  std::int32_t u_min = -(std::int32_t{1} << kStateFracBits);  // no limit: full scale of the state format
  std::int32_t u_max = (std::int32_t{1} << kStateFracBits) - (std::int32_t{1} << (kStateFracBits - 15));
  std::int32_t max_step = 0;
};

namespace internal {

/// Smallest power-of-two exponent e >= 0 with 2^e >= x.
constexpr int ceil_log2(double x) {
  int e = 0;
  while (pow2(e) < x && e < 62) ++e;
  return e;
}

/// A coefficient that must be representable: Status through `status`.
constexpr Coefficient checked_coefficient(double c, Status& status) {
  const Coefficient k = make_coefficient(c);
  if (status != Status::kOk || c == 0.0) return k;
  // Overflow: the mantissa saturated. Underflow: a full-scale input moves the
  // state by less than one state LSB (2^-30), or the mantissa lost precision.
  if (cabs(c) >= 32767.0) status = Status::kQ15CoefficientOverflow;
  else if (cabs(c) < pow2(-kStateFracBits) || k.mantissa == 0 || (k.shift == 62 && cabs(k.mantissa) < 16384)) {
    status = Status::kQ15CoefficientUnderflow;
  }
  return k;
}

/// The same check for a wide coefficient (31 significant bits), which must
/// stay below 2^15 (adrc/q15_pidf_exact.hpp: the filter's 64-bit sums).
constexpr WideCoefficient checked_wide_coefficient(double c, Status& status) {
  const WideCoefficient k = make_wide_coefficient(c);
  if (status != Status::kOk || c == 0.0) return k;
  if (cabs(c) >= 32767.0) status = Status::kQ15CoefficientOverflow;
  else if (cabs(c) < pow2(-kStateFracBits) || k.mantissa == 0) status = Status::kQ15CoefficientUnderflow;
  return k;
}

/// Limits in engineering units to the command format with frac_bits
/// fractional bits; no limit means the Q15 range. A finite limit outside full
/// scale, or a rate below one unit of the format per tick, cannot be represented.
constexpr Status make_q15_limits(const OutputLimits<double>& lim, double u_fs, double h, int frac_bits,
                                 Q15Limits& out) {
  Status status = validate(lim);
  if (status != Status::kOk) return status;
  const double lo = lim.u_min / u_fs, hi = lim.u_max / u_fs;
  // A finite limit whose ratio to U overflows is far outside full scale, not "no limit".
  if ((is_finite(lim.u_min) && !is_finite(lo)) || (is_finite(lim.u_max) && !is_finite(hi))) {
    return Status::kLimitBeyondFullScale;
  }
  if ((is_finite(lo) && lo < -1.0) || (is_finite(hi) && hi > 1.0)) return Status::kLimitBeyondFullScale;
  const std::int64_t q15_lsb = std::int64_t{1} << (frac_bits - 15);
  const std::int64_t lo_q15 = is_finite(lo) ? round_saturate(lo, 15, INT16_MIN, INT16_MAX) : INT16_MIN;
  const std::int64_t hi_q15 = is_finite(hi) ? round_saturate(hi, 15, INT16_MIN, INT16_MAX) : INT16_MAX;
  if (lo_q15 >= hi_q15) return Status::kInvalidLimits;
  out.u_min = static_cast<std::int32_t>(lo_q15 * q15_lsb);  // whole Q15 values: the output never rounds past them
  out.u_max = static_cast<std::int32_t>(hi_q15 * q15_lsb);
  out.max_step = 0;
  const double step = lim.rate_per_s * h / u_fs * pow2(frac_bits);
  if (is_finite(step)) {
    if (step < 1.0) return Status::kRateLimitTooSmall;
    out.max_step = static_cast<std::int32_t>(round_saturate(step / pow2(frac_bits), frac_bits, 1, INT32_MAX));
  }
  return Status::kOk;
}

/// c tau = mantissa / 2^(shift - tau_exp) is a coefficient in format: shift
/// >= tau_exp, or c = 0.
constexpr bool disturbance_weight_in_format(const Coefficient& c, int tau_exp) {
  return c.mantissa == 0 || c.shift >= tau_exp;
}
/// The shift of c tau (0 for c = 0).
constexpr std::uint8_t disturbance_shift(const Coefficient& c, int tau_exp) {
  return c.mantissa == 0 ? std::uint8_t{0} : static_cast<std::uint8_t>(c.shift - tau_exp);
}

}  // namespace internal

/// The coefficients of a Q15 ADRC (docs/fixed-point.md has the equations).
/// States: x1 = y/Y, x2 = y'/(Y sigma) (order 2), w = -f/(b0 U tau), all in
/// the state format; sigma = 2^sigma_exp, tau = 2^tau_exp.
/// The Q15 floor: below wo h = 1e-3 the 16-bit coefficients and the Q15
/// interfaces no longer keep a Q15 loop within 2 LSB of y of the double one
/// (measured by the accuracy map, docs/fixed-point.md: 3 to 11 LSB at
/// wo h = 1e-4 and 3e-4). Every Q15 design function refuses such designs
/// with kQ15SampleRateTooHigh. Raw PIDF gains, which carry no wo, are held
/// to h / Tf >= 2e-3, the same floor (an ADRC's equivalent PIDF has
/// wo Tf between 0.43 and 0.58).
inline constexpr double kQ15MinObserverStep = 1e-3;
inline constexpr double kQ15MinFilterStep = 2e-3;

template <int Order>
struct Q15AdrcCoefficients {
  Coefficient a12{};    ///< h sigma (order 2)
  Coefficient c1{};     ///< b0 h U / Y (order 1); b0 h^2 U / (2 Y) (order 2)
  Coefficient c2{};     ///< b0 h U / (Y sigma) (order 2)
  Coefficient l1{};     ///< L1
  Coefficient l2{};     ///< L2 / sigma (order 2)
  Coefficient lw{};     ///< L_last Y / (b0 U tau)
  Coefficient kr{};     ///< KP Y / (b0 U)
  Coefficient kv{};     ///< KD Y sigma / (b0 U) (order 2)
  std::uint8_t sigma_exp = 0;
  std::uint8_t tau_exp = 0;
  /// Order 2: x1 and x2 carry 16 more fraction bits (docs/fixed-point.md).
  /// Set where one unit of x2 stands for more than one LSB of u in the
  /// disturbance estimate (c2 2^15 < 1: high sample rates), where rounding
  /// x2's increments to whole units made the loop hunt; elsewhere the
  /// plain states are as accurate and cheaper.
  bool fraction_bits = false;
  Q15Limits limits{};
};

/// What the Q15 design functions return (the same as the float ones').
template <typename Coefficients>
using Q15Design = Designed<Coefficients>;

/// Output limits for a Q15 controller's set_limits(), designed in double
/// (start-up code, or constexpr at compile time): u_min, u_max in engineering
/// units of u (whole Q15 values of U after rounding to nearest), the rate in
/// units of u per second, as a step per tick of sample_period_s. The result
/// is in the state format (2^30 = U, as Q15Adrc uses it); each controller
/// converts it to its own command format in set_limits(), in O(1).
/// Refuses what design_q15_adrc() refuses for its limits argument (with the
/// same status): invalid scaling or sample period, invalid limits, a finite
/// limit beyond full scale, a rate below one state-format unit per tick.
[[nodiscard]] constexpr Designed<Q15Limits> design_q15_limits(const OutputLimits<double>& limits,
                                                              const Q15Scaling& scaling, Seconds sample_period) {
  const double sample_period_s = sample_period.value();
  Designed<Q15Limits> out;
  Status st = validate(scaling);
  if (st == Status::kOk && !(internal::is_finite(sample_period_s) && sample_period_s > 0.0)) {
    st = Status::kInvalidSamplePeriod;
  }
  if (st == Status::kOk) {
    st = internal::make_q15_limits(limits, scaling.u_full_scale, sample_period_s, kStateFracBits, out.coefficients);
  }
  out.status = st;
  return out;
}

/// Designs a Q15 ADRC of the given order for sample period h and the scaling.
/// Rejects what validate(design, h) rejects, invalid scales or limits, and
/// coefficients or state ranges the formats cannot hold (docs/fixed-point.md).
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15AdrcCoefficients<Order>> design_q15_adrc(
    const AdrcDesign& design, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}) {
  const double sample_period_s = sample_period.value();
  Q15Design<Q15AdrcCoefficients<Order>> out;
  Status st = validate_for_order(design, sample_period, Order);
  if (st == Status::kOk) st = validate(scaling);
  if (st == Status::kOk) {
    st = internal::make_q15_limits(limits, scaling.u_full_scale, sample_period_s, kStateFracBits,
                                   out.coefficients.limits);
  }
  if (st != Status::kOk) { out.status = st; return out; }
  const double h = sample_period_s, b0 = design.b0;
  const double yu = scaling.y_full_scale / scaling.u_full_scale;  // Y / U
  const AdrcGains g = adrc_gains(design);
  const DiscreteObserver obs = discrete_observer(design, h);
  const double wo = g.wo_rad_s;
  auto& c = out.coefficients;
  // State scales from the observer's peak response to a full-scale
  // measurement step (docs/fixed-point.md): x2 peaks near 0.8 wo Y, f near
  // 0.368 wo Y (order 1: wo/e) or 0.231 wo^2 Y (order 2). x2 is kept within +-1;
  // w, whose resolution limits the accuracy most, within +-1.5 of the +-2 range.
  const double f_peak = (Order == 1 ? 0.368 * wo : 0.231 * wo * wo) * yu / internal::cabs(b0);
  const int tau_exp = internal::ceil_log2(f_peak / 1.5);
  if (tau_exp > 12) { out.status = Status::kQ15StateOverflow; return out; }  // w coarser than 1/8 LSB of u
  c.tau_exp = static_cast<std::uint8_t>(tau_exp);
  const double tau = internal::pow2(tau_exp);
  if constexpr (Order == 1) {
    c.c1 = internal::checked_coefficient(b0 * h / yu, st);
    c.l1 = internal::checked_coefficient(obs.observer_gains[0], st);
    c.lw = internal::checked_coefficient(obs.observer_gains[1] * yu / (b0 * tau), st);
    c.kr = internal::checked_coefficient(g.k_p * yu / b0, st);
  } else {
    const int sigma_exp = internal::ceil_log2(wo / 2.0 * 0.8 * 2.0);
    c.sigma_exp = static_cast<std::uint8_t>(sigma_exp);
    const double sigma = internal::pow2(sigma_exp);
    c.a12 = internal::checked_coefficient(h * sigma, st);
    c.c1 = internal::checked_coefficient(b0 * h * h / (2.0 * yu), st);
    const double c2 = b0 * h / (yu * sigma);
    c.c2 = internal::checked_coefficient(c2, st);
    // One unit of x2 stands for 1 / (c2 2^15) LSB of u in the disturbance
    // estimate: above one LSB, x1 and x2 keep 16 more fraction bits.
    c.fraction_bits = internal::cabs(c2) * 32768.0 < 1.0;
    c.l1 = internal::checked_coefficient(obs.observer_gains[0], st);
    c.l2 = internal::checked_coefficient(obs.observer_gains[1] / sigma, st);
    c.lw = internal::checked_coefficient(obs.observer_gains[2] * yu / (b0 * tau), st);
    c.kr = internal::checked_coefficient(g.k_p * yu / b0, st);
    c.kv = internal::checked_coefficient(g.k_d * yu * sigma / b0, st);
  }
  // The observer weighs w with c1 tau (and c2 tau): the same mantissas with
  // the shifts reduced by tau_exp, which must stay >= 0.
  if (st == Status::kOk && (!internal::disturbance_weight_in_format(c.c1, tau_exp) ||
                            !internal::disturbance_weight_in_format(c.c2, tau_exp))) {
    st = Status::kQ15CoefficientOverflow;
  }
  if (st == Status::kOk && wo * h < kQ15MinObserverStep) st = Status::kQ15SampleRateTooHigh;
  out.status = st;
  return out;
}

/// The coefficients of a Q15 PIDF. States: yf = yf/Y, v = yf'/(Y sigma)
/// (order 2) in the state format; the command terms (proportional, integral)
/// in the command format raw / 2^(30 - command_exp) of U, wide enough for
/// kp (b r - yf) with kp Y / U far above 1.
template <int Order>
struct Q15PidfCoefficients {
  Coefficient fb{};     ///< order 1: 1 - exp(-h/Tf); order 2: Bd[0]
  Coefficient a01{};    ///< Ad[0][1] sigma (order 2)
  Coefficient a11m1{};  ///< Ad[1][1] - 1 (order 2)
  Coefficient b1{};     ///< Bd[1] / sigma (order 2)
  Coefficient kih{};    ///< ki h Y / (2 U 2^command_exp): trapezoidal integrator
  Coefficient kpb{};    ///< kp b Y / (U 2^command_exp)
  Coefficient kp{};     ///< kp Y / (U 2^command_exp)
  Coefficient kv{};     ///< kd sigma Y / (U 2^command_exp) (order 2)
  Coefficient lag{};    ///< R sigma, R = (Ad[1][1] - 1) / Bd[1]: the filter's ramp lag (order 2; apply())
  WideCoefficient slope{};      ///< K sigma, K = Ad[0][1] - Bd[0] R: yf' = s h / K on a ramp (order 2; apply(); 0: none)
  WideCoefficient inv_slope{};  ///< 1 / (K sigma) (order 2; apply(); 0: none)
  std::uint8_t sigma_exp = 0;
  std::uint8_t command_exp = 0;  ///< 0 .. 13
  AntiWindup anti_windup = AntiWindup::kTracking;
  Coefficient track{16384, 14};  ///< kTracking: h / Tt, the share of u_applied - u the integrator takes per tick
  Q15Limits limits{};
};

/// Designs a Q15 PIDF from raw gains (order 1: PI with a first-order filter,
/// order 2: PID with a second-order filter).
namespace internal {
template <int Order>
constexpr Q15Design<Q15PidfCoefficients<Order>> design_q15_pidf_with(const PidfGains& gains, double sample_period_s,
                                                                     const Q15Scaling& scaling,
                                                                     const OutputLimits<double>& limits,
                                                                     AntiWindup anti_windup, double tracking_time_s,
                                                                     double default_tt);
}  // namespace internal

/// tracking_time: kTracking's Tt (>= h), 0 s for the default of PidfOptions.
template <int Order>
[[nodiscard]] constexpr Q15Design<Q15PidfCoefficients<Order>> design_q15_pidf(
    const PidfGains& gains, Seconds sample_period, const Q15Scaling& scaling,
    const OutputLimits<double>& limits = {}, AntiWindup anti_windup = AntiWindup::kTracking,
    Seconds tracking_time = Seconds{0.0}) {
  return internal::design_q15_pidf_with<Order>(gains, sample_period.value(), scaling, limits, anti_windup,
                                               tracking_time.value(), default_tracking_time_s(gains, Order));
}

namespace internal {
/// design_q15_pidf() with `default_tt` as the tracking time where tracking_time_s is 0.
template <int Order>
constexpr Q15Design<Q15PidfCoefficients<Order>> design_q15_pidf_with(const PidfGains& gains, double sample_period_s,
                                                                     const Q15Scaling& scaling,
                                                                     const OutputLimits<double>& limits,
                                                                     AntiWindup anti_windup, double tracking_time_s,
                                                                     double default_tt) {
  Q15Design<Q15PidfCoefficients<Order>> out;
  Status st = validate(gains, Order);
  if (st == Status::kOk && (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0)) {
    st = Status::kInvalidSamplePeriod;
  }
  if (st == Status::kOk) st = validate(scaling);
  if (st != Status::kOk) { out.status = st; return out; }
  const double h = sample_period_s;
  const double yu = scaling.y_full_scale / scaling.u_full_scale;
  auto& c = out.coefficients;
  c.anti_windup = anti_windup;
  // kTracking's time: tracking_time_s, or the default of PidfOptions (float Pidf: the same rule).
  if (!(is_finite(tracking_time_s) && tracking_time_s >= 0.0 && (tracking_time_s == 0.0 || tracking_time_s >= h))) {
    out.status = Status::kInvalidTrackingTime;
    return out;
  }
  const double tt = tracking_time_s != 0.0 ? tracking_time_s : (default_tt == 0.0 ? 0.0 : cmax(default_tt, h));
  c.track = tt == 0.0 ? Coefficient{16384, 14} : (is_finite(tt) ? checked_coefficient(h / tt, st) : Coefficient{});
  // The command format sets the resolution of the command terms; their
  // range is not its concern (every sum is formed in 64 bits, the
  // integrator is 64 bits wide, the only 32-bit value in it is the limited
  // command). It is wide enough that kp b Y / U and kp Y / U are
  // coefficients (< 32767) with room to spare: kp (b + 1.25) + kp |b - 1|
  // + 1 full scales, the proportional terms and the steady-state integral.
  const double kp_mag = internal::cabs(gains.kp);  // reverse-acting loops have kp <= 0
  const double need = (kp_mag * (gains.b + 1.25) + kp_mag * internal::cabs(gains.b - 1.0) + 1.0) * yu;
  const int command_exp = internal::ceil_log2(need);
  if (command_exp > 13) { out.status = Status::kQ15StateOverflow; return out; }
  c.command_exp = static_cast<std::uint8_t>(command_exp);
  st = internal::make_q15_limits(limits, scaling.u_full_scale, h, kStateFracBits - command_exp, c.limits);
  if (st != Status::kOk) { out.status = st; return out; }
  const double cs = internal::pow2(-command_exp);
  c.kih = internal::checked_coefficient(gains.ki * h * yu / 2.0 * cs, st);
  c.kpb = internal::checked_coefficient(gains.kp * gains.b * yu * cs, st);
  c.kp = internal::checked_coefficient(gains.kp * yu * cs, st);
  if constexpr (Order == 1) {
    c.fb = internal::checked_coefficient(discretize_first_order(gains.tf_s, h).b, st);
  } else {
    // yf' of the filter peaks below 1/Tf per unit step: scale it by sigma >= 1/Tf.
    const int sigma_exp = internal::ceil_log2(1.0 / gains.tf_s);
    c.sigma_exp = static_cast<std::uint8_t>(sigma_exp);
    const double sigma = internal::pow2(sigma_exp);
    const SecondOrderFilter f = discretize_second_order(gains.tf_s, gains.d, h);
    c.fb = internal::checked_coefficient(f.bd[0], st);
    c.a01 = internal::checked_coefficient(f.ad[0][1] * sigma, st);
    c.a11m1 = internal::checked_coefficient(f.ad[1][1] - 1.0, st);
    c.b1 = internal::checked_coefficient(f.bd[1] / sigma, st);
    const double lag = (f.ad[1][1] - 1.0) / f.bd[1];
    c.lag = internal::checked_coefficient(lag * sigma, st);
    // For apply() only: left 0 (apply() then keeps yf' as it is) where a
    // wide coefficient cannot hold them, rather than refusing the design.
    const double slope = (f.ad[0][1] - f.bd[0] * lag) * sigma;
    if (slope > pow2(-30) && slope < 32768.0 && 1.0 / slope < 32768.0) {
      c.slope = make_wide_coefficient(slope);
      c.inv_slope = make_wide_coefficient(1.0 / slope);
    }
    c.kv = internal::checked_coefficient(gains.kd * sigma * yu * cs, st);
  }
  // Last check (the ADRC-design overload below relies on it): the floor.
  if (st == Status::kOk && h < kQ15MinFilterStep * gains.tf_s) st = Status::kQ15SampleRateTooHigh;
  out.status = st;
  return out;
}
}  // namespace internal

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
  // only); the floor is the raw function's last check, the coefficients are made.
  if (out.status == Status::kOk || out.status == Status::kQ15SampleRateTooHigh) {
    const bool below = adrc_gains(design).wo_rad_s * sample_period_s < kQ15MinObserverStep;
    out.status = below ? Status::kQ15SampleRateTooHigh : Status::kOk;
  }
  return out;
}

}  // namespace adrc
