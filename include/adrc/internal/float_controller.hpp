// adrc/internal/float_controller.hpp: what every floating-point controller
// shares: the two step() entry points, the input check, the limited command
// and its limits, manual mode and the fault flag. The controllers derive from
// it (CRTP) and provide step_impl<kFeedForward>(r, y, u_ff) and
// kChecksItsInputs: false to have step() refuse non-finite inputs before
// step_impl, true when step_impl leaves the state untouched and calls
// reject() for them itself (cheaper: Adrc and Pidf check only their command).
//
// The fast path: a tick in automatic mode without rate limit, whose command
// comes out strictly inside the limits, needs nothing but the arithmetic
// and one comparison against each bound of the gate (inside_gate()). The
// gate is the limits while nothing needs the general path and NaN while
// something does (manual mode, a rate limit, a derived controller's reason),
// so that the comparisons fail for a NaN or infinite command and in those
// modes alike, without a flags test. The fast path stores nothing before it
// passes; everything else goes through the general path, which gives the
// same result for a tick the fast path would have taken.
#pragma once

#include <cstdint>
#include <limits>

#include "adrc/internal/vfp_block.hpp"
#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"

namespace adrc::internal {

/// A compensated sum: value plus the rounding error of its last update,
/// carried into the next one (Kahan). Both in units of the state.
template <typename T>
struct Compensated {
  T value = T(0);
  T error = T(0);  ///< what the last addition lost, to be subtracted from the next increment
};

/// value + d with compensation: the increment's low-order part is kept in
/// `error` instead of being rounded away (exact to a few ulp of the sum over
/// any number of updates; no effect in exact arithmetic).
template <typename T>
[[nodiscard, gnu::always_inline]] constexpr Compensated<T> compensated_add(const Compensated<T>& s, T d) {
  const T y = d - s.error;
  const T t = s.value + y;
  return {t, (t - s.value) - y};
}


/// The fast path's reads, at the start of every float controller (offset 0,
/// so that one VLDM from the object's address loads them all on a
/// Cortex-M4F): the gate's two bounds, then the derived controller's block
/// (states and coefficients in load order).
template <typename T, typename Block>
struct GatedBlock {
  T gate_min = -std::numeric_limits<T>::infinity();  ///< u_min, or NaN: see the fast path above
  T gate_max = std::numeric_limits<T>::infinity();
  Block blk{};
};

/// The block of a controller without a fast path (PidfExact).
struct NoBlock {};

template <typename Derived, typename T, typename Block = NoBlock>
class FloatController {
 public:
  /// One tick: reference r, measurement y. Returns the applied (limited)
  /// command, always inside the limits in force. A NaN or infinite input
  /// leaves the state untouched, raises fault() and returns the last applied
  /// command (limited by the limits in force).
  constexpr T step(T r, T y) {
    if constexpr (!Derived::kChecksItsInputs) {
      if (!finite_samples(r, y) || measurement_rejected(y)) return reject();
    }
    return self().template step_impl<false>(r, y, T(0));
  }
  /// The same with a feed-forward term u_ff added to the command before limiting.
  constexpr T step(T r, T y, T u_ff) {
    if constexpr (!Derived::kChecksItsInputs) {
      if (!finite_samples(r, y, u_ff) || measurement_rejected(y)) return reject();
    }
    return self().template step_impl<true>(r, y, u_ff);
  }

  /// New output limits while running; the state is kept, the next tick's
  /// command obeys them. O(1) in T only (no double arithmetic: safe for a
  /// per-tick limit in an interrupt on a single-precision FPU; the per-tick
  /// rate step is rate_per_s h rounded in T). Refused as validate() refuses
  /// (kInvalidLimits, kInvalidRateLimit); on an error nothing changes.
  [[nodiscard]] constexpr Status set_limits(const OutputLimits<T>& limits) {
    const Designed<TickLimits<T>> d = tick_limits_in_type(limits, sample_period_s_);
    if (d.status != Status::kOk) return d.status;
    install_limits(d.coefficients);
    return Status::kOk;
  }
  /// The limits in force, as configured.
  [[nodiscard]] constexpr OutputLimits<T> limits() const {
    OutputLimits<T> out{lim_.u_min, lim_.u_max};
    out.rate_per_s = lim_.rate_per_s;  // in T, no round trip through double
    return out;
  }
  /// The limits in force with their per-tick step.
  [[nodiscard]] constexpr TickLimits<T> tick_limits() const { return lim_; }
  /// The sample period in force, seconds.
  [[nodiscard]] constexpr T sample_period_s() const { return sample_period_s_; }

