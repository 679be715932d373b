// adrc/tuning.hpp: bandwidth tuning of linear ADRC (order 1 and 2), the
// equivalent PIDF gains, and the discrete current observer of Herbst.
//
// All functions are constexpr and allocation-free, usable at compile time
// (static_assert a configuration) and at run time. They compute in double.
// Design functions assume a design that validate() accepted; call it first.
// Formulas and their derivation: docs/theory.md.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>

#include "adrc/internal/constexpr_math.hpp"
#include "adrc/status.hpp"

namespace adrc {

/// What the user chooses: the three numbers of bandwidth tuning and the order.
struct AdrcDesign {
  int order = 1;                 ///< 1 or 2: order of the integrator-chain model
  double settling_time_s = 1.0;  ///< desired 2 % settling time of the closed loop, > 0
  double observer_factor = 10.0; ///< g: observer poles g times faster than the loop, > 0
  double b0 = 1.0;               ///< input gain of the model y^(n) = f + b0 u, non-zero
};

/// Continuous-time ADRC gains from bandwidth tuning.
struct AdrcGains {
  double k_p = 0.0;         ///< KP (order 1: 1/s; order 2: 1/s^2)
  double k_d = 0.0;         ///< KD (order 2 only, 1/s; 0 for order 1)
  double wc_rad_s = 0.0;    ///< closed-loop bandwidth
  double wo_rad_s = 0.0;    ///< observer bandwidth, g * wc
  std::array<double, 3> observer_gains{};  ///< continuous L; entry 2 is 0 for order 1
};

/// Gains of the equivalent PI (order 1) or PID (order 2) with set-point
/// weight b and a low-pass on the measurement:
/// u = kp (b r - yf) + ki int(r - yf) dt - kd d(yf)/dt.
struct PidfGains {
  double kp = 0.0;    ///< proportional gain, units of u per unit of y
  double ki = 0.0;    ///< integral gain, per second
  double kd = 0.0;    ///< derivative gain, seconds (0 for order 1)
  double tf_s = 0.0;  ///< filter time constant
  double d = 0.0;     ///< filter damping (order 2; 0 means "first-order filter")
  double b = 1.0;     ///< set-point weight on the proportional term (may exceed 1)
};

/// Order 1: the exact reference path Cr(s) = (kpr + ki/s + kdr s) / (Tf s + 1).
struct ReferencePathGains {
  double kpr = 0.0;
  double kdr = 0.0;  ///< seconds
};

/// Herbst's discrete current observer: all error poles at beta = exp(-wo h).
struct DiscreteObserver {
  double sample_period_s = 0.0;
  double beta = 0.0;
  std::array<double, 3> observer_gains{};  ///< discrete L; entry 2 is 0 for order 1
};

/// Upper bounds on the sample period (docs/theory.md, "How large may h be").
inline constexpr double kMaxWcH_Order1 = 1.0;
inline constexpr double kMaxWcH_Order2 = 0.75;
inline constexpr double kMaxWoH = 10.0;

/// Checks the continuous design: order, settling time, g, b0, and that the
/// derived gains are finite.
[[nodiscard]] constexpr Status validate(const AdrcDesign& design) {
  using internal::is_finite;
  if (design.order != 1 && design.order != 2) return Status::kInvalidOrder;
  if (!is_finite(design.settling_time_s) || design.settling_time_s <= 0.0) {
    return Status::kInvalidSettlingTime;
  }
  if (!is_finite(design.observer_factor) || design.observer_factor <= 0.0) {
    return Status::kInvalidObserverFactor;
  }
  if (!is_finite(design.b0) || design.b0 == 0.0 || !is_finite(1.0 / design.b0)) {
    return Status::kInvalidB0;
  }
  const double wc = (design.order == 1 ? 4.0 : 6.0) / design.settling_time_s;
  if (!is_finite(wc * wc)) return Status::kInvalidSettlingTime;
  const double wo = design.observer_factor * wc;
  if (!is_finite(wo * wo * wo)) return Status::kInvalidObserverFactor;
  return Status::kOk;
}

/// Checks the design for a sample period h as well: h finite and > 0,
/// wc*h <= kMaxWcH_Order1 / kMaxWcH_Order2 and wo*h <= kMaxWoH.
[[nodiscard]] constexpr Status validate(const AdrcDesign& design, double sample_period_s) {
  const Status status = validate(design);
  if (status != Status::kOk) return status;
  if (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0) {
    return Status::kInvalidSamplePeriod;
  }
  const double wc = (design.order == 1 ? 4.0 : 6.0) / design.settling_time_s;
  const double max_wc_h = design.order == 1 ? kMaxWcH_Order1 : kMaxWcH_Order2;
  if (wc * sample_period_s > max_wc_h) return Status::kSamplePeriodTooLarge;
  if (design.observer_factor * wc * sample_period_s > kMaxWoH) return Status::kSamplePeriodTooLarge;
  return Status::kOk;
}

/// validate(design, h) for a controller of order `controller_order`: a
/// design of the other supported order is kOrderMismatch (an unsupported
/// order stays kInvalidOrder).
[[nodiscard]] constexpr Status validate_for_order(const AdrcDesign& design, double sample_period_s,
                                                  int controller_order) {
  if ((design.order == 1 || design.order == 2) && design.order != controller_order) return Status::kOrderMismatch;
  return validate(design, sample_period_s);
}

/// Bandwidth tuning: order 1 KP = wc = 4/Tset, L = [2 wo, wo^2];
/// order 2 wc = 6/Tset, KP = wc^2, KD = 2 wc, L = [3 wo, 3 wo^2, wo^3].
[[nodiscard]] constexpr AdrcGains adrc_gains(const AdrcDesign& design) {
  AdrcGains gains;
  if (design.order == 1) {
    gains.wc_rad_s = 4.0 / design.settling_time_s;
    gains.k_p = gains.wc_rad_s;
    gains.wo_rad_s = design.observer_factor * gains.wc_rad_s;
    gains.observer_gains = {2.0 * gains.wo_rad_s, gains.wo_rad_s * gains.wo_rad_s, 0.0};
  } else {
    gains.wc_rad_s = 6.0 / design.settling_time_s;
    gains.k_p = gains.wc_rad_s * gains.wc_rad_s;
    gains.k_d = 2.0 * gains.wc_rad_s;
    const double wo = design.observer_factor * gains.wc_rad_s;
    gains.wo_rad_s = wo;
    gains.observer_gains = {3.0 * wo, 3.0 * wo * wo, wo * wo * wo};
  }
  return gains;
}

/// The PIDF equivalent of the paper (formulas in docs/theory.md, section 2).
[[nodiscard]] constexpr PidfGains pidf_equivalent(const AdrcDesign& design) {
  const double g = design.observer_factor;
  const double ts = design.settling_time_s;
  const double b0 = design.b0;
  PidfGains p;
  if (design.order == 1) {
    p.kp = 4.0 * g * (g + 2.0) / (b0 * ts * (2.0 * g + 1.0));
    p.ki = 16.0 * g * g / (b0 * ts * ts * (2.0 * g + 1.0));
    p.kd = 0.0;
    p.tf_s = ts / (4.0 * (2.0 * g + 1.0));
    p.d = 0.0;
    p.b = (2.0 * g + 1.0) / (g * (g + 2.0));
  } else {
    const double q = 3.0 * g * g + 6.0 * g + 1.0;
    const double sq = internal::csqrt(q);
    p.kp = 36.0 * g * g * (2.0 * g + 3.0) / (b0 * ts * ts * q);
    p.ki = 216.0 * g * g * g / (b0 * ts * ts * ts * q);
    p.kd = 6.0 * g * (g * g + 6.0 * g + 3.0) / (b0 * ts * q);
    p.tf_s = ts / (6.0 * sq);
    p.d = (3.0 * g + 2.0) / (2.0 * sq);
    p.b = q / (g * g * (2.0 * g + 3.0));
  }
  return p;
}

/// Order 1 only: the gains of the exact reference path.
[[nodiscard]] constexpr ReferencePathGains exact_reference_path(const AdrcDesign& design) {
  const double g = design.observer_factor;
  return {8.0 * g / (design.b0 * design.settling_time_s * (2.0 * g + 1.0)),
          1.0 / (design.b0 * (2.0 * g + 1.0))};
}

/// Herbst's current observer for sample period h (formulas in docs/theory.md):
/// order 1 L = [1 - beta^2, (1 - beta)^2 / h];
/// order 2 L = [1 - beta^3, 3 (1 - beta)^2 (1 + beta) / (2 h), (1 - beta)^3 / h^2].
[[nodiscard]] constexpr DiscreteObserver discrete_observer(const AdrcDesign& design,
                                                           double sample_period_s) {
  const double h = sample_period_s;
  const double wo = adrc_gains(design).wo_rad_s;
  DiscreteObserver obs;
  obs.sample_period_s = h;
  // 1 - beta from expm1, so that small wo*h keeps its digits.
  const double one_minus = -internal::cexpm1(-wo * h);
  obs.beta = internal::cexp(-wo * h);
  const double beta = obs.beta;
  // The gains from q = (1 - beta) / h (about wo when wo h is small), not from
  // a division by h * h, which underflows to 0 for a tiny h (NaN gains).
  const double q = one_minus / h;
  if (design.order == 1) {
    obs.observer_gains = {one_minus * (1.0 + beta), q * one_minus, 0.0};
  } else {
    obs.observer_gains = {one_minus * (1.0 + beta + beta * beta),
                          1.5 * q * one_minus * (1.0 + beta),
                          q * q * one_minus};
  }
  return obs;
}

}  // namespace adrc
