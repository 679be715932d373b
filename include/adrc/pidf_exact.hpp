// adrc/pidf_exact.hpp: the exact discrete PI equivalent of the order-1
// discrete ADRC ("pidf-exact"): a PI with a first-order measurement filter
// and a backward-rectangle integrator whose response to y, to r and, with
// limits active, to the applied command equals the ADRC's to rounding.
//
//   yf(k) = p yf(k-1) + (1 - p) y(k) + gf v(k-1)
//   I(k)  = I(k-1) - kid h yf(k) + gi v(k-1)
//   u(k)  = kr r(k) - kpd yf(k) + I(k) (+ u_ff),   u_a(k) = limits(u(k))
//   v(k)  = u_a(k) + kpd yf(k) - I(k)        (= kr r(k) while no limit acts)
//
// with p = beta^2 (1 - KP h), kpd, kid of docs/theory.md section 9, kr = KP/b0,
// gf = b0 h beta^2 (1 - p) / (1 - beta^2), gi = (1 - beta) / (1 + beta).
// v feeds the reference and the applied command into both states; with
// gf = gi = 0 and I fed ki h r instead, this is the set-point-weight PI.
// Derivation (sympy): sim/experiments/exact_discrete_pidf.py.
#pragma once

#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace adrc {

/// Gains of the exact discrete PI of an order-1 design at sample period h.
struct ExactDiscretePi {
  double p = 0.0;    ///< filter pole beta^2 (1 - KP h)
  double kpd = 0.0;  ///< proportional gain on yf
  double kid = 0.0;  ///< integral gain, per second
  double kr = 0.0;   ///< reference feedthrough KP / b0
  double gf = 0.0;   ///< feed of v into the filter state
  double gi = 0.0;   ///< feed of v into the integrator
  double t11 = 0.0;  ///< yf = t11 xh1 (map from the ADRC's observer state)
  double t21 = 0.0;  ///< I = t21 xh1 - xh2 / b0
};

/// The exact discrete PI (formulas.md-style closed forms, checked against
/// the ADRC in tests/runtime/pidf_exact_test.cpp). Order-1 designs only.
[[nodiscard]] constexpr ExactDiscretePi exact_discrete_pi(const AdrcDesign& design, double sample_period_s) {
  const double h = sample_period_s, b0 = design.b0;
  const double kp = adrc_gains(design).k_p;
  const DiscreteObserver obs = discrete_observer(design, h);
  const double beta = obs.beta;
  const double one_minus_beta = -internal::cexpm1(-adrc_gains(design).wo_rad_s * h);
  const double one_minus_beta2 = one_minus_beta * (1.0 + beta);
  ExactDiscretePi e;
  e.p = beta * beta * (1.0 - kp * h);
  const double one_minus_p = one_minus_beta2 + beta * beta * kp * h;
  e.kpd = one_minus_beta * (one_minus_beta + 2.0 * beta * kp * h) / (b0 * h * one_minus_p);
  e.kid = kp * one_minus_beta * one_minus_beta / (b0 * h * one_minus_p);
  e.kr = kp / b0;
  e.gf = b0 * h * beta * beta * one_minus_p / one_minus_beta2;
  e.gi = one_minus_beta / (1.0 + beta);
  e.t11 = one_minus_p / one_minus_beta2;
  e.t21 = one_minus_beta * (1.0 - kp * h) / (b0 * h * (1.0 + beta));
  return e;
}

/// The exact discrete PI as a runtime controller (float or double); same
/// calling rules as Adrc. Its states are the PI's filtered measurement and
/// integrator, not the observer's.
template <typename T>
class PidfExact1 {
 public:
  [[nodiscard]] constexpr Status configure(const AdrcDesign& design, double sample_period_s,
                                           const OutputLimits<T>& limits = {}) {
    Status status = design.order == 1 ? validate(design, sample_period_s) : Status::kInvalidOrder;
    if (status == Status::kOk) status = validate(limits);
    if (status != Status::kOk) return status;
    const ExactDiscretePi e = exact_discrete_pi(design, sample_period_s);
    one_minus_p_ = static_cast<T>(1.0 - e.p);
    gf_ = static_cast<T>(e.gf);
    kid_h_ = static_cast<T>(e.kid * sample_period_s);
    kpd_ = static_cast<T>(e.kpd);
    kr_ = static_cast<T>(e.kr);
    gi_ = static_cast<T>(e.gi);
    t11_ = static_cast<T>(e.t11);
    t21_ = static_cast<T>(e.t21);
    limiter_ = internal::CommandLimiter<T>::make(limits, sample_period_s);
    yf_ = integral_ = v_ = u_applied_ = T(0);
    mode_ = Mode::kAutomatic;
    fault_ = false;
    return Status::kOk;
  }

  /// One tick; see Adrc::step for the contract.
  constexpr T step(T r, T y, T u_ff = T(0)) {
    if (!internal::finite_samples(r, y, u_ff)) {
      fault_ = true;
      return u_applied_;
    }
    if (mode_ == Mode::kManual) {
      // The ADRC's preset [y, -b0 u] in PI coordinates.
      yf_ = t11_ * y;
      integral_ = t21_ * y + u_applied_;
      v_ = u_applied_ + kpd_ * yf_ - integral_;
      return u_applied_;
    }
    yf_ += one_minus_p_ * (y - yf_) + gf_ * v_;
    integral_ += gi_ * v_ - kid_h_ * yf_;
    const T u = kr_ * r - kpd_ * yf_ + integral_ + u_ff;
    u_applied_ = limiter_.apply(u, u_applied_);
    v_ = u_applied_ + kpd_ * yf_ - integral_;
    return u_applied_;
  }

  /// The command really applied last tick (external limit).
  constexpr void set_applied_command(T u_applied) {
    if (!internal::finite_sample(u_applied)) { fault_ = true; return; }
    v_ += u_applied - u_applied_;
    u_applied_ = u_applied;
  }
  constexpr void set_manual(T u_manual) {
    if (!internal::finite_sample(u_manual)) { fault_ = true; return; }
    mode_ = Mode::kManual;
    u_applied_ = limiter_.clamp(u_manual);
  }
  constexpr void set_automatic() { mode_ = Mode::kAutomatic; }
  [[nodiscard]] constexpr bool fault() const { return fault_; }
  constexpr void clear_fault() { fault_ = false; }
  [[nodiscard]] constexpr T filtered_measurement() const { return yf_; }
  [[nodiscard]] constexpr T integral() const { return integral_; }
  [[nodiscard]] constexpr T applied_command() const { return u_applied_; }

 private:
  T yf_ = T(0);
  T integral_ = T(0);
  T v_ = T(0);  // u_a + kpd yf - I of the last tick
  T u_applied_ = T(0);
  T one_minus_p_ = T(0);
  T gf_ = T(0);
  T kid_h_ = T(0);
  T kpd_ = T(0);
  T kr_ = T(0);
  T gi_ = T(0);
  T t11_ = T(0);
  T t21_ = T(0);
  internal::CommandLimiter<T> limiter_{};
  Mode mode_ = Mode::kAutomatic;
  bool fault_ = false;
};

}  // namespace adrc
