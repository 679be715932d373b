// adrc/adrc.hpp: discrete linear ADRC of order 1 and 2 in floating point
// (float for firmware, double for host tools), after Herbst's discrete form:
// exact ZOH integrator chain, current observer with all error poles at
// beta = exp(-wo h), the control law on the current estimate, so u(k)
// answers y(k) without a sample of delay. Equations: docs/controllers.md.
#pragma once

#include <array>
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace adrc {

/// Discrete ADRC. T is float or double; Order is 1 or 2.
///
/// Per tick: `u = ctrl.step(r, y)`; the returned command is limited and is
/// what the observer assumes was applied. All member functions are
/// allocation-free, exception-free and have constant run time; step() may be
/// called from an interrupt. Reconfiguration (configure, retune, set_limits)
/// must not run concurrently with step() (see docs/boards.md for the hand-off).
template <typename T, int Order>
class Adrc {
  static_assert(Order == 1 || Order == 2, "ADRC order must be 1 or 2");

 public:
  static constexpr int kOrder = Order;
  static constexpr int kStates = Order + 1;  ///< [y, (y'), f]
  using State = std::array<T, kStates>;

  /// Validates and applies a design for sample period h; resets the state.
  /// On an error nothing changes.
  [[nodiscard]] constexpr Status configure(const AdrcDesign& design, double sample_period_s,
                                           const OutputLimits<T>& limits = {}) {
    const Status status = check(design, sample_period_s, limits);
    if (status != Status::kOk) return status;
    set_coefficients(design, sample_period_s);
    limiter_ = internal::CommandLimiter<T>::make(limits, sample_period_s);
    state_ = State{};
    u_applied_ = T(0);
    fault_ = false;
    mode_ = Mode::kAutomatic;
    return Status::kOk;
  }

  /// Changes the design at run time without a jump of the command: the
  /// disturbance estimate is corrected for the new b0 (f' = f + (b0 - b0') u),
  /// so in steady state the next command equals the last one. On an error
  /// nothing changes.
  [[nodiscard]] constexpr Status retune(const AdrcDesign& design, double sample_period_s) {
    const Status status = validate(design, sample_period_s);
    if (status != Status::kOk) return status;
    const T b0_old = b0_;
    set_coefficients(design, sample_period_s);
    state_[kStates - 1] += (b0_old - b0_) * u_applied_;
    // The rate limit per tick depends on h: rebuild it from the stored rate.
    limiter_ = internal::CommandLimiter<T>::make(
        {limiter_.u_min, limiter_.u_max, rate_per_s()}, sample_period_s);
    return Status::kOk;
  }

  /// New output limits while running; the state is kept. On an error nothing changes.
  [[nodiscard]] constexpr Status set_limits(const OutputLimits<T>& limits) {
    const Status status = validate(limits);
    if (status != Status::kOk) return status;
    limiter_ = internal::CommandLimiter<T>::make(limits, static_cast<double>(h_));
    return Status::kOk;
  }

  /// One tick: reference r, measurement y, optional feed-forward u_ff (added
  /// to the command before limiting). Returns the applied command. A NaN or
  /// infinite input leaves the state untouched, raises fault() and returns
  /// the last applied command.
  constexpr T step(T r, T y) { return step_impl<false>(r, y, T(0)); }
  /// The same with a feed-forward term u_ff added to the command before limiting.
  constexpr T step(T r, T y, T u_ff) { return step_impl<true>(r, y, u_ff); }

 private:
  template <bool kFeedForward>
  constexpr T step_impl(T r, T y, T u_ff) {
    if (!(kFeedForward ? internal::finite_samples(r, y, u_ff) : internal::finite_samples(r, y))) {
      fault_ = true;
      return u_applied_;
    }
    if (mode_ == Mode::kManual) {
      preset(y, u_applied_);
      return u_applied_;
    }
    observe(y);
    T u = kr_ * (r - state_[0]) - k_f_ * state_[kStates - 1];
    if constexpr (kFeedForward) u += u_ff;
    if constexpr (Order == 2) u -= k_d_ * state_[1];
    u_applied_ = limiter_.apply(u, u_applied_);
    return u_applied_;
  }

 public:

  /// Tells the controller the command really applied last tick, when a limit
  /// outside it (actuator saturation, a downstream clamp) changed it. Call
  /// between step() calls; the observer uses it in the next step.
  constexpr void set_applied_command(T u_applied) {
    if (internal::finite_sample(u_applied)) u_applied_ = u_applied;
    else fault_ = true;
  }

  /// Manual mode: from now on step() applies u_manual (magnitude-limited) and
  /// presets the observer to [y, (0), -b0 u] so that the return to automatic
  /// continues from the manual command.
  constexpr void set_manual(T u_manual) {
    if (!internal::finite_sample(u_manual)) { fault_ = true; return; }
    mode_ = Mode::kManual;
    u_applied_ = limiter_.clamp(u_manual);
  }
  constexpr void set_automatic() { mode_ = Mode::kAutomatic; }
  [[nodiscard]] constexpr Mode mode() const { return mode_; }

  /// Presets the observer for a bumpless start at measurement y0 with command u0.
  constexpr void preset(T y0, T u0) {
    state_ = State{};
    state_[0] = y0;
    state_[kStates - 1] = -b0_ * u0;
    u_applied_ = u0;
  }

  /// True after a NaN or infinite input; stays set until clear_fault().
  [[nodiscard]] constexpr bool fault() const { return fault_; }
  constexpr void clear_fault() { fault_ = false; }

  [[nodiscard]] constexpr const State& state() const { return state_; }
  [[nodiscard]] constexpr T applied_command() const { return u_applied_; }

 private:
  static constexpr Status check(const AdrcDesign& design, double h, const OutputLimits<T>& limits) {
    if (design.order != Order) return Status::kInvalidOrder;
    const Status status = validate(design, h);
    if (status != Status::kOk) return status;
    return validate(limits);
  }

  constexpr void set_coefficients(const AdrcDesign& design, double h) {
    const AdrcGains gains = adrc_gains(design);
    const DiscreteObserver obs = discrete_observer(design, h);
    h_ = static_cast<T>(h);
    b0_ = static_cast<T>(design.b0);
    for (int i = 0; i < kStates; ++i) l_[i] = static_cast<T>(obs.observer_gains[static_cast<unsigned>(i)]);
    if constexpr (Order == 1) {
      gam_[0] = static_cast<T>(design.b0 * h);
    } else {
      h2_ = static_cast<T>(h * h / 2.0);
      gam_[0] = static_cast<T>(design.b0 * h * h / 2.0);
      gam_[1] = static_cast<T>(design.b0 * h);
      k_d_ = static_cast<T>(gains.k_d / design.b0);
    }
    kr_ = static_cast<T>(gains.k_p / design.b0);
    k_f_ = static_cast<T>(1.0 / design.b0);
  }

  [[nodiscard]] constexpr T rate_per_s() const {
    return limiter_.rate_limited ? static_cast<T>(static_cast<double>(limiter_.max_step) / static_cast<double>(h_))
                                 : std::numeric_limits<T>::infinity();
  }

  /// Current observer: predict with the applied command, correct with y(k).
  constexpr void observe(T y) {
    State& x = state_;
    if constexpr (Order == 1) {
      const T p0 = x[0] + h_ * x[1] + gam_[0] * u_applied_;
      const T e = y - p0;
      x[0] = p0 + l_[0] * e;
      x[1] = x[1] + l_[1] * e;
    } else {
      const T p0 = x[0] + h_ * x[1] + h2_ * x[2] + gam_[0] * u_applied_;
      const T p1 = x[1] + h_ * x[2] + gam_[1] * u_applied_;
      const T e = y - p0;
      x[0] = p0 + l_[0] * e;
      x[1] = p1 + l_[1] * e;
      x[2] = x[2] + l_[2] * e;
    }
  }

  State state_{};
  T u_applied_ = T(0);
  // Coefficients (set by configure): model, observer, control law.
  T h_ = T(0);
  T h2_ = T(0);                  // h^2/2 (order 2)
  std::array<T, Order> gam_{};   // ZOH input vector without its zero last entry
  std::array<T, kStates> l_{};   // discrete observer gains
  T b0_ = T(1);
  T kr_ = T(0);                  // KP / b0
  T k_d_ = T(0);                 // KD / b0 (order 2)
  T k_f_ = T(0);                 // 1 / b0
  internal::CommandLimiter<T> limiter_{};
  Mode mode_ = Mode::kAutomatic;
  bool fault_ = false;
};

using Adrc1f = Adrc<float, 1>;
using Adrc2f = Adrc<float, 2>;
using Adrc1d = Adrc<double, 1>;
using Adrc2d = Adrc<double, 2>;

}  // namespace adrc
