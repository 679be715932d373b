// adrc/tick_loop.hpp: the fixed-rate tick loop, independent of the hardware.
//
// A timer interrupt calls on_tick(now) once per sample period. Each tick reads
// the measurement, runs the user's step (one controller or a cascade) with the
// current parameters, writes the command, and times itself on the board's
// free-running counter. The main context hands new parameters (set-points,
// limits, coefficient sets) to the interrupt with publish() and reads the
// timing with stats(); neither side ever waits for the other. An App with an
// on_params() hook is told when a tick takes up new parameters, at the start
// of that tick (gain scheduling: it applies the new coefficient set there).
//
// Header-only C++17: no heap, no exceptions, no locks, no blocking in on_tick.
// Atomics are 32-bit loads and stores only (no read-modify-write), so that
// ARMv6-M (Cortex-M0/M0+), which has no exclusive access, needs no library.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "adrc/internal/constexpr_math.hpp"
#include "adrc/status.hpp"
#include "adrc/units.hpp"

namespace adrc {

/// Timing of a tick loop, in counts of the board's free-running counter
/// (core cycles on the adrc boards). Execution time = counter at the end of
/// the tick (after actuate) minus the `now` passed to on_tick.
struct TickStats {
  std::uint64_t ticks = 0;       ///< ticks run since the last reset
  std::uint64_t sum_counts = 0;  ///< sum of the execution times
  std::uint32_t min_counts = 0;  ///< shortest execution time (0 before the first tick)
  std::uint32_t max_counts = 0;  ///< longest execution time
  std::uint32_t last_counts = 0; ///< execution time of the latest tick
  std::uint32_t reentries = 0;   ///< on_tick calls made while a tick was running (skipped)
  std::uint32_t missed_ticks = 0;  ///< periods without a tick (from start-to-start gaps > 1.5 periods)
  std::uint32_t overlong = 0;    ///< ticks that ran for longer than one period

  /// All overrun events: reentries + missed ticks + overlong ticks. One late
  /// tick can count twice: it runs overlong and the next one is missed.
  [[nodiscard]] constexpr std::uint64_t overruns() const {
    return std::uint64_t{reentries} + missed_ticks + overlong;
  }
  /// Mean execution time in counts (0 before the first tick).
  [[nodiscard]] constexpr double mean_counts() const {
    return ticks == 0 ? 0.0 : static_cast<double>(sum_counts) / static_cast<double>(ticks);
  }
};

/// Period and width of the free-running counter. Check it with validate()
/// (a constexpr one with static_assert), and its period against the
/// controllers' sample period with check_sample_period().
struct TickLoopConfig {
  std::uint32_t period_counts = 0;           ///< tick period in counter counts, >= 2
  std::uint32_t counter_mask = 0xFFFFFFFFu;  ///< 2^bits - 1 for an up-counter of `bits` bits, bits >= 2