  /// Manual mode: from now on step() applies u_manual (magnitude-limited) and
  /// tracks the plant, so that the return to automatic continues from it.
  /// The first automatic tick after manual mode continues from the manual
  /// command (every family: docs/controllers.md, "Switching").
  constexpr void set_manual(T u_manual) {
    if (!finite_sample(u_manual)) {
      fault_ = true;
      return;
    }
    slow_ = static_cast<std::uint8_t>((slow_ | kSlowManual | kSlowResume) & ~kSlowLimited);
    update_gate();
    limited_ = false;  // manual ticks never limit
    out_.u_applied = clamp(u_manual);
  }
  /// Set-point tracking: while in manual mode, tracked_setpoint() follows
  /// the measurement, for the application to start its reference from when
  /// it returns to automatic (industrial blocks' PV tracking). Off by default.
  constexpr void set_setpoint_tracking(bool on) { setpoint_tracking_ = on; }
  [[nodiscard]] constexpr bool setpoint_tracking() const { return setpoint_tracking_; }
  /// The last measurement seen in manual mode with set-point tracking on (0 before).
  [[nodiscard]] constexpr T tracked_setpoint() const { return tracked_setpoint_; }
  constexpr void set_automatic() { set_mode(Mode::kAutomatic); }
  [[nodiscard]] constexpr Mode mode() const { return manual() ? Mode::kManual : Mode::kAutomatic; }

  /// True when the last automatic tick's command was clamped by the
  /// magnitude or the rate limit (the command the law asked for, u_ff
  /// included, is not the one applied). False in manual mode and after
  /// configure(); a refused input (NaN, infinity) leaves it as it was, as it
  /// leaves the state. Free on the fast path: a limited tick sends the next
  /// one through the general path, which clears it.
  [[nodiscard]] constexpr bool limited() const { return limited_; }

  /// The plausible measurements: a sample y outside [y_min, y_max] (or not
  /// finite) raises fault(), returns the last command (limited by the
  /// limits in force) and leaves the state untouched, as a NaN does; the
  /// next sample inside continues from the state before. Off by default
  /// (and with both bounds infinite). A NaN bound or y_min >= y_max is
  /// refused with kInvalidLimits and changes nothing. While a range is set,
  /// every tick takes the general path (the fast path's gate is off), so
  /// that a controller without a range pays nothing for it. Not while step()
  /// runs (Published hands it over otherwise).
  [[nodiscard]] constexpr Status set_measurement_range(T y_min, T y_max) {
    if (!(y_min < y_max)) return Status::kInvalidLimits;
    y_min_ = y_min;
    y_max_ = y_max;
    const T inf = std::numeric_limits<T>::infinity();
    set_slow(kSlowRange, y_min > -inf || y_max < inf);
    return Status::kOk;
  }
  /// The range in force (-inf, inf: none).
  [[nodiscard]] constexpr T measurement_min() const { return y_min_; }
  [[nodiscard]] constexpr T measurement_max() const { return y_max_; }

  /// True after a NaN or infinite input or a sample outside the measurement
  /// range; stays set until clear_fault().
  [[nodiscard]] constexpr bool fault() const { return fault_; }
  constexpr void clear_fault() { fault_ = false; }
  [[nodiscard]] constexpr T applied_command() const { return out_.u_applied; }

