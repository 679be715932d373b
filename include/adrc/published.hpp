// adrc/published.hpp: updates that never tear. A Mailbox carries a
// coefficient set, limits and a manual/automatic request from the main
// context to a controller that an interrupt steps; Published<Controller>
// bundles the controller with its mailbox, and its step() takes a pending
// publication up whole at its start, before the tick's arithmetic. No tick
// ever runs with part of an update: a tick runs either entirely with the
// configuration before the publication or entirely with it.
//
// One mechanism for every controller with apply(), set_limits(),
// set_manual() and set_automatic(): Adrc, Pidf, PidfExact (float, double),
// Q15Adrc, Q15Pidf, Q15PidfExact (run-time sets, both precisions).
//
// The protocol (single core: main and interrupts on one CPU):
//
// - publisher (main, one context only): `pending = 0` (withdraw), signal
//   fence, write the slot (and merge with what is still in it), signal
//   fence, `pending = 1` (the flag written last);
// - step (the interrupt): read `pending` first; if it is 1, signal fence,
//   install the slot's parts in a fixed order (set, then limits, then the
//   mode request), clear the parts, signal fence, `pending = 0`.
//
// Why this is enough on one core: an interrupt runs to completion before
// the code it preempted resumes, and a core observes its own stores in
// program order (the architecture's single-observer rule; no barrier
// instruction is needed between main and an interrupt on the same core).
// What remains is the compiler's freedom to reorder or cache memory
// accesses: std::atomic_signal_fence forbids moving an access across it
// (the interrupt is to main what a signal handler is to its thread), and
// the two control bytes are volatile, so every access to them happens, once,
// where the program has it. Then a step that sees `pending == 1` sees a
// complete slot (the flag is stored after the slot's last store), and a
// step that preempts the publisher between the withdrawal and the final
// store sees `pending == 0` and runs the configuration in force, untouched.
// The publisher never reads the slot while `pending == 1`, and the step
// never writes it while `pending == 0`, so they never both touch it.
//
// A publication is never refused for being early: a publication made while
// the previous one is still pending is merged into it (the later set
// replaces the earlier one and the limits it carries; later limits replace
// earlier limits; the later mode request replaces the earlier one, a manual
// request followed by an automatic one is kept as both, in that order), so
// the controller ends up as if main had made the calls in order between two
// ticks. pending() says whether a publication has not been taken yet; a
// publisher that needs one update per tick waits for !pending(). Refused
// only: a set whose status is not kOk (with that status, nothing
// published). A refusal by the controller itself when the step takes the
// set (a Q15 set the controller's check refuses) is reported by
// take_status(), and the controller keeps its configuration.
//
// Not for two cores, nor two publishers: on a dual-core part (RP2040's
// second core stepping, say) the step can run while the publisher writes;
// use a lock there (docs/reliability.md).
//
// Cost (docs/benchmarks.md): the step with nothing published adds one byte
// load and one branch; the take itself is out of line.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "adrc/status.hpp"

namespace adrc {

/// The default publish hook: nothing. A hook type with `kActive = true` and
/// a static `at_store()` is called by the publisher after each of its
/// stores (the slot word by word, the control bytes), so that a host test
/// can run a step at every point where an interrupt could preempt it.
struct NoPublishHook {
  static constexpr bool kActive = false;
  static void at_store() {}
};

/// The main-to-interrupt hand-off of one controller's configuration.
/// Publisher side: publish_*() from one main context. Step side: take(ctrl)
/// at the start of the tick (Published::step() does it). Single core only
/// (see the protocol above). Trivially destructible, no heap; its size is
/// the set's plus the limits' plus a few bytes.
template <class Controller, class Hook = NoPublishHook>
class Mailbox {
 public:
  using Set = Designed<typename Controller::Coefficients>;
  /// What set_limits() takes: OutputLimits<T> (float), Q15Limits (Q15).
  using Limits = std::decay_t<decltype(std::declval<const Controller&>().limits())>;
  /// What set_manual() takes: T (float), Q15.
  using Command = std::decay_t<decltype(std::declval<const Controller&>().applied_command())>;

