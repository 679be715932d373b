// On the target: the paper's experiments (closed_loop_experiments.hpp) in
// closed loop, with the plant simulated on the MCU, run by the tick loop from
// the real SysTick interrupt at 1 kHz; ADRC and PIDF, order 1 and 2, float and
// Q15. Prints over semihosting, per experiment:
//   EXPERIMENT <name> ticks=<n> decimation=<d>
//   T <name> <k> <y> <e> <u> every 10th tick: y(k) the plant output rounded
//                            to float and e its rounding error (float bits:
//                            the output is y - e), u(k) the command (float
//                            bits, or Q15 raw)
//   TIMING <name> ...        the tick loop's statistics (SysTick entry to the
//                            end of actuate, with the simulated plant)
// and afterwards the cost of one tick without the plant (CPU load):
//   LOAD core=<m4f|m0plus|m3|m7|m33|rv32> chip=<...> clock_hz=<...> ctrl=<...> arith=<...> insn_per_tick=<x>
// (ctrl=none: the tick loop alone, the command being the measurement).
// The host checker (host/closed_loop_check.cpp) compares the T lines with the
// double-precision reference; this image checks only that the runs work.
//
// No double arithmetic (closed_loop_firmware.hpp; NO_SOFT_DOUBLE checks the
// image): the controllers are configured from compile-time sets, the plant
// runs in float, the means and insn_per_tick are integer ratios.
//
// insn_per_tick: the tick interrupt's handler (SysTick_Handler, or on RISC-V
// the machine-timer handler that the trap handler calls, with the board's
// counter read) calling
// TickLoop::on_tick with measure() reading a recorded measurement and
// actuate() storing the command, as an ADC read and a PWM write would;
// called back to back from main with the tick interrupt off, minus an empty
// call, over the same closed loop (each chunk recorded, then replayed from
// the controller's state before it), timed by board::free_counter: SysTick
// free running at the core clock (under -icount shift=0 one instruction is
// one nanosecond, so it counts instructions) or RISC-V's minstret. The
// exception entry and return (Cortex-M: not instructions) and the RISC-V trap
// handler's register saves are not counted.
#include <cstdint>
#include <cstring>

#include "closed_loop_firmware.hpp"

extern "C" void adrc_closed_loop_empty();
ADRC_BOARD_EMPTY_FUNCTION(adrc_closed_loop_empty);

