// adrc/adrc.hpp: discrete linear ADRC of order 1 and 2 in floating point
// (float for firmware, double for host tools), after Herbst's discrete form:
// exact ZOH integrator chain, current observer with all error poles at
// beta = exp(-wo h), the control law on the current estimate, so u(k)
// answers y(k) without a sample of delay. Equations: docs/controllers.md.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>

#include "adrc/internal/float_controller.hpp"
#include "adrc/internal/vfp_block.hpp"
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace adrc {

namespace internal {

/// What Adrc::step() reads besides the output stage, in load order (one
/// load_block on a Cortex-M4F): the state, the model's coefficients, the
/// observer gains and the law u = kr (r - x0) - kd x1 - kf f (order 2 keeps
/// kd and kf apart, in AdrcRest, for want of registers).
template <typename T, int Order>
struct AdrcBlock;

template <typename T>
struct AdrcBlock<T, 1> {
  std::array<T, 2> x{};    ///< [y, f]
  T h = T(0);              ///< sample period, s
  std::array<T, 1> gam{};  ///< ZOH input vector without its zero last entry: b0 h
  std::array<T, 2> l{};    ///< discrete observer gains
  T kr = T(0);             ///< KP / b0
  T kf = T(0);             ///< 1 / b0
};

template <typename T>
struct AdrcBlock<T, 2> {
  std::array<T, 3> x{};    ///< [y, y', f]
  T h = T(0);
  T h2 = T(0);             ///< h^2 / 2
  std::array<T, 2> gam{};  ///< b0 h^2 / 2, b0 h
  std::array<T, 3> l{};
  T kr = T(0);
};

/// The rest of order 2's law (order 1 has none).
template <typename T, int Order>
struct AdrcRest {};

template <typename T>
struct AdrcRest<T, 2> {
  T kd = T(0);  ///< KD / b0
  T kf = T(0);  ///< 1 / b0
};

}  // namespace internal

/// Discrete ADRC. T is float or double; Order is 1 or 2.
///
/// Per tick: `u = ctrl.step(r, y)`; the returned command is limited and is
/// what the observer assumes was applied. All member functions are
/// allocation-free, exception-free and have constant run time; step() may be
/// called from an interrupt. Reconfiguration (configure, retune, set_limits)
/// must not run concurrently with step() (see docs/boards.md for the hand-off).
template <typename T, int Order>
class Adrc : public internal::FloatController<Adrc<T, Order>, T> {
  static_assert(Order == 1 || Order == 2, "ADRC order must be 1 or 2");
  using Base = internal::FloatController<Adrc<T, Order>, T>;
  friend Base;
  static constexpr bool kChecksItsInputs = true;  // see internal::FloatController
  using Base::out_;
  using Block = internal::AdrcBlock<T, Order>;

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
    this->reset_output(limits, sample_period_s);
    blk_.x = State{};
    return Status::kOk;
  }

  /// Changes the design at run time without a jump of the command: the
  /// disturbance estimate is corrected for the new b0 (f' = f + (b0 - b0') u),
  /// so in steady state the next command equals the last one. On an error
  /// nothing changes.
  [[nodiscard]] constexpr Status retune(const AdrcDesign& design, double sample_period_s) {
    const Status status = check_design(design, sample_period_s);
    if (status != Status::kOk) return status;
    const T b0_old = b0_;
    set_coefficients(design, sample_period_s);
    blk_.x[kStates - 1] += (b0_old - b0_) * out_.u_applied;
    this->change_sample_period(sample_period_s);
    return Status::kOk;
  }

 private:
  /// One tick (Base::step): observer, control law, limits. The new state is
  /// kept only when the command comes out finite. Every state enters the
  /// command with a non-zero weight (kr, k_d, k_f), so a finite command
  /// means a finite state, and one check covers both a NaN or infinite input
  /// and an overflow of T: then the state is untouched (bad input) or
  /// restarted from y (overflow), fault() is raised and the command held.
  template <bool kFeedForward>
  constexpr T step_impl(T r, T y, T u_ff) {
    // The tick's state and command, on one load of each block (Base: the fast path).
    const auto& out = this->load_output();
    const auto& b = internal::load_block<5, T>(blk_);
    const State x = observed(b, out.u_applied, y);
    const T u = command<kFeedForward>(b, x, r, u_ff);
    if (Base::inside_gate(u, out)) {
      commit(x);
      out_.u_applied = u;
      return u;
    }
    if (this->manual()) {
      if (!finite_inputs<kFeedForward>(r, y, u_ff)) return this->reject();
      preset(y, this->manual_command());
      return out_.u_applied;
    }
    if (!internal::finite_sample(u)) {
      if (!finite_inputs<kFeedForward>(r, y, u_ff)) return this->reject();
      preset(y, this->hold());  // T overflowed: hold the command, restart the observer from y
      return out_.u_applied;
    }
    commit(x);
    return this->apply(u);
  }

  /// The law on the new state x; b is blk_ or its loaded copy.
  template <bool kFeedForward>
  constexpr T command(const Block& b, const State& x, T r, T u_ff) const {
    T u = b.kr * (r - x[0]) - kf_of(b) * x[kStates - 1];
    if constexpr (kFeedForward) u += u_ff;
    if constexpr (Order == 2) u -= rest_.kd * x[1];
    return u;
  }

  constexpr void commit(const State& x) {
    for (unsigned i = 0; i < unsigned{kStates}; ++i) blk_.x[i] = x[i];  // element-wise: stays in registers
  }

  template <bool kFeedForward>
  static constexpr bool finite_inputs(T r, T y, T u_ff) {
    if constexpr (kFeedForward) return internal::finite_samples(r, y, u_ff);
    return internal::finite_samples(r, y);
  }

 public:

  /// Tells the controller the command really applied last tick, when a limit
  /// outside it (actuator saturation, a downstream clamp) changed it. Call
  /// between step() calls; the observer uses it in the next step.
  constexpr void set_applied_command(T u_applied) { (void)this->accept_applied(u_applied); }

  // Manual mode (Base::set_manual, set_automatic): step() applies the manual
  // command and presets the observer to [y, (0), -b0 u] each tick.

  /// Presets the observer for a bumpless start at measurement y0 with command
  /// u0. A NaN or infinite argument raises fault() and changes nothing.
  constexpr void preset(T y0, T u0) {
    if (!internal::finite_sample(y0) || !internal::finite_sample(u0)) {
      this->raise_fault();
      return;
    }
    State x{};
    x[0] = y0;
    x[kStates - 1] = -b0_ * u0;
    commit(x);  // element-wise: no memset on the Cortex-M0+
    out_.u_applied = u0;
  }

  [[nodiscard]] constexpr const State& state() const { return blk_.x; }

 private:
  static constexpr Status check(const AdrcDesign& design, double h, const OutputLimits<T>& limits) {
    const Status status = check_design(design, h);
    if (status != Status::kOk) return status;
    return validate(limits);
  }

  /// The design for this order, and its coefficients finite in T with h and
  /// b0 not rounded to 0 (kCoefficientOverflow: designs far outside any
  /// practical range, e.g. |b0| < 3e-39 or h < 1.4e-45 s in float).
  static constexpr Status check_design(const AdrcDesign& design, double h) {
    if (design.order != Order) return Status::kInvalidOrder;
    const Status status = validate(design, h);
    if (status != Status::kOk) return status;
    Adrc probe;
    probe.set_coefficients(design, h);
    using internal::finite_sample;
    bool ok = finite_sample(static_cast<T>(h)) && static_cast<T>(h) > T(0) && finite_sample(probe.b0_) &&
              probe.b0_ != T(0) && finite_sample(probe.blk_.kr) && finite_sample(probe.kf_of(probe.blk_));
    if constexpr (Order == 2) ok = ok && finite_sample(probe.blk_.h2) && finite_sample(probe.rest_.kd);
    for (T g : probe.blk_.gam) ok = ok && finite_sample(g);
    for (T l : probe.blk_.l) ok = ok && finite_sample(l);
    return ok ? Status::kOk : Status::kCoefficientOverflow;
  }

  constexpr void set_coefficients(const AdrcDesign& design, double h) {
    const AdrcGains gains = adrc_gains(design);
    const DiscreteObserver obs = discrete_observer(design, h);
    b0_ = static_cast<T>(design.b0);
    blk_.h = static_cast<T>(h);
    for (unsigned i = 0; i < unsigned{kStates}; ++i) blk_.l[i] = static_cast<T>(obs.observer_gains[i]);
    if constexpr (Order == 1) {
      blk_.gam[0] = static_cast<T>(design.b0 * h);
      blk_.kf = static_cast<T>(1.0 / design.b0);
    } else {
      blk_.h2 = static_cast<T>(h * h / 2.0);
      blk_.gam[0] = static_cast<T>(design.b0 * h * h / 2.0);
      blk_.gam[1] = static_cast<T>(design.b0 * h);
      rest_.kd = static_cast<T>(gains.k_d / design.b0);
      rest_.kf = static_cast<T>(1.0 / design.b0);
    }
    blk_.kr = static_cast<T>(gains.k_p / design.b0);
  }

  /// Current observer: predict with the applied command u, correct with
  /// y(k). Returns the new state (step_impl keeps it if the command is finite).
  [[nodiscard]] static constexpr State observed(const Block& b, T u, T y) {
    State x = b.x;
    if constexpr (Order == 1) {
      const T p0 = x[0] + b.h * x[1] + b.gam[0] * u;
      const T e = y - p0;
      x[0] = p0 + b.l[0] * e;
      x[1] = x[1] + b.l[1] * e;
    } else {
      const T p0 = x[0] + b.h * x[1] + b.h2 * x[2] + b.gam[0] * u;
      const T p1 = x[1] + b.h * x[2] + b.gam[1] * u;
      const T e = y - p0;
      x[0] = p0 + b.l[0] * e;
      x[1] = p1 + b.l[1] * e;
      x[2] = x[2] + b.l[2] * e;
    }
    return x;
  }

  /// 1 / b0: in the block for order 1, in rest_ for order 2.
  constexpr T kf_of(const Block& b) const {
    if constexpr (Order == 1) return b.kf;
    else return rest_.kf;
  }

  Block blk_{};  // state and coefficients (set by configure), in load order
  internal::AdrcRest<T, Order> rest_{};  // order 2's kd and kf (order 1 keeps kf in blk_)
  T b0_ = T(1);
};

using Adrc1f = Adrc<float, 1>;
using Adrc2f = Adrc<float, 2>;
using Adrc1d = Adrc<double, 1>;
using Adrc2d = Adrc<double, 2>;

}  // namespace adrc