  /// Publishes a coefficient set (its limits included, as apply()): the next
  /// step() applies it. Replaces a set and limits still pending. A set whose
  /// status is not kOk is refused with it and nothing is published. Main
  /// context; O(1) (a copy of the set).
  [[nodiscard]] Status publish_set(const Set& set) {
    if (set.status != Status::kOk) return set.status;
    withdraw();
    store(slot_.set, set);
    store_parts(static_cast<std::uint8_t>((parts_ & ~kLimits) | kSet));
    commit();
    return Status::kOk;
  }
  /// A set and limits as one publication: the next step() applies the set,
  /// then the limits, on the same tick.
  [[nodiscard]] Status publish_set(const Set& set, const Limits& limits) {
    if (set.status != Status::kOk) return set.status;
    withdraw();
    store(slot_.set, set);
    store(slot_.limits, limits);
    store_limits_fn();
    store_parts(static_cast<std::uint8_t>(parts_ | kSet | kLimits));
    commit();
    return Status::kOk;
  }
  /// Publishes limits: the next step() calls set_limits() with them (the
  /// state kept; a refusal is reported by take_status()). Replaces limits
  /// still pending. Main context.
  void publish_limits(const Limits& limits) {
    withdraw();
    store(slot_.limits, limits);
    store_limits_fn();
    store_parts(static_cast<std::uint8_t>(parts_ | kLimits));
    commit();
  }
  /// Publishes manual mode with command u: the next step() calls
  /// set_manual(u) first, then steps. Replaces a mode request still pending.
  void publish_manual(Command u) {
    withdraw();
    store(slot_.manual, u);
    store_parts(static_cast<std::uint8_t>((parts_ & ~kModeMask) | kManual));
    commit();
  }
  /// Publishes the return to automatic mode. After a pending manual request
  /// both are kept (set_manual(u), then set_automatic(), on one tick).
  void publish_automatic() {
    withdraw();
    const std::uint8_t mode = (parts_ & kManual) != 0 ? kManual | kAutomatic : kAutomatic;
    store_parts(static_cast<std::uint8_t>((parts_ & ~kModeMask) | mode));
    commit();
  }
  /// True while a publication waits for the next step(). Any context.
  [[nodiscard]] bool pending() const { return pending_ != 0; }
  /// How many publications step() has taken (wraps modulo 2^32). Any context.
  [[nodiscard]] std::uint32_t taken() const { return taken_; }
  /// The status of the last take: kOk, or the first refusal of the
  /// controller's apply() or set_limits() (that part changed nothing).
  [[nodiscard]] Status take_status() const { return take_status_; }

  /// Step side: installs a pending publication whole, returns true if there
  /// was one. Call at the start of a tick, from the context that steps the
  /// controller; nothing else may run apply(), set_limits() or the mode
  /// calls of that controller.
  bool take(Controller& ctrl) {
    if (pending_ == 0) return false;
    take_pending(ctrl);
    return true;
  }

  /// Out of line: the take itself (the step with nothing pending stays a
  /// byte load and a branch).
  [[gnu::noinline]] void take_pending(Controller& ctrl) {
    std::atomic_signal_fence(std::memory_order_seq_cst);  // the slot after the flag
    const std::uint8_t parts = parts_;
    Status status = Status::kOk;
    if ((parts & kSet) != 0) status = ctrl.apply(slot_.set);
    if ((parts & kLimits) != 0 && limits_fn_ != nullptr) {
      const Status s = limits_fn_(ctrl, slot_.limits);
      if (status == Status::kOk) status = s;
    }
    if ((parts & kManual) != 0) ctrl.set_manual(slot_.manual);
    if ((parts & kAutomatic) != 0) ctrl.set_automatic();
    take_status_ = status;
    parts_ = 0;
    taken_ = taken_ + 1U;
    std::atomic_signal_fence(std::memory_order_seq_cst);  // done with the slot before the flag
    pending_ = 0;
  }

 private:
  static constexpr std::uint8_t kSet = 1;
  static constexpr std::uint8_t kLimits = 2;
  static constexpr std::uint8_t kManual = 4;
  static constexpr std::uint8_t kAutomatic = 8;
  static constexpr std::uint8_t kModeMask = kManual | kAutomatic;

  struct Slot {
    Set set{};
    Limits limits{};
    Command manual{};
  };

  /// set_limits() through a pointer that only a publication of limits
  /// stores: a firmware that never publishes limits does not link the code
  /// of set_limits().
  using LimitsFn = Status (*)(Controller&, const Limits&);
  static Status install_limits(Controller& ctrl, const Limits& limits) { return ctrl.set_limits(limits); }
  void store_limits_fn() {
    limits_fn_ = &install_limits;
    Hook::at_store();
  }