 protected:
  /// The output stage.
  struct Output {
    T u_applied = T(0);  ///< the limited command of the last tick
  };
  /// Limits and sample period of a new configuration (from a coefficient
  /// set); resets the output stage.
  constexpr void reset_output(const TickLimits<T>& limits, T sample_period_s) {
    install_output(limits, sample_period_s);
    out_.u_applied = clamp(T(0));  // inside the limits from the start
    slow_ = static_cast<std::uint8_t>(slow_ & ~kSlowResume);
    set_mode(Mode::kAutomatic);
    fault_ = false;
    note_limited(false);
    tracked_setpoint_ = T(0);
  }
  /// The limits and sample period of a coefficient set, the state kept (no
  /// double arithmetic: the set carries the per-tick rate step).
  constexpr void install_output(const TickLimits<T>& limits, T sample_period_s) {
    sample_period_s_ = sample_period_s;
    install_limits(limits);
  }
  /// What a coefficient set records of its own reasons for the general path
  /// (a rate limit, the derived controller's reason: set_derived_slow()),
  /// computed by its design function, so that apply() need not test them.
  [[nodiscard]] static constexpr std::uint8_t standing_reasons(const TickLimits<T>& limits, bool derived_slow) {
    return static_cast<std::uint8_t>((rate_limited(limits) ? kSlowRateLimit : 0) | (derived_slow ? kSlowDerived : 0));
  }
  /// install_output() with the set's standing_reasons(), the gate computed once.
  constexpr void install_output(const TickLimits<T>& limits, T sample_period_s, std::uint8_t reasons) {
    sample_period_s_ = sample_period_s;
    copy_block(lim_, limits);
    slow_ = static_cast<std::uint8_t>((slow_ & (kSlowManual | kSlowResume | kSlowLimited | kSlowRange)) | reasons);
    update_gate();
  }
  /// Limits u against the last applied command and stores the result.
  /// u_lim = sat_mag(u_prev + sat_rate(u - u_prev)), Herbst's rule.
  /// Records in limited() whether the limits changed u.
  constexpr T limit_command(T u) {
    T ua = u;
    if (rate_limited()) {
      const T du = u - out_.u_applied;
      const T max_step = lim_.max_step;
      ua = du > max_step ? out_.u_applied + max_step : (du < -max_step ? out_.u_applied - max_step : u);
    }
    out_.u_applied = clamp(ua);
    note_limited(out_.u_applied != u);
    return out_.u_applied;
  }
  [[nodiscard]] constexpr T clamp(T u) const {
    return u < lim_.u_min ? lim_.u_min : (u > lim_.u_max ? lim_.u_max : u);
  }
  /// The fast path's test: u strictly between the bounds (so finite, and
  /// what limit_command() returns unchanged) and nothing that needs the general path.
  [[nodiscard]] static constexpr bool inside_gate(T u, const GatedBlock<T, Block>& gated) {
    return u < gated.gate_max && u > gated.gate_min;
  }
  /// The gate and the derived controller's block, for the fast path: one
  /// VLDM into s2 onwards where the core has it (load_block).
  [[nodiscard]] constexpr decltype(auto) load_gated() const { return load_block<2, T>(fast_); }
  /// The manual command, limited by the limits in force (they may have
  /// changed, or set_applied_command() reported a value outside them, since
  /// set_manual()).
  constexpr T manual_command() {
    out_.u_applied = clamp(out_.u_applied);
    return out_.u_applied;
  }
  /// Bumpless preset (the PIDF families' preset()): the next automatic
  /// tick continues from u (magnitude-limited), as after manual mode.
  constexpr void preset_command(T u) {
    if (!finite_sample(u)) {
      fault_ = true;
      return;
    }
    out_.u_applied = clamp(u);
    set_resuming(true);
  }
  /// A command that came out non-finite (T overflowed: only inputs or designs
  /// far outside any practical range get here): raises fault() and holds the
  /// last command, limited. The caller restarts its state from y.
  constexpr T hold() {
    fault_ = true;
    return manual_command();
  }
  /// Raises fault() for a non-finite argument of a call other than step().
  constexpr void raise_fault() { fault_ = true; }
  /// Records an externally applied command; false (and a fault) if non-finite.
  constexpr bool accept_applied(T u_applied) {
    if (!finite_sample(u_applied)) {
      fault_ = true;
      return false;
    }
    out_.u_applied = u_applied;
    return true;
  }
  /// A measurement range is set and y lies outside it (a NaN too): the
  /// caller rejects the tick before it changes any state.
  [[nodiscard]] constexpr bool measurement_rejected(T y) const {
    return (slow_ & kSlowRange) != 0 && !(y >= y_min_ && y <= y_max_);
  }
  [[nodiscard]] constexpr bool manual() const { return (slow_ & kSlowManual) != 0; }
  [[nodiscard]] constexpr bool rate_limited() const { return (slow_ & kSlowRateLimit) != 0; }
  /// A reason of the derived controller for the general path (Pidf: the exact reference path).
  constexpr void set_derived_slow(bool on) { set_slow(kSlowDerived, on); }
  /// The next automatic tick continues from the applied command (set by
  /// set_manual() and by a held command after an overflow; the derived
  /// controller presets its integrating state on that tick and ends it).
  [[nodiscard]] constexpr bool resuming() const { return (slow_ & kSlowResume) != 0; }
  constexpr void set_resuming(bool on) { set_slow(kSlowResume, on); }
  /// A manual tick's measurement, for set-point tracking.
  constexpr void track(T y) {
    if (setpoint_tracking_) tracked_setpoint_ = y;
  }
  /// A non-finite input: the state is untouched; raises fault(), the output obeys the limits.
  constexpr T reject() {
    fault_ = true;
    return manual_command();
  }

