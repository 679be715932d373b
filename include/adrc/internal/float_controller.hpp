// adrc/internal/float_controller.hpp: what every floating-point controller
// shares: the two step() entry points, the input check, the limited command
// and its limits, manual mode and the fault flag. The controllers derive from
// it (CRTP) and provide step_impl<kFeedForward>(r, y, u_ff) and
// kChecksItsInputs: false to have step() refuse non-finite inputs before
// step_impl, true when step_impl leaves the state untouched and calls
// reject() for them itself (cheaper: Adrc checks only its command).
#pragma once

#include <limits>

#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"

namespace adrc::internal {

template <typename Derived, typename T>
class FloatController {
 public:
  /// One tick: reference r, measurement y. Returns the applied (limited)
  /// command, always inside the limits in force. A NaN or infinite input
  /// leaves the state untouched, raises fault() and returns the last applied
  /// command (limited by the limits in force).
  constexpr T step(T r, T y) {
    if constexpr (!Derived::kChecksItsInputs) {
      if (!finite_samples(r, y)) return reject();
    }
    return self().template step_impl<false>(r, y, T(0));
  }
  /// The same with a feed-forward term u_ff added to the command before limiting.
  constexpr T step(T r, T y, T u_ff) {
    if constexpr (!Derived::kChecksItsInputs) {
      if (!finite_samples(r, y, u_ff)) return reject();
    }
    return self().template step_impl<true>(r, y, u_ff);
  }

  /// New output limits while running; the state is kept. On an error nothing changes.
  [[nodiscard]] constexpr Status set_limits(const OutputLimits<T>& limits) {
    const Status status = validate(limits);
    if (status != Status::kOk) return status;
    limiter_ = CommandLimiter<T>::make(limits, static_cast<double>(sample_period_s_));
    return Status::kOk;
  }

  /// Manual mode: from now on step() applies u_manual (magnitude-limited) and
  /// tracks the plant, so that the return to automatic continues from it.
  constexpr void set_manual(T u_manual) {
    if (!finite_sample(u_manual)) {
      fault_ = true;
      return;
    }
    mode_ = Mode::kManual;
    u_applied_ = limiter_.clamp(u_manual);
  }
  constexpr void set_automatic() { mode_ = Mode::kAutomatic; }
  [[nodiscard]] constexpr Mode mode() const { return mode_; }

  /// True after a NaN or infinite input; stays set until clear_fault().
  [[nodiscard]] constexpr bool fault() const { return fault_; }
  constexpr void clear_fault() { fault_ = false; }
  [[nodiscard]] constexpr T applied_command() const { return u_applied_; }

 protected:
  /// Limits and sample period of a new configuration; resets the output stage.
  constexpr void reset_output(const OutputLimits<T>& limits, double sample_period_s) {
    sample_period_s_ = static_cast<T>(sample_period_s);
    limiter_ = CommandLimiter<T>::make(limits, sample_period_s);
    u_applied_ = limiter_.clamp(T(0));  // inside the limits from the start
    mode_ = Mode::kAutomatic;
    fault_ = false;
  }
  /// A new sample period: the rate limit per tick follows it.
  constexpr void change_sample_period(double sample_period_s) {
    // From the rate as configured: a round trip through max_step / h would
    // move it by a rounding error at every re-tune.
    limiter_ = CommandLimiter<T>::make({limiter_.u_min, limiter_.u_max, limiter_.rate_per_s}, sample_period_s);
    sample_period_s_ = static_cast<T>(sample_period_s);
  }
  /// Limits u against the last applied command and stores the result.
  constexpr T apply(T u) {
    u_applied_ = limiter_.apply(u, u_applied_);
    return u_applied_;
  }
  /// The manual command, limited by the limits in force (they may have
  /// changed, or set_applied_command() reported a value outside them, since
  /// set_manual()).
  constexpr T manual_command() {
    u_applied_ = limiter_.clamp(u_applied_);
    return u_applied_;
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
    u_applied_ = u_applied;
    return true;
  }
  [[nodiscard]] constexpr bool manual() const { return mode_ == Mode::kManual; }
  /// A non-finite input: the state is untouched; raises fault(), the output obeys the limits.
  constexpr T reject() {
    fault_ = true;
    return manual_command();
  }

  T u_applied_ = T(0);
  T sample_period_s_ = T(0);

 private:
  constexpr Derived& self() { return static_cast<Derived&>(*this); }

  CommandLimiter<T> limiter_{};
  Mode mode_ = Mode::kAutomatic;
  bool fault_ = false;
};

}  // namespace adrc::internal
