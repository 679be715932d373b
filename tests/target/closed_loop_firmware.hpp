// The closed-loop firmware's parts (closed_loop_target_test.cpp and
// gain_scheduling_target_test.cpp): output lines, the plant simulated on the
// MCU, the samples, the compile-time coefficient sets of the experiments
// (closed_loop_experiments.hpp) and the closed loop run from the SysTick
// tick loop.
//
// No double arithmetic at run time (the images are built with
// NO_SOFT_DOUBLE: a post-build check fails if one links a double routine of
// libgcc): every controller is configured from a set designed at compile
// time, the plant runs in float with its coefficients computed at compile
// time in double, and every printed number is an integer (y as float bits,
// means and loads as integer ratios rounded to nearest).
#pragma once

#include <atomic>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <type_traits>
#include <utility>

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

namespace adrc::target_test::closed_loop {

#if defined(__ARM_ARCH_6M__)
inline constexpr const char* kCore = "m0plus";
inline constexpr const char* kChip = "RP2040";
inline constexpr double kChipClock = kRp2040ClockHz;
#elif defined(__riscv)
inline constexpr const char* kCore = "rv32";
inline constexpr const char* kChip = "ESP32-C3";
inline constexpr double kChipClock = kEsp32c3ClockHz;
#elif defined(__ARM_ARCH_8M_MAIN__)
inline constexpr const char* kCore = "m33";
inline constexpr const char* kChip = "RP2350";
inline constexpr double kChipClock = kRp2350ClockHz;
#elif defined(__ARM_ARCH_7M__)
inline constexpr const char* kCore = "m3";
inline constexpr const char* kChip = "STM32F103";
inline constexpr double kChipClock = kStm32f103ClockHz;
#elif defined(__ARM_FP) && (__ARM_FP & 8)
inline constexpr const char* kCore = "m7";
inline constexpr const char* kChip = "STM32H743";
inline constexpr double kChipClock = kStm32h743ClockHz;
#else
inline constexpr const char* kCore = "m4f";
inline constexpr const char* kChip = "STM32F405";
inline constexpr double kChipClock = kStm32f405ClockHz;
#endif
/// The real chip's clock, for the CPU load (an integer: printed as one).
inline constexpr auto kChipClockHz = static_cast<std::uint32_t>(kChipClock);
static_assert(static_cast<double>(kChipClockHz) == kChipClock);

inline constexpr std::uint32_t kTickHz = 1000;
inline constexpr TickLoopConfig kConfig = tick_loop_config(board::kCounterHz, kTickHz);
static_assert(validate(kConfig) == Status::kOk);
// The tick runs at the h every experiment's controller is designed for.
static_assert(check_sample_period(kConfig, board::kCounterHz, kClosedLoopH) == Status::kOk);

/// A count of a counter at `hz` is 1e9 / hz instructions under -icount
/// shift=0: num / den, reduced so that the products below stay far inside
/// 64 bits.
struct InstructionsPerCount {
  std::uint64_t num;
  std::uint64_t den;
};
constexpr InstructionsPerCount instructions_per_count(std::uint64_t hz) {
  const std::uint64_t g = std::gcd(std::uint64_t{1'000'000'000}, hz);
  return {1'000'000'000 / g, hz / g};
}
/// The tick loop's counter (board::cycle_count, at board::kCounterHz).
inline constexpr InstructionsPerCount kTickCounter = instructions_per_count(board::kCounterHz);
/// board::free_counter (SysTick at the core clock; RISC-V: minstret, one per instruction).
#if defined(__arm__)
inline constexpr InstructionsPerCount kFreeCounter = instructions_per_count(board::kCoreClockHz);
#else
inline constexpr InstructionsPerCount kFreeCounter{1, 1};
#endif
static_assert(static_cast<double>(kFreeCounter.num) / static_cast<double>(kFreeCounter.den) ==
              board::free_counter::kInstructionsPerCount);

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
  /// num / den with `decimals` decimals, rounded to nearest (ties up), in
  /// integers; den > 0, num * 10^decimals below 2^64.
  Line& ratio(std::uint64_t num, std::uint64_t den, int decimals) {
    std::uint64_t scale = 1;
    for (int i = 0; i < decimals; ++i) scale *= 10U;
    const std::uint64_t scaled = (num * scale + den / 2U) / den;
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

// ---- Plant -------------------------------------------------------------------

/// The plant's ZOH map in deviation form, x(k+1) = x(k) + (A - I) x(k) + B u(k):
/// A - I and B in float, from the exact ZOH in double at compile time
/// (discretize_first_order / discretize_second_order are constexpr). A - I,
/// not A: its entries are about h and h^2 / 2, which float keeps to 24 bits,
/// where A's diagonal 1 - h^2 / 2 would lose them.
struct PlantCoefficients {
  float a00m1 = 0.0F, a01 = 0.0F, a10 = 0.0F, a11m1 = 0.0F, b0 = 0.0F, b1 = 0.0F;
};

/// K/(T s + 1) or K/(T^2 s^2 + 2 D T s + 1), K = T = D = 1, at h.
constexpr PlantCoefficients plant_coefficients(int order, double h) {
  PlantCoefficients c;
  if (order == 1) {
    const FirstOrderFilter f = discretize_first_order(1.0, h);
    c.a00m1 = static_cast<float>(-f.b);  // a - 1 = -(1 - a), which f.b holds from expm1
    c.b0 = static_cast<float>(f.b);
  } else {
    const SecondOrderFilter f = discretize_second_order(1.0, 1.0, h);
    c.a00m1 = static_cast<float>(f.ad[0][0] - 1.0);  // exact in double (Sterbenz)
    c.a01 = static_cast<float>(f.ad[0][1]);
    c.a10 = static_cast<float>(f.ad[1][0]);
    c.a11m1 = static_cast<float>(f.ad[1][1] - 1.0);
    c.b0 = static_cast<float>(f.bd[0]);
    c.b1 = static_cast<float>(f.bd[1]);
  }
  return c;
}
inline constexpr PlantCoefficients kPlant1 = plant_coefficients(1, kClosedLoopH_s);
inline constexpr PlantCoefficients kPlant2 = plant_coefficients(2, kClosedLoopH_s);

/// A float sum with Kahan's compensation: the value is hi - lo, `hi` it
/// rounded to float, `lo` the rounding error of the additions (to be taken
/// off the next increment). Keeps the state to about one ulp of hi over the
/// 15000 ticks, where plain float additions of increments 1e-3 times smaller
/// than the state could lose 15000 half-ulps; hi - lo (printed as both)
/// carries about 48 bits, so that the host compares the plant's state, not
/// its rounding to float.
struct CompensatedFloat {
  float hi = 0.0F;
  float lo = 0.0F;
  void add(float d) {
    const float corrected = d - lo;
    const float sum = hi + corrected;
    lo = (sum - hi) - corrected;
    hi = sum;
  }
};

/// The plant of order N in float (soft-float on the cores without an FPU).
template <int N>
class FloatPlant {
 public:
  /// The output rounded to float (what the sensor reads).
  [[nodiscard]] float y() const { return x0_.hi; }
  /// The output's rounding error: y() - y_error() is the state to about 48 bits.
  [[nodiscard]] float y_error() const { return x0_.lo; }
  /// Holds u over one sample period.
  void advance(float u) {
    if constexpr (N == 1) {
      x0_.add(kPlant1.a00m1 * x0_.hi + kPlant1.b0 * u);
    } else {
      const float d0 = kPlant2.a00m1 * x0_.hi + kPlant2.a01 * x1_.hi + kPlant2.b0 * u;
      const float d1 = kPlant2.a10 * x0_.hi + kPlant2.a11m1 * x1_.hi + kPlant2.b1 * u;
      x0_.add(d0);
      x1_.add(d1);
    }
  }

 private:
  CompensatedFloat x0_{};
  CompensatedFloat x1_{};
};

// ---- Samples -------------------------------------------------------------------

/// The Q15 full scales as float factors (computed at compile time).
struct SampleScales {
  float y_to_raw = 1.0F;  ///< 32768 / Y
  float raw_to_u = 1.0F;  ///< U / 32768
};
constexpr SampleScales sample_scales(const Q15Scaling& s) {
  return {static_cast<float>(32768.0 / s.y_full_scale), static_cast<float>(s.u_full_scale / 32768.0)};
}

struct FloatIo {
  using Sample = float;
  static Sample in(float v, const SampleScales&) { return v; }
  static float out(Sample u, const SampleScales&) { return u; }
  static std::uint32_t bits(Sample u) { return float_bits(u); }
};
/// In float: v / Y * 2^15 rounded to nearest (ties away from zero) and
/// saturated; raw / 2^15 * U.
struct Q15Io {
  using Sample = std::int16_t;
  static Sample in(float v, const SampleScales& s) {
    const float x = v * s.y_to_raw;
    if (!(x < 32767.0F)) return 32767;  // and NaN
    if (x <= -32768.0F) return -32768;
    return static_cast<Sample>(static_cast<std::int32_t>(x < 0.0F ? x - 0.5F : x + 0.5F));
  }
  static float out(Sample u, const SampleScales& s) { return static_cast<float>(u) * s.raw_to_u; }
  static std::uint32_t bits(Sample u) { return static_cast<std::uint32_t>(static_cast<std::int32_t>(u)); }
};

template <typename Ctrl, typename S>
S call_step(Ctrl& c, S r, S y) {
  if constexpr (std::is_same_v<S, float>) {
    return c.step(r, y);
  } else {
    return c.step(Q15::from_raw(r), Q15::from_raw(y)).raw();
  }
}

// ---- The experiments' controllers and their compile-time sets -----------------

template <Controller C, Arithmetic A, int N>
struct ControllerOf;
template <int N>
struct ControllerOf<Controller::kAdrc, Arithmetic::kFloat, N> {
  using type = Adrc<float, N>;
  using Io = FloatIo;
};
template <int N>
struct ControllerOf<Controller::kPidf, Arithmetic::kFloat, N> {
  using type = Pidf<float, N>;
  using Io = FloatIo;
};
template <int N>
struct ControllerOf<Controller::kAdrc, Arithmetic::kQ15, N> {
  using type = Q15Adrc<N>;
  using Io = Q15Io;
};
template <int N>
struct ControllerOf<Controller::kPidf, Arithmetic::kQ15, N> {
  using type = Q15Pidf<N>;
  using Io = Q15Io;
};

/// The experiment's set for `design` (no limits), in double: call it in a
/// constant expression only.
template <typename Ctrl>
constexpr Designed<typename Ctrl::Coefficients> design_set(const ClosedLoopExperiment& e, const AdrcDesign& design) {
  if constexpr (std::is_same_v<Ctrl, Q15Adrc<Ctrl::kOrder>> || std::is_same_v<Ctrl, Q15Pidf<Ctrl::kOrder>>) {
    return Ctrl::design(design, kClosedLoopH, e.scaling);
  } else {
    return Ctrl::design(design, kClosedLoopH);
  }
}

/// Experiment I of `table` (kClosedLoopExperiments or kGainSchedulingExperiments)
/// at compile time: its controller, samples and coefficient sets.
template <const auto& Table, std::size_t I>
struct ExperimentAt {
  static constexpr const ClosedLoopExperiment& e = Table[I];
  using Kind = ControllerOf<e.controller, e.arithmetic, e.design.order>;
  using Ctrl = typename Kind::type;
  using Io = typename Kind::Io;
  using Set = Designed<typename Ctrl::Coefficients>;
  static constexpr Set kSet = design_set<Ctrl>(e, e.design);
  static constexpr Set kOtherSet = design_set<Ctrl>(e, e.switch_period > 0 ? e.other : e.design);
  static_assert(kSet.status == Status::kOk && kOtherSet.status == Status::kOk, "an experiment's design is refused");
  static_assert(e.switch_period == 0 || e.other.order == e.design.order);
  static constexpr SampleScales kScales = sample_scales(e.scaling);
};

// ---- The tick handler calls the current loop through these -------------------

inline void* g_loop = nullptr;
inline void (*g_loop_tick)(void*, std::uint32_t) = nullptr;
template <typename Loop>
void tick_thunk(void* loop, std::uint32_t now) {
  static_cast<Loop*>(loop)->on_tick(now);
}
inline void on_systick(std::uint32_t now) { g_loop_tick(g_loop, now); }

struct BoardClock {
  std::uint32_t now() const { return board::cycle_count(); }
};

// ---- The closed loop from the SysTick interrupt --------------------------------

/// What the tick hands to main: a printed tick (every 10th) or a switch
/// (the tick that applied a new set: its command and the one before).
struct Record {
  enum Kind : std::uint8_t { kTick, kSwitch };
  Kind kind;
  std::int32_t k;
  std::uint32_t u;       ///< u(k): float bits or Q15 raw
  std::uint32_t u_prev;  ///< u(k - 1) (kSwitch)
  std::uint32_t y;       ///< y(k) rounded to float, float bits (kTick)
  std::uint32_t y_error; ///< its rounding error, float bits: y(k) = y - y_error (kTick)
};
inline constexpr std::uint32_t kRing = 64;  // records between two wake-ups of main: 1 or 2
inline Record g_ring[kRing];
inline std::atomic<std::uint32_t> g_ring_head{0};  // written by the tick
inline std::atomic<std::uint32_t> g_ring_tail{0};  // written by main
inline std::atomic<std::uint32_t> g_ring_lost{0};

/// The tick loop's parameters: the reference and the coefficient set.
template <typename Set>
struct LiveParams {
  Set set;
  float r;
};

template <typename Ctrl, typename Io, int N>
class LiveApp {
 public:
  using S = typename Io::Sample;
  using Params = LiveParams<Designed<typename Ctrl::Coefficients>>;
  LiveApp(Ctrl& ctrl, int ticks, const SampleScales& scales) : ctrl_(ctrl), ticks_(ticks), scales_(scales) {}

  /// A new set: applied at the start of the tick, before its step.
  void on_params(const Params& p) {
    if (ctrl_.apply(p.set) != Status::kOk) apply_failures_ += 1;
    switched_ = true;
  }
  S measure() const { return Io::in(plant_.y(), scales_); }
  S step(const Params& p, S y) {
    const std::int32_t k = done_.load(std::memory_order_relaxed);
    if (k >= ticks_) {  // a tick after the last one: the experiment is over
      stepped_ = false;
      return S{};
    }
    const S u = call_step(ctrl_, Io::in(p.r, scales_), y);
    if (switched_) {
      push({Record::kSwitch, k, Io::bits(u), Io::bits(u_prev_), 0U, 0U});
      switched_ = false;
      switches_ += 1;
    }
    if (k % kClosedLoopDecimation == 0) {
      push({Record::kTick, k, Io::bits(u), 0U, float_bits(plant_.y()), float_bits(plant_.y_error())});
    }
    u_prev_ = u;
    stepped_ = true;
    done_.store(k + 1, std::memory_order_release);
    return u;
  }
  void actuate(S u) {
    if (stepped_) plant_.advance(Io::out(u, scales_));
  }
  [[nodiscard]] std::int32_t done() const { return done_.load(std::memory_order_acquire); }
  [[nodiscard]] float y() const { return plant_.y(); }
  [[nodiscard]] int switches() const { return switches_; }
  [[nodiscard]] int apply_failures() const { return apply_failures_; }

 private:
  static void push(const Record& r) {
    const std::uint32_t head = g_ring_head.load(std::memory_order_relaxed);
    if (head - g_ring_tail.load(std::memory_order_acquire) < kRing) {
      g_ring[head % kRing] = r;
      g_ring_head.store(head + 1U, std::memory_order_release);
    } else {
      g_ring_lost.store(g_ring_lost.load(std::memory_order_relaxed) + 1U, std::memory_order_relaxed);
    }
  }

  Ctrl& ctrl_;
  const int ticks_;
  const SampleScales scales_;
  FloatPlant<N> plant_{};
  S u_prev_{};
  bool stepped_ = false;
  bool switched_ = false;
  int switches_ = 0;
  int apply_failures_ = 0;
  std::atomic<std::int32_t> done_{0};
};

/// Prints the records: `T <name> <k> <y> <y error> <u>` (y and its rounding
/// error as float bits: the plant's state is y - y error) and
/// `S <name> <k> <u(k-1)> <u(k)>`, u as float bits or Q15 raw.
inline void drain(const ClosedLoopExperiment& e) {
  Line line;
  const auto command = [&](std::uint32_t u) -> Line& {
    return e.arithmetic == Arithmetic::kFloat ? line.hex(u) : line.sint(static_cast<std::int32_t>(u));
  };
  for (;;) {
    const std::uint32_t tail = g_ring_tail.load(std::memory_order_relaxed);
    if (tail == g_ring_head.load(std::memory_order_acquire)) return;
    const Record r = g_ring[tail % kRing];
    g_ring_tail.store(tail + 1U, std::memory_order_release);
    if (r.kind == Record::kTick) {
      line.str("T ").str(e.name).str(" ").sint(r.k).str(" ").hex(r.y).str(" ").hex(r.y_error).str(" ");
      command(r.u);
    } else {
      line.str("S ").str(e.name).str(" ").sint(r.k).str(" ");
      command(r.u_prev).str(" ");
      command(r.u);
    }
    line.write();
  }
}

/// Experiment I of Table in closed loop from the 1 kHz SysTick interrupt;
/// with a schedule (switch_period > 0), main publishes the other set when
/// switch_period, 2 switch_period, ... ticks have run, so that the tick of
/// that index applies it.
template <const auto& Table, std::size_t I>
void run_closed_loop() {
  using X = ExperimentAt<Table, I>;
  constexpr const ClosedLoopExperiment& e = X::e;
  using Ctrl = typename X::Ctrl;
  using App = LiveApp<Ctrl, typename X::Io, e.design.order>;
  using Params = typename App::Params;
  using Loop = TickLoop<Params, App, BoardClock>;
  Ctrl ctrl;
  check(ctrl.configure(X::kSet) == Status::kOk, e.name);
  App app(ctrl, e.ticks, X::kScales);
  BoardClock clock;
  const float r = static_cast<float>(kClosedLoopR);
  Loop loop(app, clock, kConfig, Params{X::kSet, r});
  check(loop.status() == Status::kOk, "tick loop configuration");
  g_loop = &loop;
  g_loop_tick = tick_thunk<Loop>;
  g_ring_head.store(0U);
  g_ring_tail.store(0U);
  g_ring_lost.store(0U);
  Line line;
  line.str("EXPERIMENT ").str(e.name).str(" ticks=").sint(e.ticks).str(" decimation=").sint(kClosedLoopDecimation);
  if (e.switch_period > 0) line.str(" switch_period=").sint(e.switch_period);
  line.write();

  int next_switch = e.switch_period;
  int published = 0;
  check(board::start_tick(kTickHz, on_systick), "start_tick(1 kHz)");
  while (app.done() < e.ticks) {
    board::core::wait_for_interrupt();
    drain(e);
    if (e.switch_period > 0 && next_switch < e.ticks && app.done() >= next_switch) {
      ++published;
      loop.publish(Params{published % 2 == 1 ? X::kOtherSet : X::kSet, r});
      next_switch += e.switch_period;
    }
  }
  board::stop_tick();
  drain(e);

  const TickStats s = loop.stats();
  Line().str("TIMING ").str(e.name).str(" ticks=").uint(s.ticks).str(" counter_hz=").uint(board::kCounterHz)
      .str(" min=").uint(s.min_counts).str(" max=").uint(s.max_counts).str(" mean=")
      .ratio(s.sum_counts, s.ticks, 2).str(" counts, mean=")
      .ratio(s.sum_counts * kTickCounter.num, s.ticks * kTickCounter.den, 1)
      .str(" instructions with the simulated plant, overruns=").uint(s.overruns()).write();
  check(s.overruns() == 0, "no overruns");
  check(g_ring_lost.load() == 0U, "every 10th tick printed");
  check(s.ticks >= static_cast<std::uint64_t>(e.ticks), "every tick ran");
  check(app.switches() == published, "every publication applied in a tick of the experiment");
  check(app.apply_failures() == 0, "apply() of every set");
  check(app.y() > 0.99F && app.y() < 1.01F, "y settles at r = 1");
}

/// Calls Run<Table, I>() for I = 0 ... Count - 1.
template <const auto& Table, template <const auto&, std::size_t> class Run,
          std::size_t... I>
void for_each_index(std::index_sequence<I...>) {
  (Run<Table, I>::run(), ...);
}
template <const auto& Table, template <const auto&, std::size_t> class Run>
void for_each_experiment() {
  constexpr std::size_t kCount = sizeof(Table) / sizeof(Table[0]);
  for_each_index<Table, Run>(std::make_index_sequence<kCount>{});
}

template <const auto& Table, std::size_t I>
struct ClosedLoopRun {
  static void run() { run_closed_loop<Table, I>(); }
};

}  // namespace adrc::target_test::closed_loop