  GatedBlock<T, Block> fast_{};  // first: at the object's address
  Output out_{};

 private:
  std::uint8_t slow_ = 0;  // kSlow* bits: the reasons for a NaN gate
  bool fault_ = false;
  bool setpoint_tracking_ = false;
  bool limited_ = false;  // in the padding before tracked_setpoint_: the object's size is unchanged
  T tracked_setpoint_ = T(0);

 protected:
  // Last, in the order of a coefficient set's sample_period_s and limits
  // (apply() copies them as they lie), followed by the derived controller's
  // own parameters.
  T sample_period_s_ = T(0);

 private:
  static constexpr std::uint8_t kSlowManual = 1;
  static constexpr std::uint8_t kSlowRateLimit = 2;
  static constexpr std::uint8_t kSlowDerived = 4;
  static constexpr std::uint8_t kSlowResume = 8;
  static constexpr std::uint8_t kSlowLimited = 16;  // the last tick was limited: the next clears limited()

  /// limited() and its reason for the general path, written only when it changes.
  constexpr void note_limited(bool on) {
    if (on != limited_) {
      limited_ = on;
      slow_ = static_cast<std::uint8_t>(slow_ ^ kSlowLimited);  // the bit mirrors limited_
      update_gate();
    }
  }
  static constexpr std::uint8_t kSlowRange = 32;  // a measurement range is set: every tick checks y

  constexpr Derived& self() { return static_cast<Derived&>(*this); }
  constexpr void set_slow(std::uint8_t bit, bool on) {
    slow_ = static_cast<std::uint8_t>(on ? (slow_ | bit) : (slow_ & ~bit));
    update_gate();
  }
  constexpr void update_gate() {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    fast_.gate_min = slow_ != 0 ? nan : lim_.u_min;
    fast_.gate_max = slow_ != 0 ? nan : lim_.u_max;
  }
  constexpr void set_mode(Mode mode) {
    set_slow(kSlowManual, mode == Mode::kManual);
  }
  /// Limits with a rate limit: they need the general path.
  [[nodiscard]] static constexpr bool rate_limited(const TickLimits<T>& limits) {
    return limits.max_step < std::numeric_limits<T>::infinity();
  }
  /// Validated limits with their per-tick step (TickLimits).
  constexpr void install_limits(const TickLimits<T>& limits) {
    copy_block(lim_, limits);
    set_slow(kSlowRateLimit, rate_limited(limits));
  }

  TickLimits<T> lim_{};  // bounds, the rate as configured (a new h does not round it) and its step per tick
  T y_min_ = -std::numeric_limits<T>::infinity();  // the measurement range (set_measurement_range)
  T y_max_ = std::numeric_limits<T>::infinity();
};

}  // namespace adrc::internal
