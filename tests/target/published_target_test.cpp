// On the target: updates that never tear (adrc/published.hpp). A SysTick
// interrupt steps a controller on a simulated plant; main publishes, one
// after the other, coefficient sets A and B alternately (alone, with
// limits, or limits alone), each as soon as the previous one was taken,
// after a delay that grows by one loop iteration per publication, and with
// the SysTick reload varied per publication, so that the interrupt
// preempts the publisher at many different instruction offsets. In the
// interrupt, a lockstep copy of the controller (the model) gets the
// publication whole, by direct calls, at the tick that takes it; every
// tick's command must equal the model's bit for bit: the old configuration
// before the take, the new one from it, never a mix. For Q15Adrc<2> (a
// gain is a mantissa and a shift) and Adrc<float, 1>.
//
// Prints, per controller, the publications, the ticks, the ticks that
// preempted main inside a publish call and how many of those took the
// publication (the preemption after the final store), and exits 0 when
// every tick matched.
#include <cstdint>

#include "adrc/adrc.hpp"
#include "adrc/board/core.hpp"
#include "adrc/board/systick.hpp"
#include "adrc/published.hpp"
#include "adrc/q15_controllers.hpp"
#include "board.hpp"
#include "target_check.hpp"

namespace {

using namespace adrc;
using namespace adrc::literals;
using namespace adrc::target_test;

constexpr std::uint32_t kReloads = 16;      // SysTick reloads: period + 0 .. 15 counts
constexpr std::uint32_t kSweepBelow = 40;  // delay iterations swept around the first preemption
constexpr std::uint32_t kSweepAbove = 120;

// ---- The two controllers, their sets and limits (compile time) ------------
struct Q15Case {
  using Ctrl = Q15Adrc<2>;
  using Signal = Q15;
  static constexpr Q15Scaling kScaling{YFullScale{4.0}, UFullScale{8.0}};
  static constexpr auto kSetA =
      Ctrl::design({2, 4.0_s, ObserverFactor{10}, InputGain{1}}, 1_ms, kScaling, OutputLimits<double>{-6.0, 6.0});
  static constexpr auto kSetB =
      Ctrl::design({2, 2.0_s, ObserverFactor{8}, InputGain{1.3}}, 1_ms, kScaling, OutputLimits<double>{-5.0, 7.0});
  static constexpr auto kNarrow = design_q15_limits(OutputLimits<double>{-1.5, 1.5}, kScaling, 1_ms);
  static constexpr auto kWide = design_q15_limits(OutputLimits<double>{-7.0, 7.0}, kScaling, 1_ms);
  static_assert(kSetA.status == Status::kOk && kSetB.status == Status::kOk);
  static_assert(kNarrow.status == Status::kOk && kWide.status == Status::kOk);
  static Signal in(float v) { return Q15::from_raw(static_cast<std::int16_t>(v * (32768.0f / 4.0f))); }
  static float out(Signal u) { return static_cast<float>(u.raw()) * (8.0f / 32768.0f); }
  static std::uint32_t bits(Signal u) { return static_cast<std::uint16_t>(u.raw()); }
  static const Q15Limits& narrow() { return kNarrow.coefficients; }
  static const Q15Limits& wide() { return kWide.coefficients; }
  static constexpr const char* kName = "Q15Adrc<2>";
};

struct FloatCase {
  using Ctrl = Adrc1f;
  using Signal = float;
  static constexpr auto kSetA = Ctrl::design({1, 1.0_s, ObserverFactor{10}, InputGain{1}}, 1_ms, {-6.0f, 6.0f});
  static constexpr auto kSetB = Ctrl::design({1, 0.4_s, ObserverFactor{6}, InputGain{1.5}}, 1_ms, {-5.0f, 7.0f});
  static_assert(kSetA.status == Status::kOk && kSetB.status == Status::kOk);
  static constexpr OutputLimits<float> kNarrow{-1.5f, 1.5f};
  static constexpr OutputLimits<float> kWide{-7.0f, 7.0f};
  static Signal in(float v) { return v; }
  static float out(Signal u) { return u; }
  static std::uint32_t bits(Signal u) { return float_bits(u); }
  static const OutputLimits<float>& narrow() { return kNarrow; }
  static const OutputLimits<float>& wide() { return kWide; }
  static constexpr const char* kName = "Adrc<float, 1>";
};

// ---- Shared between main and the interrupt (single core) ------------------
volatile std::uint32_t g_publishing = 0;  // index of the publication main makes or made last
volatile bool g_in_publish = false;       // main is inside a publish call
volatile std::uint32_t g_ticks = 0;
volatile std::uint32_t g_mismatches = 0;
volatile std::uint32_t g_preempted_in_publish = 0;
volatile std::uint32_t g_taken_in_publish = 0;
volatile std::uint32_t g_takes = 0;

template <class C>
struct Loop {
  Published<typename C::Ctrl> pub;
  typename C::Ctrl model;
  float y = 0.0f;
  float r = 1.0f;

