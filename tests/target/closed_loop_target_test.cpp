// On the target: the paper's experiments (closed_loop_experiments.hpp) in
// closed loop, with the plant simulated on the MCU, run by the tick loop from
// the real SysTick interrupt at 1 kHz; ADRC and PIDF, order 1 and 2, float and
// Q15. Prints over semihosting, per experiment:
//   EXPERIMENT <name> ticks=<n> decimation=<d>
//   T <name> <k> <y> <u>     every 10th tick: y(k) the plant output (double
//                            bits), u(k) the command (float bits, or Q15 raw)
//   TIMING <name> ...        the tick loop's statistics (SysTick entry to the
//                            end of actuate, with the simulated plant)
// and afterwards the cost of one tick without the plant (CPU load):
//   LOAD core=<m4f|m0plus|m3|m7|m33|rv32> chip=<...> clock_hz=<...> ctrl=<...> arith=<...> insn_per_tick=<x>
// (ctrl=none: the tick loop alone, the command being the measurement).
// The host checker (host/closed_loop_check.cpp) compares the T lines with the
// double-precision reference; this image checks only that the runs work.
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
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/board/core.hpp"
#include "adrc/discretization.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/tick_loop.hpp"
#include "board.hpp"
#include "adrc/board/free_counter.hpp"  // after board.hpp, whose clock it uses
#include "closed_loop_experiments.hpp"
#include "target_check.hpp"

extern "C" void adrc_closed_loop_empty();
ADRC_BOARD_EMPTY_FUNCTION(adrc_closed_loop_empty);

namespace {

using namespace adrc;
using namespace adrc::target_test;

#if defined(__ARM_ARCH_6M__)
constexpr const char* kCore = "m0plus";
constexpr const char* kChip = "RP2040";
constexpr double kChipClockHz = kRp2040ClockHz;
#elif defined(__riscv)
constexpr const char* kCore = "rv32";
constexpr const char* kChip = "ESP32-C3";
constexpr double kChipClockHz = kEsp32c3ClockHz;
#elif defined(__ARM_ARCH_8M_MAIN__)
constexpr const char* kCore = "m33";
constexpr const char* kChip = "RP2350";
constexpr double kChipClockHz = kRp2350ClockHz;
#elif defined(__ARM_ARCH_7M__)
constexpr const char* kCore = "m3";
constexpr const char* kChip = "STM32F103";
constexpr double kChipClockHz = kStm32f103ClockHz;
#elif defined(__ARM_FP) && (__ARM_FP & 8)
constexpr const char* kCore = "m7";
constexpr const char* kChip = "STM32H743";
constexpr double kChipClockHz = kStm32h743ClockHz;
#else
constexpr const char* kCore = "m4f";
constexpr const char* kChip = "STM32F405";
constexpr double kChipClockHz = kStm32f405ClockHz;
#endif

constexpr std::uint32_t kTickHz = 1000;
constexpr TickLoopConfig kConfig = tick_loop_config(board::kCounterHz, kTickHz);
static_assert(validate(kConfig) == Status::kOk);
// The tick runs at the h every experiment's controller is designed for.
static_assert(check_sample_period(kConfig, board::kCounterHz, adrc::Seconds{kClosedLoopH_s}) == Status::kOk);
constexpr double kInstructionsPerCount = 1e9 / static_cast<double>(board::kCounterHz);  // the tick loop's counter

// ---- Output lines, built in a buffer and written with one semihosting call --
class Line {
 public:
  Line& str(const char* s) {
    while (*s != '\0' && n_ < sizeof(text_) - 1) text_[n_++] = *s++;
    return *this;
  }
  Line& uint(std::uint64_t v) {
    char digits[21];
    int i = 0;
    do {
      digits[i++] = static_cast<char>('0' + v % 10U);
      v /= 10U;
    } while (v != 0U);
    while (i > 0 && n_ < sizeof(text_) - 1) text_[n_++] = digits[--i];
    return *this;
  }
  Line& sint(std::int64_t v) {
    if (v < 0) {
      str("-");
      return uint(0U - static_cast<std::uint64_t>(v));
    }
    return uint(static_cast<std::uint64_t>(v));
  }
  Line& hex(std::uint64_t v, int digits = 8) {
    str("0x");
    for (int i = digits - 1; i >= 0; --i) {
      const auto nibble = static_cast<std::uint32_t>(v >> (4 * i)) & 0xFU;
      const char c[2] = {static_cast<char>(nibble < 10U ? '0' + nibble : 'a' + nibble - 10U), '\0'};
      str(c);
    }
    return *this;
  }
  Line& fixed(double v, int decimals) {  // rounded to nearest
    if (v < 0.0) {
      str("-");
      v = -v;
    }
    std::uint64_t scale = 1;
    for (int i = 0; i < decimals; ++i) scale *= 10U;
    const auto scaled = static_cast<std::uint64_t>(v * static_cast<double>(scale) + 0.5);
    uint(scaled / scale);
    if (decimals > 0) {
      str(".");
      for (std::uint64_t d = scale / 10U; d > 0U; d /= 10U) uint((scaled / d) % 10U);
    }
    return *this;
  }
  void write() {
    text_[n_++] = '\n';
    text_[n_] = '\0';
    sh::write(text_);
    n_ = 0;
  }