  void withdraw() {
    pending_ = 0;  // from here on no step reads the slot
    std::atomic_signal_fence(std::memory_order_seq_cst);
    Hook::at_store();
  }
  void commit() {
    std::atomic_signal_fence(std::memory_order_seq_cst);  // the slot before the flag
    pending_ = 1;
    Hook::at_store();
  }
  void store_parts(std::uint8_t parts) {
    parts_ = parts;
    Hook::at_store();
  }
  /// dst = src; under an active hook word by word, the hook after each word.
  template <class V>
  static void store(V& dst, const V& src) {
    static_assert(std::is_trivially_copyable_v<V>);
    if constexpr (Hook::kActive) {
      auto* d = reinterpret_cast<unsigned char*>(&dst);              // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast): the test hook's word stores
      const auto* s = reinterpret_cast<const unsigned char*>(&src);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
      for (std::size_t i = 0; i < sizeof(V); i += 4) {
        const std::size_t n = sizeof(V) - i < 4 ? sizeof(V) - i : 4;
        std::memcpy(d + i, s + i, n);  // NOLINT(cppcoreguidelines-pro-bounds-pointer-arithmetic)
        Hook::at_store();
      }
    } else {
      dst = src;
    }
  }

  volatile std::uint8_t pending_ = 0;
  volatile std::uint8_t parts_ = 0;
  Status take_status_ = Status::kOk;
  volatile std::uint32_t taken_ = 0;
  LimitsFn limits_fn_ = nullptr;
  Slot slot_{};
};

/// A controller stepped by an interrupt and reconfigured by main, tear-free:
/// main publishes through publish_*(), step() takes a pending publication
/// whole at its start (Mailbox above). The controller is first in the
/// object (the float fast path's one-block load from its address stays).
///
///     adrc::Published<adrc::Adrc1f> g_loop;              // configure() it before the tick starts
///     void tick_isr() { write_pwm(g_loop.step(r, read_adc())); }
///     void main_loop() { (void)g_loop.publish_set(kBriskSet); }   // any time
///
/// controller() gives the controller for configure() before the interrupt
/// runs and for reading (a read from main while the interrupt steps may
/// see two ticks' values: take what needs consistency in the tick).
template <class Controller, class Hook = NoPublishHook>
class Published {
 public:
  using Mail = Mailbox<Controller, Hook>;
  using Set = typename Mail::Set;
  using Limits = typename Mail::Limits;
  using Command = typename Mail::Command;

  /// One tick: takes a pending publication, then steps (the arguments as
  /// the controller's step()). Interrupt (or whatever steps the loop).
  /// Forced inline: with nothing pending the tick is the controller's step
  /// behind the flag's load and a branch, in the caller's frame. Otherwise
  /// GCC keeps this template out of line around a Q15 step (which is forced
  /// inline into it): a call, the arguments' moves and a second frame more.
  template <class... Args>
  [[gnu::always_inline]] auto step(Args... args) {
    if (__builtin_expect(static_cast<long>(mail_.pending()), 0L) != 0L) return take_and_step(args...);
    return ctrl_.step(args...);
  }

  [[nodiscard]] Status publish_set(const Set& set) { return mail_.publish_set(set); }
  [[nodiscard]] Status publish_set(const Set& set, const Limits& limits) { return mail_.publish_set(set, limits); }
  void publish_limits(const Limits& limits) { mail_.publish_limits(limits); }
  void publish_manual(Command u) { mail_.publish_manual(u); }
  void publish_automatic() { mail_.publish_automatic(); }
  [[nodiscard]] bool pending() const { return mail_.pending(); }
  [[nodiscard]] std::uint32_t taken() const { return mail_.taken(); }
  [[nodiscard]] Status take_status() const { return mail_.take_status(); }

  /// The controller: configure() it before the interrupt steps it.
  [[nodiscard]] Controller& controller() { return ctrl_; }
  [[nodiscard]] const Controller& controller() const { return ctrl_; }
  [[nodiscard]] Mail& mailbox() { return mail_; }

 private:
  /// The tick with a publication pending, out of line (a tail call from
  /// step()), so that the step with nothing pending keeps the bare step's
  /// registers and frame.
  template <class... Args>
  [[gnu::noinline, gnu::cold]] auto take_and_step(Args... args) {
    mail_.take_pending(ctrl_);
    return ctrl_.step(args...);
  }

  Controller ctrl_{};
  Mail mail_{};
};

}  // namespace adrc
