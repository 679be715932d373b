// adrc/pidf.hpp: PI (order 1) and PID (order 2) with set-point weight and a
// low-pass on the measurement, the structure that linear ADRC is equivalent
// to, in floating point:
//   u = kp (b r - yf) + ki int(r - yf) dt - kd yf' (+ u_ff)
// Discretisation (docs/controllers.md): exact ZOH of the measurement filter in
// the current form (yf answers y(k) in the same tick), trapezoidal integrator
// I(k) = I(k-1) + ki h (e(k) + e(k-1)) / 2 with e = r - yf, yf' taken from the
// filter's own state (order 2). Converges to the continuous controller as h -> 0.
#pragma once

#include <array>
#include <cstdint>

#include "adrc/discretization.hpp"
#include "adrc/internal/float_controller.hpp"
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace adrc {

/// What the integrator does when the command is limited.
enum class AntiWindup : std::uint8_t {
  kTracking,  ///< the integrator tracks the applied command: I += u_applied - u
  kNone,      ///< no protection (for comparisons only)
};

/// How the reference enters (order 1 only offers kExact).
enum class ReferencePath : std::uint8_t {
  kSetpointWeight,  ///< kp (b r - yf): the paper's PIDF
  kExact,           ///< Cr(s) = (kpr + ki/s + kdr s)/(Tf s + 1): ADRC's exact reference response
};

/// Options of a PIDF beyond its gains.
template <typename T>
struct PidfOptions {
  OutputLimits<T> limits{};
  AntiWindup anti_windup = AntiWindup::kTracking;
  ReferencePath reference_path = ReferencePath::kSetpointWeight;
  ReferencePathGains reference_gains{};  ///< used with ReferencePath::kExact
};

/// Checks raw PIDF gains: all finite, kp, ki, kd, b >= 0, Tf > 0, and for
/// order 2 d > 0 and 1/Tf^2 finite.
[[nodiscard]] constexpr Status validate(const PidfGains& g, int order) {
  using internal::is_finite;
  if (order != 1 && order != 2) return Status::kInvalidOrder;
  if (!is_finite(g.kp) || !is_finite(g.ki) || !is_finite(g.kd) || !is_finite(g.b) || g.kp < 0.0 ||
      g.ki < 0.0 || g.kd < 0.0 || g.b < 0.0) {
    return Status::kInvalidGain;
  }
  if (!is_finite(g.tf_s) || g.tf_s <= 0.0) return Status::kInvalidFilter;
  if (order == 2 && (!is_finite(g.d) || g.d <= 0.0)) return Status::kInvalidFilter;
  // The second-order filter's 1/Tf^2 must be finite (Tf below about 1e-154 s is not).
  if (order == 2 && (!(g.tf_s * g.tf_s > 0.0) || !is_finite(1.0 / (g.tf_s * g.tf_s)))) return Status::kInvalidFilter;
  return Status::kOk;
}

/// Discrete PIDF. T is float or double; Order is 1 (PI, first-order filter)
/// or 2 (PID, second-order filter). Same calling rules as Adrc.
template <typename T, int Order>
class Pidf : public internal::FloatController<Pidf<T, Order>, T> {
  static_assert(Order == 1 || Order == 2, "PIDF order must be 1 or 2");
  using Base = internal::FloatController<Pidf<T, Order>, T>;
  friend Base;
  static constexpr bool kChecksItsInputs = false;  // see internal::FloatController
  using Base::u_applied_;

 public:
  static constexpr int kOrder = Order;

  /// From raw gains. On an error nothing changes.
  [[nodiscard]] constexpr Status configure(const PidfGains& gains, double sample_period_s,
                                           const PidfOptions<T>& options = {}) {
    Status status = validate(gains, Order);
    if (status == Status::kOk && (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0)) {
      status = Status::kInvalidSamplePeriod;
    }
    if (status == Status::kOk) status = validate(options.limits);
    if (status == Status::kOk && Order == 2 && options.reference_path == ReferencePath::kExact) {
      status = Status::kInvalidOrder;  // the exact reference path exists for order 1 only
    }
    if (status == Status::kOk && options.reference_path == ReferencePath::kExact &&
        !(internal::is_finite(options.reference_gains.kpr) && internal::is_finite(options.reference_gains.kdr))) {
      status = Status::kInvalidGain;
    }
    if (status == Status::kOk) status = check_coefficients(gains, sample_period_s, options);
    if (status != Status::kOk) return status;
    set_coefficients(gains, sample_period_s, options);
    this->reset_output(options.limits, sample_period_s);
    anti_windup_ = options.anti_windup;
    yf_ = T(0);
    dyf_ = T(0);
    rf_ = T(0);
    integral_ = T(0);
    r_last_ = T(0);
    e_prev_ = T(0);
    resume_ = false;
    return Status::kOk;
  }

  /// From an ADRC design through the paper's equivalence formulas.
  [[nodiscard]] constexpr Status configure(const AdrcDesign& design, double sample_period_s,
                                           PidfOptions<T> options = {}) {
    if (design.order != Order) return Status::kInvalidOrder;
    const Status status = validate(design, sample_period_s);
    if (status != Status::kOk) return status;
    if (options.reference_path == ReferencePath::kExact) options.reference_gains = exact_reference_path(design);
    return configure(pidf_equivalent(design), sample_period_s, options);
  }

  /// New gains at run time; the integrator absorbs the change of the
  /// proportional and derivative terms at the last reference and filter
  /// state, so the command does not jump
  /// (in steady state the next command equals the last one).
  [[nodiscard]] constexpr Status retune(const PidfGains& gains, double sample_period_s) {
    Status status = validate(gains, Order);
    if (status == Status::kOk && (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0)) {
      status = Status::kInvalidSamplePeriod;
    }
    PidfOptions<T> options;
    options.reference_path = exact_reference_ ? ReferencePath::kExact : ReferencePath::kSetpointWeight;
    options.reference_gains = {static_cast<double>(kpr_), static_cast<double>(kdr_)};
    if (status == Status::kOk) status = check_coefficients(gains, sample_period_s, options);
    if (status != Status::kOk) return status;
    const T p_old = proportional(r_last_) - derivative();
    set_coefficients(gains, sample_period_s, options);
    this->change_sample_period(sample_period_s);
    integral_ += p_old - (proportional(r_last_) - derivative());
    return Status::kOk;
  }

 private:
  /// One tick after the input check (Base::step; see Adrc::step for the contract).
  template <bool kFeedForward>
  constexpr T step_impl(T r, T y, T u_ff) {
    filter(y);
    r_last_ = r;
    if (this->manual()) {
      (void)this->manual_command();
      rf_ = r;
      e_prev_ = r - yf_;
      resume_ = true;
      return u_applied_;
    }
    T error = r - yf_;
    if (exact_reference_) {
      rf_ += fb_ * (r - rf_);
      error = rf_ - yf_;
    }
    const T di = ki_h_half_ * (error + e_prev_);
    e_prev_ = error;
    if (resume_) {  // first automatic tick after manual: continue from the manual command
      integral_ = u_applied_ - proportional(r) + derivative() - di;
      resume_ = false;
    }
    integral_ += di;
    T u = proportional(r) + integral_ - derivative();
    if constexpr (kFeedForward) u += u_ff;
    if (!internal::finite_sample(u)) {
      // T overflowed: hold the command, restart the filter from y and continue
      // from the held command as after manual mode.
      yf_ = y;
      dyf_ = T(0);
      rf_ = r;
      e_prev_ = r - y;
      resume_ = true;
      return this->hold();
    }
    const T u_lim = this->apply(u);
    if (anti_windup_ == AntiWindup::kTracking) integral_ += u_lim - u;
    return u_lim;
  }

 public:

  /// The command really applied last tick (external limit); with tracking
  /// anti-windup the integrator follows it.
  constexpr void set_applied_command(T u_applied) {
    const T before = u_applied_;
    if (this->accept_applied(u_applied) && anti_windup_ == AntiWindup::kTracking) integral_ += u_applied - before;
  }

  // Manual mode (Base::set_manual, set_automatic): step() applies the manual
  // command and keeps filtering y; the first automatic tick presets the
  // integrator so that the command continues from the manual one.

  [[nodiscard]] constexpr T filtered_measurement() const { return yf_; }
  [[nodiscard]] constexpr T filtered_derivative() const { return dyf_; }
  [[nodiscard]] constexpr T integral() const { return integral_; }

 private:
  /// kCoefficientOverflow when a coefficient is not finite in T or h rounds
  /// to 0 in T (gains or sample periods far outside any practical range,
  /// e.g. kp b > 3.4e38 or h < 1.4e-45 s in float).
  static constexpr Status check_coefficients(const PidfGains& gains, double h, const PidfOptions<T>& options) {
    Pidf probe;
    probe.set_coefficients(gains, h, options);
    using internal::finite_sample;
    bool ok = finite_sample(static_cast<T>(h)) && static_cast<T>(h) > T(0) && finite_sample(probe.kp_) &&
              finite_sample(probe.kpb_) && finite_sample(probe.ki_h_half_) && finite_sample(probe.kd_) &&
              finite_sample(probe.kpr_) && finite_sample(probe.kdr_) && finite_sample(probe.kdr_tf_) &&
              finite_sample(probe.fb_) && finite_sample(probe.ad01_) && finite_sample(probe.ad11_);
    for (T b : probe.bd_) ok = ok && finite_sample(b);
    return ok ? Status::kOk : Status::kCoefficientOverflow;
  }

  constexpr void set_coefficients(const PidfGains& g, double h, const PidfOptions<T>& options) {
    kp_ = static_cast<T>(g.kp);
    kpb_ = static_cast<T>(g.kp * g.b);
    ki_h_half_ = static_cast<T>(g.ki * h / 2.0);
    kd_ = static_cast<T>(g.kd);
    exact_reference_ = Order == 1 && options.reference_path == ReferencePath::kExact;
    kpr_ = static_cast<T>(options.reference_gains.kpr);
    kdr_tf_ = static_cast<T>(options.reference_gains.kdr / g.tf_s);
    kdr_ = static_cast<T>(options.reference_gains.kdr);
    if constexpr (Order == 1) {
      const FirstOrderFilter f = discretize_first_order(g.tf_s, h);
      fb_ = static_cast<T>(f.b);
    } else {
      const SecondOrderFilter f = discretize_second_order(g.tf_s, g.d, h);
      ad01_ = static_cast<T>(f.ad[0][1]);
      ad11_ = static_cast<T>(f.ad[1][1]);
      bd_ = {static_cast<T>(f.bd[0]), static_cast<T>(f.bd[1])};
    }
  }

  /// The filter in error form: the fixed point [yf, yf'] = [y, 0] holds
  /// exactly in any precision (a = 1 - b, ad00 = 1 - bd0, ad10 = -bd1), so the
  /// rounding of the coefficients cannot bias the filter's DC gain.
  constexpr void filter(T y) {
    const T e = y - yf_;
    if constexpr (Order == 1) {
      yf_ += fb_ * e;
    } else {
      const T yf = yf_ + bd_[0] * e + ad01_ * dyf_;
      dyf_ = ad11_ * dyf_ + bd_[1] * e;
      yf_ = yf;
    }
  }

  /// kd yf' (order 2; nothing to compute for order 1).
  [[nodiscard]] constexpr T derivative() const {
    if constexpr (Order == 2) return kd_ * dyf_;
    return T(0);
  }

  /// The non-integrating part of the command apart from the D term.
  [[nodiscard]] constexpr T proportional(T r) const {
    if (exact_reference_) return kpr_ * rf_ - kp_ * yf_ + kdr_tf_ * (r - rf_);
    return kpb_ * r - kp_ * yf_;
  }

  T yf_ = T(0);
  T dyf_ = T(0);       // yf' (order 2)
  T rf_ = T(0);        // filtered reference (order 1, exact reference path)
  T integral_ = T(0);  // ki int(e), units of u
  T r_last_ = T(0);    // reference of the last tick (bumpless re-tuning)
  T kp_ = T(0);
  T kpb_ = T(0);       // kp b
  T ki_h_half_ = T(0); // ki h / 2
  T e_prev_ = T(0);    // integrated error of the last tick (trapezoid)
  T kd_ = T(0);
  T kpr_ = T(0);
  T kdr_ = T(0);
  T kdr_tf_ = T(0);    // kdr / Tf
  T fb_ = T(1);             // order-1 filter: 1 - exp(-h/Tf)
  T ad01_ = T(0);           // order-2 filter: Ad[0][1], Ad[1][1], Bd
  T ad11_ = T(0);
  std::array<T, 2> bd_{};
  AntiWindup anti_windup_ = AntiWindup::kTracking;
  bool exact_reference_ = false;
  bool resume_ = false;  // set by manual mode: preset the integrator on the next automatic tick
};

using Pidf1f = Pidf<float, 1>;
using Pidf2f = Pidf<float, 2>;
using Pidf1d = Pidf<double, 1>;
using Pidf2d = Pidf<double, 2>;

}  // namespace adrc