  /// validate(*this) == Status::kOk.
  [[nodiscard]] constexpr bool valid() const;
};

/// Checks a tick-loop configuration, the causes in this order:
/// kInvalidCounterMask when counter_mask is not 2^n - 1 with n >= 2;
/// kInvalidTickPeriod when period_counts is 0 or 1 (also what
/// tick_loop_config() gives for a tick rate of 0 or above the counter's);
/// kTickPeriodTooLong when two periods do not fit in the counter's range
/// (period_counts > counter_mask / 2: a missed tick could not be told from a
/// wrap). Any context; constexpr.
[[nodiscard]] constexpr Status validate(const TickLoopConfig& config) {
  const std::uint32_t mask = config.counter_mask;
  if (mask < 3u || (mask & (mask + 1u)) != 0u) return Status::kInvalidCounterMask;
  if (config.period_counts < 2u) return Status::kInvalidTickPeriod;
  if (config.period_counts > mask / 2u) return Status::kTickPeriodTooLong;
  return Status::kOk;
}

constexpr bool TickLoopConfig::valid() const { return validate(*this) == Status::kOk; }

/// The configuration for a tick rate: counter_hz / tick_hz counts a period
/// (rounded down; choose rates that divide, and check the result with
/// check_sample_period()). tick_hz 0 gives period 0, which validate() refuses.
[[nodiscard]] constexpr TickLoopConfig tick_loop_config(std::uint32_t counter_hz,
                                                        std::uint32_t tick_hz,
                                                        std::uint32_t counter_mask = 0xFFFFFFFFu) {
  return {tick_hz == 0u ? 0u : counter_hz / tick_hz, counter_mask};
}

/// Checks that the tick runs at the controllers' sample period: the period
/// period_counts / counter_hz, in seconds, equals sample_period (the h the
/// controllers were configured with) within the relative tolerance
/// |period - h| <= relative_tolerance * h. The mistake it catches: the
/// design says 1 ms, the timer runs at 2 ms (or a tick rate that does not
/// divide the counter's, so the period was rounded down).
///
/// Returns, in this order: validate(config)'s refusal;
/// kInvalidCounterFrequency for counter_hz 0; kInvalidSamplePeriod for a
/// sample_period that is not finite and > 0; kTickPeriodMismatch when the
/// periods differ by more than the tolerance (always for a negative or NaN
/// tolerance); otherwise kOk. The default, 1e-6 (1 ns in 1 ms), accepts the
/// rounding of h in double and refuses a period rounded to whole counts by
/// more than that. Any context; constexpr, so a constexpr configuration can
/// be checked with static_assert.
[[nodiscard]] constexpr Status check_sample_period(const TickLoopConfig& config, std::uint32_t counter_hz,
                                                   Seconds sample_period,
                                                   double relative_tolerance = 1e-6) {
  const double sample_period_s = sample_period.value();
  const Status status = validate(config);
  if (status != Status::kOk) return status;
  if (counter_hz == 0u) return Status::kInvalidCounterFrequency;
  if (!internal::is_finite(sample_period_s) || !(sample_period_s > 0.0)) return Status::kInvalidSamplePeriod;
  const double period_s = static_cast<double>(config.period_counts) / static_cast<double>(counter_hz);
  const double difference_s = period_s > sample_period_s ? period_s - sample_period_s : sample_period_s - period_s;
  if (!(difference_s <= relative_tolerance * sample_period_s)) return Status::kTickPeriodMismatch;
  return Status::kOk;
}

namespace internal {

/// Whether App has the optional hook `on_params(const Params&)` (the
/// detection idiom: true when the call is well-formed).
template <typename App, typename Params, typename = void>
struct HasOnParams : std::false_type {};
template <typename App, typename Params>
struct HasOnParams<App, Params, std::void_t<decltype(std::declval<App&>().on_params(std::declval<const Params&>()))>>
    : std::true_type {};

}  // namespace internal

/// The tick loop.
///
/// App must provide, called from on_tick in this order:
///   M measure();                          // read the sensor(s)
///   C step(const Params& p, const M& y);  // controllers, cascades: returns the command
///   void actuate(const C& u);             // write the actuator(s)
/// and may provide (detected at compile time; an App without it compiles
/// to the loop without it, at no cost):
///   void on_params(const Params& p);      // new parameters arrived
/// on_params is called once in each tick that takes up a new publication
/// (one call for several publications made since the previous tick, with
/// the latest: see below), before measure(), with the parameters that this
/// tick's step will see; never for the initial parameters (configure the
/// controllers before starting the timer), never in a tick without a new
/// publication, never by a re-entering or refused on_tick(). It is the
/// start of the tick: the place to install a new coefficient set, e.g.
/// `ctrl.apply(p.set)` with Params holding an
/// adrc::Designed<...> (trivially copyable; apply() is O(1) and computes
/// nothing in double), so that the step of the same tick runs with it.
/// It runs in the tick ISR and counts in the tick's execution time.
/// Clock must provide `std::uint32_t now()`: the same free-running up-counter
/// that the caller of on_tick reads its `now` from.
/// Params: trivially copyable (copied between the contexts), e.g. a struct
/// of set-points and limits.
///
/// Contexts and the hand-off rules (single core, e.g. Cortex-M):
/// - on_tick() runs in one interrupt (the tick ISR). Calling it again while a
///   tick runs (a higher-priority interrupt, or a second caller) does not run
///   the step: it is counted in TickStats::reentries and returns.
/// - publish() and request_stats_reset() are called from one context only
///   (the writer, normally main), which the tick ISR may preempt but which
///   never preempts the tick ISR. publish() writes the slot the ISR is not
///   using, then makes it current with one atomic store; the ISR copies the
///   current slot at the start of its next tick, so a step always sees one
///   whole publication, the latest one. Publications made between two ticks
///   replace each other: only the last reaches the step.
/// - applied_sequence() may be called from any context. stats() may be
///   called from any context the tick ISR can preempt (main, lower-priority
///   interrupts) and from the step itself; it retries its copy when a tick
///   updated the statistics meanwhile. Not from an interrupt that can preempt
///   the tick ISR: it would wait for a tick that cannot finish.
/// - With two cores (RP2040) or a writer that preempts the ISR these rules do
///   not hold: guard publish() and on_tick() with a lock instead.
template <typename Params, typename App, typename Clock>
class TickLoop {
  static_assert(std::is_trivially_copyable_v<Params>,
                "Params are copied between the main context and the interrupt");