namespace {

using namespace adrc;
using namespace adrc::target_test;
using namespace adrc::target_test::closed_loop;

/// No controller: the command is the measurement. Its tick is the tick loop's
/// own cost (handler, counter reads, hand-off, statistics, measure, actuate).
struct NoController {
  float step(float, float y) { return y; }
};

/// The replayed ticks' parameters (the reference only, as before the sets).
struct Params {
  float r = static_cast<float>(kClosedLoopR);
};

// ---- Phase 2: the cost of one tick without the plant -------------------------

[[gnu::noipa]] std::uint32_t time_calls(void (*fn)(), int n) {
  const std::uint32_t start = board::free_counter::read();
  for (int i = 0; i < n; ++i) fn();
  return board::free_counter::elapsed(start, board::free_counter::read());
}

constexpr int kChunk = 250;
constexpr int kRepeats = 2;

template <typename S>
S g_recorded[kChunk];
template <typename S>
volatile S g_actuator{};

/// measure() reads the next recorded measurement, actuate() writes the command.
template <typename Ctrl, typename Io>
struct ReplayApp {
  using S = typename Io::Sample;
  Ctrl* ctrl = nullptr;
  S r{};
  int next = 0;
  S measure() { return g_recorded<S>[next++]; }
  S step(const Params&, S y) { return call_step(*ctrl, r, y); }
  void actuate(S u) { g_actuator<S> = u; }
};

/// The tick's cost with `ctrl` (configured), over experiment e's closed loop.
template <typename Ctrl, typename Io, int N>
void run_tick_cost(Ctrl& ctrl, const ClosedLoopExperiment& e, const SampleScales& scales, const char* ctrl_name) {
  using S = typename Io::Sample;
  using App = ReplayApp<Ctrl, Io>;
  using Loop = TickLoop<Params, App, BoardClock>;
  App app;
  app.ctrl = &ctrl;
  app.r = Io::in(static_cast<float>(kClosedLoopR), scales);
  BoardClock clock;
  Loop loop(app, clock, kConfig, Params{});
  check(loop.status() == Status::kOk, "tick loop configuration");
  g_loop = &loop;
  g_loop_tick = tick_thunk<Loop>;
  // Install the handler, then stop the tick interrupt and time with the free
  // counter (SysTick running free on Cortex-M, minstret on RISC-V).
  check(board::start_tick(kTickHz, on_systick), "start_tick");
  board::stop_tick();
  board::free_counter::start();

  FloatPlant<N> plant;
  std::uint64_t tick_counts = 0;
  std::uint64_t empty_counts = 0;
  bool replay_equal = true;
  for (int done = 0; done < e.ticks; done += kChunk) {
    const int n = e.ticks - done < kChunk ? e.ticks - done : kChunk;
    const Ctrl before = ctrl;
    S u{};
    for (int k = 0; k < n; ++k) {  // the closed loop, not timed
      g_recorded<S>[k] = Io::in(plant.y(), scales);
      u = call_step(ctrl, app.r, g_recorded<S>[k]);
      plant.advance(Io::out(u, scales));
    }
    for (int rep = 0; rep < kRepeats; ++rep) {  // the same ticks through the interrupt handler
      ctrl = before;
      app.next = 0;
      tick_counts += time_calls(board::core::kTickInterruptHandler, n);
    }
    replay_equal = replay_equal && g_actuator<S> == u;
    for (int rep = 0; rep < kRepeats; ++rep) empty_counts += time_calls(adrc_closed_loop_empty, n);
  }
  check(replay_equal, "the replayed ticks give the closed loop's commands");
  // Instructions per tick in hundredths: counts * (num / den) / (repeats * ticks).
  const std::uint64_t calls = static_cast<std::uint64_t>(kRepeats) * static_cast<std::uint64_t>(e.ticks);
  const std::uint64_t counts = tick_counts > empty_counts ? tick_counts - empty_counts : 0U;
  Line().str("LOAD core=").str(kCore).str(" chip=").str(kChip).str(" clock_hz=").uint(kChipClockHz)
      .str(" ctrl=").str(ctrl_name).str(" arith=").str(e.arithmetic == Arithmetic::kFloat ? "float" : "q15")
      .str(" insn_per_tick=").ratio(counts * kFreeCounter.num, calls * kFreeCounter.den, 2).write();
}

template <const auto& Table, std::size_t I>
struct TickCostRun {
  static void run() {
    using X = ExperimentAt<Table, I>;
    typename X::Ctrl ctrl;
    check(ctrl.configure(X::kSet) == Status::kOk, X::e.name);
    char name[8] = {};
    std::memcpy(name, X::e.name, 5);  // "adrc1", "pidf2", ...
    run_tick_cost<typename X::Ctrl, typename X::Io, X::e.design.order>(ctrl, X::e, X::kScales, name);
  }
};

}  // namespace

int main() {
  board::init();
  Line().str("closed_loop_target_test on ").str(board::kBoardName).str(", core ").str(kCore).str(", counter ")
      .uint(board::kCounterHz).str(" Hz, tick 1 kHz, h = 1 ms, r = 1").write();
  for_each_experiment<kClosedLoopExperiments, ClosedLoopRun>();
  for_each_experiment<kClosedLoopExperiments, TickCostRun>();
  NoController none;
  constexpr SampleScales kScales = sample_scales(kClosedLoopScaling1);
  run_tick_cost<NoController, FloatIo, 1>(none, kClosedLoopExperiments[0], kScales, "none");
  return finish("closed_loop_target_test");
}