 private:
  char text_[160] = {};
  std::size_t n_ = 0;
};

// ---- Plant and samples -------------------------------------------------------

std::uint64_t double_bits(double d) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &d, sizeof(bits));
  return bits;
}

/// K/(T s + 1) or K/(T^2 s^2 + 2 D T s + 1), K = T = D = 1, exact ZOH, in
/// double (soft-float on both cores), so that the comparison with the host
/// measures the controller's arithmetic, not the plant's.
class Plant {
 public:
  Plant(int order, double h) {
    if (order == 1) {
      const FirstOrderFilter f = discretize_first_order(1.0, h);
      a00_ = f.a;
      b0_ = f.b;
    } else {
      const SecondOrderFilter f = discretize_second_order(1.0, 1.0, h);
      a00_ = f.ad[0][0];
      a01_ = f.ad[0][1];
      a10_ = f.ad[1][0];
      a11_ = f.ad[1][1];
      b0_ = f.bd[0];
      b1_ = f.bd[1];
    }
  }
  [[nodiscard]] double y() const { return x0_; }
  void advance(double u) {
    const double x0 = a00_ * x0_ + a01_ * x1_ + b0_ * u;
    x1_ = a10_ * x0_ + a11_ * x1_ + b1_ * u;
    x0_ = x0;
  }

 private:
  double a00_ = 0.0, a01_ = 0.0, a10_ = 0.0, a11_ = 0.0, b0_ = 0.0, b1_ = 0.0;
  double x0_ = 0.0, x1_ = 0.0;
};

struct FloatIo {
  using Sample = float;
  static Sample in(double v, const Q15Scaling&) { return static_cast<float>(v); }
  static double out(Sample u, const Q15Scaling&) { return static_cast<double>(u); }
  static std::uint32_t bits(Sample u) { return float_bits(u); }
};
struct Q15Io {
  using Sample = std::int16_t;
  static Sample in(double v, const Q15Scaling& s) { return Q15::from_double(v / s.y_full_scale).raw(); }
  static double out(Sample u, const Q15Scaling& s) { return Q15::from_raw(u).to_double() * s.u_full_scale; }
  static std::uint32_t bits(Sample u) { return static_cast<std::uint32_t>(static_cast<std::int32_t>(u)); }
};

template <int N>
Status configure(Adrc<float, N>& c, const ClosedLoopExperiment& e) {
  return c.configure(e.design, adrc::Seconds{kClosedLoopH_s});
}
template <int N>
Status configure(Pidf<float, N>& c, const ClosedLoopExperiment& e) {
  return c.configure(e.design, adrc::Seconds{kClosedLoopH_s});
}
template <int N>
Status configure(Q15Adrc<N>& c, const ClosedLoopExperiment& e) {
  return c.configure(design_q15_adrc<N>(e.design, adrc::Seconds{kClosedLoopH_s}, e.scaling));
}
template <int N>
Status configure(Q15Pidf<N>& c, const ClosedLoopExperiment& e) {
  return c.configure(design_q15_pidf<N>(e.design, adrc::Seconds{kClosedLoopH_s}, e.scaling));
}

/// No controller: the command is the measurement. Its tick is the tick loop's
/// own cost (handler, counter reads, hand-off, statistics, measure, actuate).
struct NoController {
  float step(float, float y) { return y; }
};
Status configure(NoController&, const ClosedLoopExperiment&) { return Status::kOk; }

template <typename Ctrl, typename S>
S call_step(Ctrl& c, S r, S y) {
  if constexpr (std::is_same_v<S, float>) {
    return c.step(r, y);
  } else {
    return c.step(Q15::from_raw(r), Q15::from_raw(y)).raw();
  }
}

struct Params {
  float r = static_cast<float>(kClosedLoopR);
};