 public:
  /// Does not call any hook. `initial` is in force from the first tick (as
  /// publication number 0). The configuration is checked here: status()
  /// returns validate(config). A loop made with a refused configuration never
  /// runs: on_tick() returns at once, calls no hook and counts nothing, so
  /// that nothing divides by its period. Check status() (or validate() the
  /// configuration at compile time) before starting the timer.
  TickLoop(App& app, Clock& clock, const TickLoopConfig& config, const Params& initial)
      : app_(app),
        clock_(clock),
        config_(config),
        status_(validate(config)),
        slots_{{initial, initial}},
        active_(initial),
        run_state_(status_ == Status::kOk ? kIdle : kRefused) {}

  TickLoop(const TickLoop&) = delete;
  TickLoop& operator=(const TickLoop&) = delete;
  ~TickLoop() = default;

  /// One tick; `now` is the counter read at the interrupt's entry. Tick ISR.
  /// Bounded time: no loops beyond the hooks' own. Does nothing (no hook, no
  /// statistics) when status() is not kOk.
  void on_tick(std::uint32_t now) {
    // One test for both: a tick running (a re-entry, counted) and a refused
    // configuration (nothing), so that a valid loop pays nothing for the check.
    const std::uint8_t state = run_state_.load(std::memory_order_relaxed);
    if (state != kIdle) {
      if (state == kRunning) {
        reentries_.store(reentries_.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);
      }
      return;
    }
    run_state_.store(kRunning, std::memory_order_relaxed);
    std::atomic_signal_fence(std::memory_order_seq_cst);

    const std::uint32_t sequence = published_.load(std::memory_order_acquire);
    if (sequence != applied_.load(std::memory_order_relaxed)) {
      active_ = slots_[sequence & 1u];
      applied_.store(sequence, std::memory_order_release);
      if constexpr (internal::HasOnParams<App, Params>::value) app_.on_params(static_cast<const Params&>(active_));
    }
    const auto measurement = app_.measure();
    const auto command = app_.step(static_cast<const Params&>(active_), measurement);
    app_.actuate(command);
    record(now, clock_.now());

    std::atomic_signal_fence(std::memory_order_seq_cst);
    run_state_.store(kIdle, std::memory_order_relaxed);
  }

  /// Hands `params` to the tick: in force from the next tick that starts
  /// after this returns. Writer context only (see the class comment).
  /// Returns the publication's sequence number (1, 2, ...; wraps).
  std::uint32_t publish(const Params& params) {
    const std::uint32_t next = published_.load(std::memory_order_relaxed) + 1u;
    slots_[next & 1u] = params;
    published_.store(next, std::memory_order_release);
    return next;
  }

  /// Sequence number of the latest publication a tick has taken up (0: the
  /// initial parameters). Any context.
  [[nodiscard]] std::uint32_t applied_sequence() const {
    return applied_.load(std::memory_order_acquire);
  }

