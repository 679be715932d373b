// On the target: the tick loop driven by the real tick interrupt at 1 kHz
// (SysTick; RISC-V: the machine timer)
// for 100 ticks, running the paper's ADRC in float on the simulated plant;
// main() hands over a new set-point after 50 ticks. Reports the execution
// time per tick (min/max/mean, in counter counts and in instructions: under
// QEMU -icount shift=0 one instruction is one nanosecond) and the mean cost
// of the step alone and of on_tick back to back, over 1000 calls.
#include <cstdint>

#include "adrc/board/core.hpp"
#include "adrc/tick_loop.hpp"
#include "board.hpp"
#include "paper_loop.hpp"
#include "target_check.hpp"

namespace {

using namespace adrc;
using namespace adrc::target_test;

constexpr std::uint32_t kTickHz = 1000;
constexpr std::uint32_t kTicks = 100;
constexpr std::uint32_t kSwitchAfterTicks = 50;
constexpr std::uint32_t kBenchCalls = 1000;
constexpr TickLoopConfig kConfig = tick_loop_config(board::kCounterHz, kTickHz);
static_assert(validate(kConfig) == Status::kOk);
// The tick runs at the h the paper's controller was designed for.
static_assert(check_sample_period(kConfig, board::kCounterHz, adrc::Seconds{kPaperSamplePeriod_s}) == Status::kOk);

struct Params {
  float setpoint_r = 1.0f;
};

struct PaperApp {
  PaperAdrc<float> controller{adrc_gains(kPaperDesign),
                              discrete_observer(kPaperDesign, kPaperSamplePeriod_s), kPaperDesign.b0};
  FirstOrderPlant<float> plant{1.0, 1.0, kPaperSamplePeriod_s};
  std::uint32_t steps = 0;
  std::uint32_t first_step_with_new_setpoint = 0;

