// adrc/adrc.hpp: discrete linear ADRC of order 1 and 2 in floating point
// (float for firmware, double for host tools), after Herbst's discrete form:
// exact ZOH integrator chain, current observer with all error poles at
// beta = exp(-wo h), the control law on the current estimate, so u(k)
// answers y(k) without a sample of delay. Equations: docs/controllers.md.
//
// Numerics (docs/controllers.md, "Keeping the digits"): the estimate of y is
// held as its deviation z = x1 - y(k) from the last measurement, and the
// integrating states (f, and y' for order 2) are summed with compensation
// (Kahan: the rounding error of each update is carried into the next), so
// that the small per-tick increments of fast sample rates are not rounded
// away. Float then follows double to about 1e-7 |r| down to wo h = 1e-4.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "adrc/internal/command_history.hpp"
#include "adrc/internal/float_controller.hpp"
#include "adrc/internal/vfp_block.hpp"
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"
#include "adrc/units.hpp"

namespace adrc {

/// The coefficients step() multiplies with, in the order it loads them: the
/// end of the controller's block (internal::AdrcBlock), so that apply()
/// installs them with one copy. Order 1:
template <typename T, int Order>
struct AdrcLaw;
template <typename T>
struct AdrcLaw<T, 1> {
  T b0_h = T(0);                    ///< ZOH input gain b0 h (of u + w)
  T observer_gain_w = T(0);         ///< observer gain of w = f / b0: L2 / b0
  T beta2 = T(0);                   ///< 1 - L1 = beta^2, beta = exp(-wo h): z = beta^2 (p - y)
  T kr = T(0);                      ///< KP / b0
};
/// Order 2.
template <typename T>
struct AdrcLaw<T, 2> {
  T h = T(0);                       ///< of y' into y: h
  T b0_h2_half = T(0);              ///< b0 h^2 / 2 (of u + w into y)
  T b0_h = T(0);                    ///< b0 h (into y')
  T beta3 = T(0);                   ///< 1 - L1 = beta^3
  T observer_gain_v = T(0);         ///< observer gain of y': L2
  T observer_gain_w = T(0);         ///< observer gain of w: L3 / b0
  T kr = T(0);                      ///< KP / b0
  T kd = T(0);                      ///< KD / b0, seconds
};

namespace internal {

/// What Adrc::step() reads besides the gate, in load order (one load_block
/// with the gate on a Cortex-M4F): the estimate [z, y_prev, (y', its error),
/// w, its error] with w = f / b0 the disturbance in units of the command, the
/// model's input s, then the law (AdrcLaw: the model's coefficients, the
/// observer gains and the law u = kr (r - y - z) (- kd y') - w).
template <typename T, int Order>
struct AdrcBlock;

template <typename T>
struct AdrcBlock<T, 1> {
  T z = T(0);                ///< x1 - y(k): the estimate of y as a deviation from the last measurement
  T y_prev = T(0);           ///< y(k), the measurement the deviation is taken from
  Compensated<T> w{};        ///< the disturbance estimate f / b0, units of u
  T s = T(0);                ///< the model's input: the last applied command less its u_ff, plus w
  AdrcLaw<T, 1> law{};
};

template <typename T>
struct AdrcBlock<T, 2> {
  T z = T(0);
  T y_prev = T(0);
  Compensated<T> v{};        ///< the estimate of y'
  Compensated<T> w{};
  T s = T(0);
  AdrcLaw<T, 2> law{};
};

/// The dynamic part of the block, as one tick computes it.
template <typename T, int Order>
struct AdrcEstimate {
  T z = T(0);
  T y_prev = T(0);
  Compensated<T> w{};
};

template <typename T>
struct AdrcEstimate<T, 2> {
  T z = T(0);
  T y_prev = T(0);
  Compensated<T> v{};
  Compensated<T> w{};
};

}  // namespace internal

/// A float (or double) ADRC's coefficient set, from Adrc<T, Order>::design():
/// what configure() and apply() install, computed in double once (in main,
/// or at compile time: design() is constexpr). Trivially copyable; not meant
/// to be edited (apply() trusts a set whose status is kOk). Each part is a
/// copy of what the controller holds.
template <typename T, int Order>
struct AdrcCoefficients {
  AdrcLaw<T, Order> law{};
  T sample_period_s = T(0);
  TickLimits<T> limits{};
  T b0 = T(1);
};

/// A delay-aware ADRC's coefficient set: the ADRC's set and the delay d in
/// samples that its observer compensates (one type for every capacity: a set
/// moves between controllers whose capacity holds its d).
template <typename T, int Order>
struct DelayAwareAdrcCoefficients {
  AdrcCoefficients<T, Order> adrc{};
  std::uint16_t delay_samples = 0;
};

/// Discrete ADRC. T is float or double; Order is 1 or 2; DelayCapacity the
/// largest dead-time compensation in samples (0: none, the plain ADRC; use
/// the aliases Adrc<T, Order> and DelayAwareAdrc<T, Order, Capacity>).
///
/// With delay compensation d (DelayAwareAdrc) the observer's prediction is
/// driven by the command of d ticks before the last, u(k-1-d), instead of
/// u(k-1): the observer of the model y^(n) = f + b0 u(t - d h), the
/// "delayed-input ESO", so the dead time is no longer estimated as a
/// disturbance (docs/theory.md, "Delay-aware ADRC"). The history of commands
/// lies in the object (4 or 8 bytes per sample of capacity, plus 4); the
/// tick stays O(1); preset() and configure() fill the history, O(capacity).
///
/// Per tick: `u = ctrl.step(r, y)` or `ctrl.step(r, y, u_ff)`; the returned
/// command is limited, and the observer assumes it was applied (less u_ff,
/// a known input outside the loop). All member functions are
/// allocation-free, exception-free and have constant run time; step() may be
/// called from an interrupt. Reconfiguration (configure, retune, set_limits)
/// must not run concurrently with step() (see docs/boards.md for the hand-off).
template <typename T, int Order, std::size_t DelayCapacity>
class BasicAdrc : public internal::FloatController<BasicAdrc<T, Order, DelayCapacity>, T, internal::AdrcBlock<T, Order>>,
                  private internal::CommandHistory<T, DelayCapacity> {
  static_assert(Order == 1 || Order == 2, "ADRC order must be 1 or 2");
  using Base = internal::FloatController<BasicAdrc<T, Order, DelayCapacity>, T, internal::AdrcBlock<T, Order>>;
  using History = internal::CommandHistory<T, DelayCapacity>;
  static constexpr bool kDelayed = DelayCapacity > 0;
  friend Base;
  static constexpr bool kChecksItsInputs = true;  // see internal::FloatController
  using Base::out_;
  using Base::fast_;
  using Block = internal::AdrcBlock<T, Order>;

 public:
  static constexpr int kOrder = Order;
  static constexpr int kStates = Order + 1;  ///< [y, (y'), f]
  using State = std::array<T, kStates>;
  using Estimate = internal::AdrcEstimate<T, Order>;

  static constexpr std::size_t kDelayCapacity = DelayCapacity;
  using Coefficients =
      std::conditional_t<kDelayed, DelayAwareAdrcCoefficients<T, Order>, AdrcCoefficients<T, Order>>;

  /// Designs the coefficient set for sample period h and the limits, in
  /// double (constexpr: a set computed at compile time costs no double code
  /// in the firmware). Status as configure() would return it. A delay
  /// compensation above the capacity (any d > 0 for the plain ADRC) or below
  /// 0 is refused with kInvalidDelayCompensation.
  [[nodiscard]] static constexpr Designed<Coefficients> design(const AdrcDesign& design, Seconds sample_period,
                                                               const OutputLimits<T>& limits = {},
                                                               DelayCompensation delay = {}) {
    const double h = sample_period.value();
    Designed<Coefficients> out;
    out.status = validate_for_order(design, sample_period, Order);  // the design, the delay, then the limits
    if (out.status != Status::kOk) return out;
    if (delay.samples < 0 || static_cast<std::size_t>(delay.samples) > DelayCapacity) {
      out.status = Status::kInvalidDelayCompensation;
      return out;
    }
    AdrcCoefficients<T, Order>& c = plain(out.coefficients);
    c = coefficients_for(design, h);
    if (!fits(c, design)) {
      out.status = Status::kCoefficientOverflow;
      return out;
    }
    const Designed<TickLimits<T>> lim = design_tick_limits(limits, h);
    out.status = lim.status;
    c.limits = lim.coefficients;
    if constexpr (kDelayed) out.coefficients.delay_samples = static_cast<std::uint16_t>(delay.samples);
    return out;
  }

  /// Validates and applies a design for sample period h; resets the state.
  /// On an error nothing changes. design() + configure(set).
  [[nodiscard]] constexpr Status configure(const AdrcDesign& design, Seconds sample_period,
                                           const OutputLimits<T>& limits = {}) {
    return configure(BasicAdrc::design(design, sample_period, limits));
  }

  /// Installs a coefficient set and resets the state (start-up: a set
  /// designed at compile time). On an error (the set's status, or a delay
  /// above the capacity) nothing changes.
  [[nodiscard]] constexpr Status configure(const Designed<Coefficients>& set) {
    const Status st = accepts(set);
    if (st != Status::kOk) return st;
    const AdrcCoefficients<T, Order>& c = plain(set.coefficients);
    install(c);
    this->reset_output(c.limits, c.sample_period_s);
    commit(Estimate{});
    fast_.blk.s = out_.u_applied;  // w = 0
    if constexpr (kDelayed) {
      History::fill(out_.u_applied);  // the plant at rest under the (limited) zero command
      History::set_delay(set.coefficients.delay_samples);
    }
    r_last_ = T(0);
    return Status::kOk;
  }

  /// Installs a new coefficient set at run time without a jump of the
  /// command, at any time (in a transient too), in O(1) and without double
  /// arithmetic: the disturbance estimate is preset so that the new law
  /// gives, at the last reference and the current estimate, the command the
  /// old one gave (less u_ff: bumpless with feed-forward too). The same rule
  /// as Q15Adrc::retune (docs/controllers.md). The set's limits and sample
  /// period replace the old ones; the mode is kept. On an error (the set's
  /// status) nothing changes.
  [[nodiscard]] constexpr Status apply(const Designed<Coefficients>& set) {
    const Status st = accepts(set);
    if (st != Status::kOk) return st;
    // The law's error term at the last reference and the current estimate,
    // and the last command less u_ff (s - w without delay; with it, s - w is
    // the command of d ticks ago and the last one is the history's newest).
    const T e = (r_last_ - fast_.blk.y_prev) - fast_.blk.z;
    T u_law = fast_.blk.s - fast_.blk.w.value;
    if constexpr (kDelayed) {
      if (History::delay() != 0) u_law = History::newest();
    }
    const AdrcCoefficients<T, Order>& c = plain(set.coefficients);
    install(c);
    this->install_output(c.limits, c.sample_period_s);
    fast_.blk.w = {proportional_gain() * e - derivative_term() - u_law, T(0)};
    fast_.blk.s = u_law + fast_.blk.w.value;
    if constexpr (kDelayed) {
      History::set_delay(set.coefficients.delay_samples);
      if (History::delay() != 0) fast_.blk.s = History::delayed() + fast_.blk.w.value;
    }
    return Status::kOk;
  }

  /// Changes the design at run time, bumpless as apply(); the limits and the
  /// mode are kept. design() with the limits in force + apply(). On an error
  /// nothing changes.
  [[nodiscard]] constexpr Status retune(const AdrcDesign& design, Seconds sample_period) {
    return apply(BasicAdrc::design(design, sample_period, this->limits(), DelayCompensation{History::delay()}));
  }

  /// The coefficient set in force (apply() of it changes nothing).
  [[nodiscard]] constexpr Coefficients coefficients() const {
    Coefficients out{};
    AdrcCoefficients<T, Order>& c = plain(out);
    c.law = fast_.blk.law;
    c.b0 = b0_;
    c.sample_period_s = this->sample_period_s();
    c.limits = this->tick_limits();
    if constexpr (kDelayed) out.delay_samples = History::delay();
    return out;
  }

  /// The delay d in samples the observer compensates (0 for the plain ADRC).
  [[nodiscard]] constexpr int delay_samples() const { return History::delay(); }

 private:
  /// One tick (Base::step): observer, control law, feed-forward, limits. The
  /// observer is fed the applied command less the feed-forward of its tick,
  /// held as fast_.blk.s = that command plus w (the model's input, which the law gives
  /// without rounding at the command's magnitude): u_ff acts on the plant as
  /// a known input outside the loop, so ADRC + u_ff equals its exact PIDF +
  /// u_ff (PidfExact), and a constant u_ff leaves no steady-state offset. The
  /// new state is kept only when the command comes out finite. Every state
  /// enters the command with a non-zero weight (kr, kd, 1), so a finite
  /// command means a finite state, and one check covers both a NaN or
  /// infinite input and an overflow of T: then the state is untouched (bad
  /// input) or restarted from y (overflow), fault() is raised and the
  /// command held.
  template <bool kFeedForward>
  constexpr T step_impl(T r, T y, T u_ff) {
    // The tick's state and command, on one load of each block (Base: the fast path).
    const auto& gated = this->load_gated();
    const auto& b = gated.blk;
    const Estimate x = observed(b, b.s, y);
    const T s_law = law_input(b, x, r);
    const T u_law = s_law - x.w.value;
    T u = u_law;
    if constexpr (kFeedForward) u += u_ff;
    if (Base::inside_gate(u, gated)) {
      commit(x);
      out_.u_applied = u;
      if constexpr (kDelayed) {
        fast_.blk.s = next_model_input(s_law, u_law, x.w.value);  // u - u_ff = u_law
      } else {
        fast_.blk.s = s_law;
      }
      r_last_ = r;
      return u;
    }
    // The general path: an implausible sample first, before anything changes.
    if (this->measurement_rejected(y)) return this->reject();
    if (this->manual()) {
      if (!finite_inputs<kFeedForward>(r, y, u_ff)) return this->reject();
      rest(y, this->manual_command());
      this->track(y);
      r_last_ = r;
      return out_.u_applied;
    }
    if (!internal::finite_sample(u)) {
      // A bad input, or finite inputs so large that T overflowed (y = 3e38):
      // the state is untouched either way (nothing was stored), the command
      // held. The observer never restarts from such a sample; the next
      // plausible one continues from the state before it.
      if (!finite_inputs<kFeedForward>(r, y, u_ff)) return this->reject();
      const T before = out_.u_applied;
      (void)this->hold();
      correct_last_command(out_.u_applied - before);  // the held command, limited by the limits in force, is what the model saw
      return out_.u_applied;
    }
    Estimate xr = x;
    if (this->resuming()) {
      // The first automatic tick after manual mode (or a held command):
      // the disturbance estimate is preset so that the command continues
      // from the applied one, whatever r and y (u_ff included).
      T target = out_.u_applied;
      if constexpr (kFeedForward) target -= u_ff;
      xr.w = {s_law - target, T(0)};
      u = s_law - xr.w.value;
      if constexpr (kFeedForward) u += u_ff;
      if (!internal::finite_sample(u)) {
        // The target (an applied command near T's largest) out of reach
        // from s_law in T: hold it, restart the observer from y, and try
        // again next tick, as after an overflow.
        rest(y, this->hold());
        r_last_ = r;
        return out_.u_applied;
      }
      this->set_resuming(false);
    }
    return finish(xr, s_law, u, r);
  }

  /// The general path's end: keep the estimate, limit the command, feed the
  /// observer what the limits left.
  constexpr T finish(const Estimate& x, T s_law, T u, T r) {
    commit(x);
    r_last_ = r;
    const T u_applied = this->limit_command(u);
    // What the limits removed leaves the model's input (u_ff drops out: the
    // applied command less u_ff, plus w). Unlimited this is the fast path's
    // s_law bit for bit, and set_applied_command() forms the same sum.
    const T removed = u_applied - u;
    if constexpr (kDelayed) {
      fast_.blk.s = next_model_input(s_law + removed, (s_law - x.w.value) + removed, x.w.value);
    } else {
      fast_.blk.s = s_law + removed;
    }
    return u_applied;
  }

  /// The delay-aware model input after a tick whose command less u_ff was
  /// c: c enters the history, and the next prediction is driven by the
  /// command of d ticks ago, s = c(k - d) + w (d = 0: s_now, the plain ADRC's
  /// sum, bit for bit).
  constexpr T next_model_input(T s_now, T c, T w) {
    History::push(c);
    return History::delay() != 0 ? History::delayed() + w : s_now;
  }

  /// The last command changed by delta after its tick (a hold, or a clamp
  /// outside reported by set_applied_command): the history's newest entry,
  /// and the next prediction's input when it is that command (no delay).
  constexpr void correct_last_command(T delta) {
    if constexpr (kDelayed) {
      History::newest() += delta;
      if (History::delay() != 0) return;
    }
    fast_.blk.s += delta;
  }

  /// A set's status, and (delay-aware) its delay against the capacity.
  [[nodiscard]] static constexpr Status accepts(const Designed<Coefficients>& set) {
    if (set.status != Status::kOk) return set.status;
    if constexpr (kDelayed) {
      if (set.coefficients.delay_samples > DelayCapacity) return Status::kInvalidDelayCompensation;
    }
    return Status::kOk;
  }

  /// The ADRC part of a set.
  static constexpr AdrcCoefficients<T, Order>& plain(Coefficients& c) {
    if constexpr (kDelayed) {
      return c.adrc;
    } else {
      return c;
    }
  }
  static constexpr const AdrcCoefficients<T, Order>& plain(const Coefficients& c) {
    if constexpr (kDelayed) {
      return c.adrc;
    } else {
      return c;
    }
  }

  /// The law on the new estimate x without its disturbance term and
  /// feed-forward: u = this - w. r - x1 is formed as (r - y) - z, exact where
  /// r and y are close. b is fast_.blk or its loaded copy.
  constexpr T law_input(const Block& b, const Estimate& x, T r) const {
    if constexpr (Order == 1) {
      return b.law.kr * ((r - x.y_prev) - x.z);
    } else {
      return b.law.kr * ((r - x.y_prev) - x.z) - b.law.kd * x.v.value;
    }
  }

  /// KP / b0, and KD / b0 times the estimate of y' (0 for order 1).
  [[nodiscard]] constexpr T proportional_gain() const {
    return fast_.blk.law.kr;
  }
  [[nodiscard]] constexpr T derivative_term() const {
    if constexpr (Order == 2) return fast_.blk.law.kd * fast_.blk.v.value;
    return T(0);
  }

  constexpr void commit(const Estimate& x) {  // scalar by scalar: stays in registers (no struct copy)
    fast_.blk.z = x.z;
    fast_.blk.y_prev = x.y_prev;
    if constexpr (Order == 2) {
      fast_.blk.v.value = x.v.value;
      fast_.blk.v.error = x.v.error;
    }
    fast_.blk.w.value = x.w.value;
    fast_.blk.w.error = x.w.error;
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
  /// The observer then sees the reported command less the tick's feed-forward.
  constexpr void set_applied_command(T u_applied) {
    const T before = out_.u_applied;
    if (this->accept_applied(u_applied)) correct_last_command(u_applied - before);
  }

  // Manual mode (Base::set_manual, set_automatic): step() applies the manual
  // command and presets the observer to [y, (0), -b0 u] each tick.

  /// Presets the observer for a bumpless start at measurement y0 with command
  /// u0 (delay-aware: every command of the history is u0, O(capacity)). A
  /// NaN or infinite argument raises fault() and changes nothing.
  constexpr void preset(T y0, T u0) {
    if (!internal::finite_sample(y0) || !internal::finite_sample(u0)) {
      this->raise_fault();
      return;
    }
    if constexpr (kDelayed) History::fill(u0);
    rest_at(y0, u0, u0);
  }

  /// The observer's estimate [y, (y'), f] (y as y(k) + z, the rest
  /// without their compensation terms).
  [[nodiscard]] constexpr State state() const {
    State x{};
    x[0] = fast_.blk.y_prev + fast_.blk.z;
    if constexpr (Order == 2) x[1] = fast_.blk.v.value;
    x[kStates - 1] = b0_ * fast_.blk.w.value;
    return x;
  }

 private:
  /// Every coefficient finite in T, h and b0 not rounded to 0, 1 / b0
  /// finite (state() and apply() scale by b0 and 1 / b0); else the design is
  /// refused with kCoefficientOverflow (designs far outside any practical
  /// range, e.g. |b0| < 3e-39 or h < 1.4e-45 s in float).
  static constexpr bool fits(const AdrcCoefficients<T, Order>& c, const AdrcDesign& design) {
    using internal::finite_sample;
    bool ok = finite_sample(c.sample_period_s) && c.sample_period_s > T(0) && finite_sample(c.b0) && c.b0 != T(0);
    const AdrcLaw<T, Order>& l = c.law;
    for (T v : {l.observer_gain_w, l.kr}) ok = ok && finite_sample(v);
    if constexpr (Order == 1) {
      for (T v : {l.b0_h, l.beta2}) ok = ok && finite_sample(v);
    } else {
      for (T v : {l.h, l.b0_h2_half, l.b0_h, l.beta3, l.observer_gain_v, l.kd}) ok = ok && finite_sample(v);
    }
    return ok && finite_sample(static_cast<T>(1.0 / design.b0));
  }

  /// The coefficients of a validated design, in double, rounded once to T.
  static constexpr AdrcCoefficients<T, Order> coefficients_for(const AdrcDesign& design, double h) {
    const AdrcGains gains = adrc_gains(design);
    const DiscreteObserver obs = discrete_observer(design, h);
    const double beta = obs.beta;
    AdrcCoefficients<T, Order> c;
    c.b0 = static_cast<T>(design.b0);
    c.sample_period_s = static_cast<T>(h);
    AdrcLaw<T, Order>& l = c.law;
    l.kr = static_cast<T>(gains.k_p / design.b0);
    if constexpr (Order == 1) {
      l.b0_h = static_cast<T>(design.b0 * h);
      l.observer_gain_w = static_cast<T>(obs.observer_gains[1] / design.b0);
      l.beta2 = static_cast<T>(beta * beta);
    } else {
      l.h = static_cast<T>(h);
      l.b0_h2_half = static_cast<T>(design.b0 * h * h / 2.0);
      l.b0_h = static_cast<T>(design.b0 * h);
      l.beta3 = static_cast<T>(beta * beta * beta);
      l.observer_gain_v = static_cast<T>(obs.observer_gains[1]);
      l.observer_gain_w = static_cast<T>(obs.observer_gains[2] / design.b0);
      l.kd = static_cast<T>(gains.k_d / design.b0);
    }
    return c;
  }

  /// The set's law into the block and its b0, one copy each (the limits:
  /// install_output()).
  constexpr void install(const AdrcCoefficients<T, Order>& c) {
    internal::copy_block(fast_.blk.law, c.law);
    b0_ = c.b0;
  }

  /// Current observer in deviation form: predict with the command u the law
  /// gave, correct with y(k). With q = p1 - y(k) (the prediction's error,
  /// formed from z and y(k-1) - y(k): no rounding of y's magnitude) the
  /// innovation is e = -q, the new deviation z = (1 - L1) q, and the other
  /// states take their increments compensated. Returns the new estimate
  /// (step_impl keeps it if the command is finite).
  [[nodiscard]] constexpr Estimate observed(const Block& b, T s, T y) const {
    Estimate x;
    x.y_prev = y;
    // s: the model's input, u + w (f = b0 w enters like the command).
    if constexpr (Order == 1) {
      const T q = (b.z + (b.y_prev - y)) + b.law.b0_h * s;
      x.z = b.law.beta2 * q;
      x.w = internal::compensated_add(b.w, -b.law.observer_gain_w * q);
    } else {
      const T q = (b.z + (b.y_prev - y)) + b.law.h * b.v.value + b.law.b0_h2_half * s;
      x.z = b.law.beta3 * q;
      x.v = internal::compensated_add(b.v, b.law.b0_h * s - b.law.observer_gain_v * q);
      x.w = internal::compensated_add(b.w, -b.law.observer_gain_w * q);
    }
    return x;
  }

  /// The observer at rest at y: [y, (0), -b0 u_seen] with u_seen the command
  /// the plant receives now; u_applied the command of this tick.
  constexpr void rest_at(T y, T u_applied, T u_seen) {
    Estimate x{};
    x.y_prev = y;
    x.w.value = -u_seen;
    commit(x);  // member-wise: no memset on the Cortex-M0+
    out_.u_applied = u_applied;
    fast_.blk.s = T(0);  // u_seen + w with w = -u_seen
  }

  /// A manual (or restarting) tick with command u: the observer at rest at
  /// y (delay-aware: u enters the history, and the plant receives the
  /// command of d ticks ago: the first automatic tick knows what is still
  /// in flight).
  constexpr void rest(T y, T u) {
    T seen = u;
    if constexpr (kDelayed) {
      History::push(u);
      seen = History::delayed();
    }
    rest_at(y, u, seen);
  }

  T b0_ = T(1);
  T r_last_ = T(0);  // the reference of the last tick (bumpless re-tuning)
};

/// The plain ADRC (no dead-time compensation).
template <typename T, int Order>
using Adrc = BasicAdrc<T, Order, 0>;

/// The delay-aware ADRC: compensates up to DelayCapacity samples of dead time.
template <typename T, int Order, std::size_t DelayCapacity>
using DelayAwareAdrc = BasicAdrc<T, Order, DelayCapacity>;

using Adrc1f = Adrc<float, 1>;
using Adrc2f = Adrc<float, 2>;
using Adrc1d = Adrc<double, 1>;
using Adrc2d = Adrc<double, 2>;

}  // namespace adrc