struct BoardClock {
  std::uint32_t now() const { return board::cycle_count(); }
};

// The tick handler calls the current loop through these.
void* g_loop = nullptr;
void (*g_loop_tick)(void*, std::uint32_t) = nullptr;
template <typename Loop>
void tick_thunk(void* loop, std::uint32_t now) {
  static_cast<Loop*>(loop)->on_tick(now);
}
void on_systick(std::uint32_t now) { g_loop_tick(g_loop, now); }

// ---- Phase 1: the closed loop from the SysTick interrupt ----------------------

struct Record {
  std::int32_t k;
  std::uint32_t u;
  double y;
};
constexpr std::uint32_t kRing = 64;  // records between two wake-ups of main: 1
Record g_ring[kRing];
std::atomic<std::uint32_t> g_ring_head{0};  // written by the tick
std::atomic<std::uint32_t> g_ring_tail{0};  // written by main
std::atomic<std::uint32_t> g_ring_lost{0};

template <typename Ctrl, typename Io>
class LiveApp {
 public:
  using S = typename Io::Sample;
  LiveApp(Ctrl& ctrl, const ClosedLoopExperiment& e) : ctrl_(ctrl), e_(e), plant_(e.design.order, kClosedLoopH_s) {}

  S measure() const { return Io::in(plant_.y(), e_.scaling); }
  S step(const Params& p, S y) {
    const std::int32_t k = done_.load(std::memory_order_relaxed);
    if (k >= e_.ticks) {  // a tick after the last one: the experiment is over
      stepped_ = false;
      return S{};
    }
    const S u = call_step(ctrl_, Io::in(static_cast<double>(p.r), e_.scaling), y);
    if (k % kClosedLoopDecimation == 0) {
      const std::uint32_t head = g_ring_head.load(std::memory_order_relaxed);
      if (head - g_ring_tail.load(std::memory_order_acquire) < kRing) {
        g_ring[head % kRing] = {k, Io::bits(u), plant_.y()};
        g_ring_head.store(head + 1U, std::memory_order_release);
      } else {
        g_ring_lost.store(g_ring_lost.load(std::memory_order_relaxed) + 1U, std::memory_order_relaxed);
      }
    }
    stepped_ = true;
    done_.store(k + 1, std::memory_order_release);
    return u;
  }
  void actuate(S u) {
    if (stepped_) plant_.advance(Io::out(u, e_.scaling));
  }
  [[nodiscard]] std::int32_t done() const { return done_.load(std::memory_order_acquire); }
  [[nodiscard]] double y() const { return plant_.y(); }

 private:
  Ctrl& ctrl_;
  const ClosedLoopExperiment& e_;
  Plant plant_;
  bool stepped_ = false;
  std::atomic<std::int32_t> done_{0};
};

void drain(const ClosedLoopExperiment& e) {
  Line line;
  for (;;) {
    const std::uint32_t tail = g_ring_tail.load(std::memory_order_relaxed);
    if (tail == g_ring_head.load(std::memory_order_acquire)) return;
    const Record r = g_ring[tail % kRing];
    g_ring_tail.store(tail + 1U, std::memory_order_release);
    line.str("T ").str(e.name).str(" ").sint(r.k).str(" ").hex(double_bits(r.y), 16).str(" ");
    if (e.arithmetic == Arithmetic::kFloat) {
      line.hex(r.u);
    } else {
      line.sint(static_cast<std::int32_t>(r.u));
    }
    line.write();
  }
}

template <typename Ctrl, typename Io>
void run_closed_loop(const ClosedLoopExperiment& e) {
  Ctrl ctrl;
  check(configure(ctrl, e) == Status::kOk, e.name);
  using App = LiveApp<Ctrl, Io>;
  using Loop = TickLoop<Params, App, BoardClock>;
  App app(ctrl, e);
  BoardClock clock;
  Loop loop(app, clock, kConfig, Params{});
  check(loop.status() == Status::kOk, "tick loop configuration");
  g_loop = &loop;
  g_loop_tick = tick_thunk<Loop>;
  g_ring_head.store(0U);
  g_ring_tail.store(0U);
  g_ring_lost.store(0U);
  Line().str("EXPERIMENT ").str(e.name).str(" ticks=").sint(e.ticks).str(" decimation=")
      .sint(kClosedLoopDecimation).write();

  check(board::start_tick(kTickHz, on_systick), "start_tick(1 kHz)");
  while (app.done() < e.ticks) {
    board::core::wait_for_interrupt();
    drain(e);
  }
  board::stop_tick();
  drain(e);

  const TickStats s = loop.stats();
  Line().str("TIMING ").str(e.name).str(" ticks=").uint(s.ticks).str(" counter_hz=").uint(board::kCounterHz)
      .str(" min=").uint(s.min_counts).str(" max=").uint(s.max_counts).str(" mean=").fixed(s.mean_counts(), 2)
      .str(" counts, mean=").fixed(s.mean_counts() * kInstructionsPerCount, 1)
      .str(" instructions with the simulated plant, overruns=").uint(s.overruns()).write();
  check(s.overruns() == 0, "no overruns");
  check(g_ring_lost.load() == 0U, "every 10th tick printed");
  check(s.ticks >= static_cast<std::uint64_t>(e.ticks), "every tick ran");
  check(app.y() > 0.99 && app.y() < 1.01, "y settles at r = 1");
}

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