  void reset() {
    (void)pub.controller().configure(C::kSetA);
    (void)model.configure(C::kSetA);
    y = 0.0f;
  }
  /// Publication i, as main makes it and as the model applies it.
  static int kind(std::uint32_t i) { return static_cast<int>(i % 5U); }
  static const auto& set_of(std::uint32_t i) { return (i & 1U) != 0U ? C::kSetB : C::kSetA; }
  void publish(std::uint32_t i) {
    switch (kind(i)) {
      case 0: case 1: (void)pub.publish_set(set_of(i)); break;
      case 2: (void)pub.publish_set(set_of(i), C::narrow()); break;
      case 3: (void)pub.publish_set(set_of(i), C::wide()); break;
      default: pub.publish_limits(C::narrow()); break;
    }
  }
  void apply_to_model(std::uint32_t i) {
    switch (kind(i)) {
      case 0: case 1: (void)model.apply(set_of(i)); break;
      case 2: (void)model.apply(set_of(i)); (void)model.set_limits(C::narrow()); break;
      case 3: (void)model.apply(set_of(i)); (void)model.set_limits(C::wide()); break;
      default: (void)model.set_limits(C::narrow()); break;
    }
  }
  /// The interrupt's tick.
  void tick() {
    const bool in_publish = g_in_publish;
    const bool pending = pub.pending();
    const auto sy = C::in(y);
    const auto sr = C::in(r);
    const auto u = pub.step(sr, sy);
    if (pending) {
      apply_to_model(g_publishing);
      g_takes = g_takes + 1U;
      if (in_publish) g_taken_in_publish = g_taken_in_publish + 1U;
    }
    if (in_publish) g_preempted_in_publish = g_preempted_in_publish + 1U;
    const auto u_model = model.step(sr, sy);
    if (C::bits(u) != C::bits(u_model)) g_mismatches = g_mismatches + 1U;
    y += 0.01f * (C::out(u) - y);  // a plant y' = 10 (u - y), Euler at 1 ms
    if (y > 3.9f) y = 3.9f;
    if (y < -3.9f) y = -3.9f;
    r = (g_ticks & 256U) != 0U ? -1.0f : 1.0f;
    g_ticks = g_ticks + 1U;
  }
};

Loop<Q15Case> g_q15;
Loop<FloatCase> g_float;
void (*g_tick)() = nullptr;
void on_systick(std::uint32_t) { g_tick(); }

[[gnu::noinline]] void delay(std::uint32_t n) {
  for (std::uint32_t i = 0; i < n; ++i) asm volatile("");
}

/// One publication, index i: SysTick restarted with this reload, main
/// waits for the previous publication to be taken, then waits `d` loop
/// iterations and publishes. True if a tick preempted the publish call.
template <class C>
bool publish_once(Loop<C>& loop, std::uint32_t reload, std::uint32_t d, std::uint32_t i) {
  board::systick::stop();
  (void)board::systick::start(reload, on_systick, nullptr);
  while (loop.pub.pending()) {
  }
  const std::uint32_t before = g_preempted_in_publish;
  delay(d);
  g_publishing = i;
  g_in_publish = true;
  loop.publish(i);
  g_in_publish = false;
  while (loop.pub.pending()) {
  }
  return g_preempted_in_publish != before;
}

template <class C>
void run(Loop<C>& loop, std::uint32_t period_counts) {
  loop.reset();
  g_publishing = 0;
  g_in_publish = false;
  g_ticks = 0;
  g_mismatches = 0;
  g_preempted_in_publish = 0;
  g_taken_in_publish = 0;
  g_takes = 0;
  // The delay that ends where the tick comes: found per reload by a coarse
  // search (one loop iteration per step), then swept around it, so that
  // the tick lands at each position of the publish call in turn (and,
  // with the reload, between the loop's own steps).
  const std::uint32_t instr_per_period = static_cast<std::uint32_t>(
      static_cast<std::uint64_t>(period_counts) * 1'000'000'000ULL / board::kCoreClockHz);
  const std::uint32_t max_delay = instr_per_period;
  std::uint32_t i = 0, published = 0, hits = 0, searches_failed = 0;
  for (std::uint32_t rel = 0; rel < kReloads; ++rel) {
    const std::uint32_t reload = period_counts + rel;
    std::uint32_t d_hit = max_delay;
    for (std::uint32_t d = 0; d < max_delay; d += 4U) {
      ++published;
      if (publish_once(loop, reload, d, ++i)) {
        d_hit = d;
        break;
      }
    }
    if (d_hit == max_delay) {
      ++searches_failed;
      continue;
    }
    const std::uint32_t lo = d_hit > kSweepBelow ? d_hit - kSweepBelow : 0U;
    for (std::uint32_t d = lo; d < d_hit + kSweepAbove; ++d) {
      ++published;
      if (publish_once(loop, reload, d, ++i)) ++hits;
    }
  }
  board::systick::stop();
  sh::write(C::kName);
  sh::write(": publications ");
  sh::write_uint(published);
  sh::write(", taken ");
  sh::write_uint(g_takes);
  sh::write(", ticks ");
  sh::write_uint(g_ticks);
  sh::write(", ticks inside a publish call ");
  sh::write_uint(g_preempted_in_publish);
  sh::write(" (of which took it: ");
  sh::write_uint(g_taken_in_publish);
  sh::write("), (reload, delay) pairs preempting it ");
  sh::write_uint(hits);
  sh::write(", mismatching ticks ");
  sh::write_uint(g_mismatches);
  sh::write("\n");
  check(g_mismatches == 0, "every tick's command is the old or the new configuration's, bit for bit");
  check(g_takes == published, "every publication taken, once");
  check(searches_failed == 0, "the tick found inside the publish call for every reload");
  check(g_preempted_in_publish >= 100, "the interrupt preempted the publisher at least 100 times");
}

}  // namespace

int main() {
  board::init();
  sh::write("published_target_test on ");
  sh::write(board::kBoardName);
  sh::write("\n");
  // A period of about 8000 instructions: two steps and the plant fit in it
  // on every core (soft float on the Cortex-M0+).
  const std::uint32_t period_counts = static_cast<std::uint32_t>(8000ULL * board::kCoreClockHz / 1'000'000'000ULL);
  g_tick = [] { g_q15.tick(); };
  run(g_q15, period_counts);
  g_tick = [] { g_float.tick(); };
  run(g_float, period_counts);
  return finish("published_target_test");
}