  float measure() const { return plant.y; }
  float step(const Params& params, float y) {
    ++steps;
    if (params.setpoint_r != 1.0f && first_step_with_new_setpoint == 0) {
      first_step_with_new_setpoint = steps;
    }
    return controller.update(params.setpoint_r, y);
  }
  void actuate(float u) { plant.apply(u); }
};

struct BoardClock {
  std::uint32_t now() const { return board::cycle_count(); }
};

// Built by the start-up's static constructors.
PaperApp g_app;
BoardClock g_clock;
TickLoop<Params, PaperApp, BoardClock> g_loop{g_app, g_clock, kConfig, Params{}};

void on_systick(std::uint32_t now) { g_loop.on_tick(now); }

// counts of the counter -> instructions (ns of virtual time under -icount shift=0).
double to_instructions(double counts) { return counts * 1e9 / static_cast<double>(board::kCounterHz); }

void write_fixed(double value) {  // two decimals, value >= 0
  const auto hundredths = static_cast<std::uint64_t>(value * 100.0 + 0.5);
  sh::write_uint(hundredths / 100U);
  sh::write(".");
  if (hundredths % 100U < 10U) sh::write("0");
  sh::write_uint(hundredths % 100U);
}

void report(const char* what, double counts) {
  sh::write(what);
  write_fixed(counts);
  sh::write(" counts = ");
  write_fixed(to_instructions(counts));
  sh::write(" instructions\n");
}

void run_ticks() {
  check(g_loop.status() == Status::kOk, "tick loop configuration");
  check(board::start_tick(kTickHz, on_systick), "start_tick(1 kHz)");
  std::uint32_t published = 0;
  while (g_loop.stats().ticks < kTicks) {
    board::core::wait_for_interrupt();
    if (published == 0 && g_loop.stats().ticks >= kSwitchAfterTicks) {
      published = g_loop.publish(Params{2.0f});
    }
  }
  board::stop_tick();

  const TickStats stats = g_loop.stats();
  sh::write("tick loop: ");
  sh::write_uint(stats.ticks);
  sh::write(" ticks at 1 kHz from the tick interrupt, period ");
  sh::write_uint(kConfig.period_counts);
  sh::write(" counts\n");
  report("  min  ", stats.min_counts);
  report("  max  ", stats.max_counts);
  report("  mean ", stats.mean_counts());
  sh::write("  overruns ");
  sh::write_uint(stats.overruns());
  sh::write(" (reentries ");
  sh::write_uint(stats.reentries);
  sh::write(", missed ");
  sh::write_uint(stats.missed_ticks);
  sh::write(", overlong ");
  sh::write_uint(stats.overlong);
  sh::write(")\n");

  check(stats.ticks == kTicks, "exactly 100 ticks ran");
  check(g_app.steps == kTicks, "the step ran once per tick");
  check(stats.overruns() == 0, "no overruns");
  check(stats.min_counts > 0 && stats.min_counts <= stats.max_counts, "0 < min <= max");
  check(stats.mean_counts() >= stats.min_counts && stats.mean_counts() <= stats.max_counts,
        "min <= mean <= max");
  check(stats.max_counts < kConfig.period_counts / 10, "a tick takes under 10 % of its period");
  check(published == 1 && g_loop.applied_sequence() == published, "the tick took up publication 1");
  check(g_app.first_step_with_new_setpoint == kSwitchAfterTicks + 1,
        "the new set-point is in force from tick 51");

  // The same 100 steps in main, switching at the same tick: the interrupt
  // computed what main computes (within rounding: the two copies of the
  // inlined step may fuse multiply-adds differently).
  PaperApp replay;
  Params params;
  for (std::uint32_t k = 1; k <= kTicks; ++k) {
    if (k == kSwitchAfterTicks + 1) params.setpoint_r = 2.0f;
    replay.actuate(replay.step(params, replay.measure()));
  }
  check_rel(static_cast<double>(g_app.plant.y), static_cast<double>(replay.plant.y), 1e-6,
            "plant y after 100 ticks, ISR vs main replay");
}

// Back to back, with the counter running (tick with no handler): the mean
// cost per call with 1/1000 of a count's resolution. The idle tick adds one
// short interrupt per period to the total.
void run_bench() {
  check(board::start_tick(kTickHz, nullptr), "start_tick (counter only)");
  PaperApp app;
  Params params;
  std::uint32_t start = board::cycle_count();
  for (std::uint32_t i = 0; i < kBenchCalls; ++i) app.actuate(app.step(params, app.measure()));
  const std::uint32_t step_counts = board::cycle_count() - start;

  PaperApp loop_app;
  BoardClock clock;
  TickLoop<Params, PaperApp, BoardClock> loop{loop_app, clock, kConfig, Params{}};
  check(loop.status() == Status::kOk, "bench: tick loop configuration");
  start = board::cycle_count();
  for (std::uint32_t i = 0; i < kBenchCalls; ++i) loop.on_tick(board::cycle_count());
  const std::uint32_t tick_counts = board::cycle_count() - start;
  board::stop_tick();

  sh::write("back to back, mean of 1000 calls:\n");
  report("  measure+step+actuate ", static_cast<double>(step_counts) / kBenchCalls);
  report("  on_tick              ", static_cast<double>(tick_counts) / kBenchCalls);
  check(loop.stats().ticks == kBenchCalls, "bench: 1000 ticks recorded");
  check(tick_counts > step_counts, "on_tick costs more than the step alone");
}

}  // namespace

int main() {
  board::init();
  sh::write("tick_loop_target_test on ");
  sh::write(board::kBoardName);
  sh::write(", counter at ");
  sh::write_uint(board::kCounterHz);
  sh::write(board::cycle_counter_is_dwt() ? " Hz (DWT)" : " Hz (SysTick)");
  sh::write(", clock configured: ");
  sh::write(board::clock_configured() ? "yes\n" : "no\n");
  run_ticks();
  run_bench();
  return finish("tick_loop_target_test");
}