template <typename Ctrl, typename Io>
void run_tick_cost(const ClosedLoopExperiment& e, const char* ctrl_name) {
  using S = typename Io::Sample;
  using App = ReplayApp<Ctrl, Io>;
  using Loop = TickLoop<Params, App, BoardClock>;
  Ctrl ctrl;
  check(configure(ctrl, e) == Status::kOk, e.name);
  App app;
  app.ctrl = &ctrl;
  app.r = Io::in(kClosedLoopR, e.scaling);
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

  Plant plant(e.design.order, kClosedLoopH_s);
  std::uint64_t tick_counts = 0;
  std::uint64_t empty_counts = 0;
  bool replay_equal = true;
  for (int done = 0; done < e.ticks; done += kChunk) {
    const int n = e.ticks - done < kChunk ? e.ticks - done : kChunk;
    const Ctrl before = ctrl;
    S u{};
    for (int k = 0; k < n; ++k) {  // the closed loop, not timed
      g_recorded<S>[k] = Io::in(plant.y(), e.scaling);
      u = call_step(ctrl, app.r, g_recorded<S>[k]);
      plant.advance(Io::out(u, e.scaling));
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
  const double per_tick = static_cast<double>(tick_counts - empty_counts) * board::free_counter::kInstructionsPerCount /
                          (static_cast<double>(kRepeats) * e.ticks);
  Line().str("LOAD core=").str(kCore).str(" chip=").str(kChip).str(" clock_hz=").fixed(kChipClockHz, 0)
      .str(" ctrl=").str(ctrl_name).str(" arith=").str(e.arithmetic == Arithmetic::kFloat ? "float" : "q15")
      .str(" insn_per_tick=").fixed(per_tick, 2).write();
}

template <template <typename, typename> class Run>
void for_each_experiment() {
  for (const auto& e : kClosedLoopExperiments) {
    const bool adrc = e.controller == Controller::kAdrc;
    const bool q15 = e.arithmetic == Arithmetic::kQ15;
    const bool one = e.design.order == 1;
    if (adrc && !q15) one ? Run<Adrc<float, 1>, FloatIo>::run(e) : Run<Adrc<float, 2>, FloatIo>::run(e);
    if (!adrc && !q15) one ? Run<Pidf<float, 1>, FloatIo>::run(e) : Run<Pidf<float, 2>, FloatIo>::run(e);
    if (adrc && q15) one ? Run<Q15Adrc<1>, Q15Io>::run(e) : Run<Q15Adrc<2>, Q15Io>::run(e);
    if (!adrc && q15) one ? Run<Q15Pidf<1>, Q15Io>::run(e) : Run<Q15Pidf<2>, Q15Io>::run(e);
  }
}

template <typename Ctrl, typename Io>
struct ClosedLoop {
  static void run(const ClosedLoopExperiment& e) { run_closed_loop<Ctrl, Io>(e); }
};
template <typename Ctrl, typename Io>
struct TickCost {
  static void run(const ClosedLoopExperiment& e) {
    char name[8] = {};
    std::memcpy(name, e.name, 5);  // "adrc1", "pidf2", ...
    run_tick_cost<Ctrl, Io>(e, name);
  }
};

}  // namespace

int main() {
  board::init();
  Line().str("closed_loop_target_test on ").str(board::kBoardName).str(", core ").str(kCore).str(", counter ")
      .uint(board::kCounterHz).str(" Hz, tick 1 kHz, h = 1 ms, r = 1").write();
  for_each_experiment<ClosedLoop>();
  for_each_experiment<TickCost>();
  run_tick_cost<NoController, FloatIo>(kClosedLoopExperiments[0], "none");
  return finish("closed_loop_target_test");
}