  /// A consistent copy of the statistics. Contexts: see the class comment
  /// (retries while a tick updates them, which is over in far less than a
  /// period).
  [[nodiscard]] TickStats stats() const {
    for (;;) {
      const std::uint32_t before = stats_sequence_.load(std::memory_order_relaxed);
      std::atomic_signal_fence(std::memory_order_seq_cst);
      TickStats copy = stats_;
      const std::uint32_t reentries_at_reset = reentries_at_reset_;
      std::atomic_signal_fence(std::memory_order_seq_cst);
      if ((before & 1u) == 0u && before == stats_sequence_.load(std::memory_order_relaxed)) {
        copy.reentries = reentries_.load(std::memory_order_relaxed) - reentries_at_reset;
        return copy;
      }
    }
  }

  /// Asks the next tick to zero the statistics (before it records itself).
  /// Writer context only.
  void request_stats_reset() {
    reset_requests_.store(reset_requests_.load(std::memory_order_relaxed) + 1u,
                          std::memory_order_release);
  }

  [[nodiscard]] const TickLoopConfig& config() const { return config_; }
  /// validate() of the configuration given to the constructor: kOk, or the
  /// reason why on_tick() does nothing. Any context.
  [[nodiscard]] Status status() const { return status_; }

 private:
  // Tick ISR only: updates the statistics under the sequence counter.
  void record(std::uint32_t start, std::uint32_t stop) {
    const std::uint32_t mask = config_.counter_mask;
    const std::uint32_t period = config_.period_counts;
    const std::uint32_t elapsed = (stop - start) & mask;
    std::uint32_t missed = 0;
    if (has_previous_) {
      const std::uint32_t gap = (start - previous_start_) & mask;
      if (gap > period + period / 2u) missed = (gap - period / 2u) / period;  // round(gap/period) - 1
    }
    has_previous_ = true;
    previous_start_ = start;

    const std::uint32_t sequence = stats_sequence_.load(std::memory_order_relaxed);
    stats_sequence_.store(sequence + 1u, std::memory_order_relaxed);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    const std::uint32_t requests = reset_requests_.load(std::memory_order_acquire);
    if (requests != resets_done_) {
      resets_done_ = requests;
      stats_ = TickStats{};
      reentries_at_reset_ = reentries_.load(std::memory_order_relaxed);
    }
    stats_.min_counts = stats_.ticks == 0 || elapsed < stats_.min_counts ? elapsed : stats_.min_counts;
    stats_.max_counts = elapsed > stats_.max_counts ? elapsed : stats_.max_counts;
    stats_.last_counts = elapsed;
    stats_.sum_counts += elapsed;
    stats_.ticks += 1u;
    stats_.missed_ticks += missed;
    stats_.overlong += elapsed > period ? 1u : 0u;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    stats_sequence_.store(sequence + 2u, std::memory_order_relaxed);
  }

  App& app_;
  Clock& clock_;
  const TickLoopConfig config_;
  const Status status_;  // validate(config_); on_tick() runs only when kOk
  static constexpr std::uint8_t kIdle = 0;
  static constexpr std::uint8_t kRunning = 1;
  static constexpr std::uint8_t kRefused = 2;

  // Written by the writer context, read by the tick.
  std::array<Params, 2> slots_;
  std::atomic<std::uint32_t> published_{0};
  std::atomic<std::uint32_t> reset_requests_{0};

  // Written by the tick.
  Params active_;
  std::atomic<std::uint32_t> applied_{0};
  std::atomic<std::uint8_t> run_state_;  // kIdle, kRunning (a tick runs) or kRefused (never runs)
  bool has_previous_ = false;
  std::uint32_t previous_start_ = 0;
  std::uint32_t resets_done_ = 0;
  std::atomic<std::uint32_t> stats_sequence_{0};  // odd while the tick writes stats_
  TickStats stats_{};
  std::uint32_t reentries_at_reset_ = 0;

  // Written only by re-entering calls.
  std::atomic<std::uint32_t> reentries_{0};
};

}  // namespace adrc
