// bench/firmware/bench_firmware.cpp: instructions per step() of every
// controller (ADRC and PIDF, order 1 and 2, float and Q15) on the core this
// image is built for, under QEMU with -icount shift=0 (one instruction is one
// nanosecond of virtual time, so SysTick, counting at the core clock, counts
// instructions; on RISC-V minstret counts them). Method (docs/benchmarks.md):
//
// - The scenario (bench/scenario.hpp) runs in closed loop with the plant
//   simulated here, in chunks of kChunk ticks. Each chunk records r(k) and
//   y(k), then the controller is set back to its state before the chunk and
//   the same kChunk calls are replayed and timed (kRepeats times): the replay
//   gives exactly the closed loop's commands (checked), without the plant in
//   the timed loop.
// - The timed loop calls the step function through a pointer; the same loop
//   over the same data calling an empty function (one `bx lr`) is timed as
//   well and subtracted. So insn_per_step counts the instructions executed
//   inside adrc_bench_step_<ctrl>_<arith>() apart from one return.
// - The counter is adrc/board/free_counter.hpp: SysTick running free (24
//   bits, no interrupt) at the core clock, its counts converted to
//   instructions (1e9 / core clock Hz each), or RISC-V's minstret.
// - On cores with a double-precision FPU (ADRC_BENCH_DOUBLE: the M7) the
//   double controllers are measured as well (arith=double).
//
// - apply(): the same empty-call subtraction over calls that alternate two
//   coefficient sets (the scenario's and one with half its settling time).
// - Every coefficient set is computed at compile time (bench/scenario.hpp),
//   the plant and the output use float and integers only: the image links
//   no double arithmetic (checked after the build, NO_SOFT_DOUBLE).
//
// - Every Q15 controller in two forms: form=runtime (the coefficient set in
//   the object: configure(), apply()) and form=constexpr (Q15Fixed<Set>: the
//   set a template argument, every gain an immediate, only the states in
//   the object). The reference row (ctrl=arm_pid_q15 form=reference) is the
//   three-coefficient recurrence of CMSIS-DSP's arm_pid_q15, written here
//   from its published definition: y += A0 e + A1 e1 + A2 e2 in a 64-bit
//   accumulator, saturated to Q15, for the PI of the order-1 scenario.
//
// Prints one line per measurement (opt= the optimisation level, O2 or Os):
//   BENCH core=<m4f|m0plus|m3|m7|m33|rv32> ctrl=<...> arith=<float|double|q15> [form=<runtime|constexpr|reference>]
//         opt=<O2|Os> insn_per_step=<x> state_bytes=<sizeof> code_bytes=<n> stack_bytes=<n>
//   BENCH core=<...> ctrl=adrc2 arith=q15 h_us=100 form=... ...  (the fast-rate row: the extended precision)
//   BENCH core=<...> ctrl=<...> arith=<...> opt=<...> op=apply insn_per_call=<x>
// (one line each; every line of an image built with ADRC_PORTABLE_FLOAT_PATH=1
// carries path=portable after opt=), and exits through semihosting with 0 when every check passed.
#include <cstdint>
#include <cstring>
#if defined(__ARM_FEATURE_DSP)
#include <arm_acle.h>
#endif
#include <type_traits>

#include "adrc/board/core.hpp"
#include "adrc/board/semihosting.hpp"
#include "board.hpp"
#include "adrc/board/free_counter.hpp"  // after board.hpp, whose clock it uses
#include "scenario.hpp"
#include "step_footprint.hpp"
#include "adrc/published.hpp"

#ifndef ADRC_BENCH_CORE
#error "ADRC_BENCH_CORE (m4f, m0plus, ...) is defined by bench/firmware/CMakeLists.txt"
#endif
#ifndef ADRC_BENCH_OPT_FLAGS
#define ADRC_BENCH_OPT_FLAGS "?"
#endif
#ifndef ADRC_BENCH_OPT
#define ADRC_BENCH_OPT "O2"
#endif

// The float load path (internal/vfp_block.hpp, included through scenario.hpp).
#if ADRC_PORTABLE_FLOAT_PATH
#define ADRC_BENCH_PATH_FIELD " path=portable"
#else
#define ADRC_BENCH_PATH_FIELD ""
#endif

using adrc::Q15;
#define ADRC_BENCH_COMMA ,

// ---- The step paths: the controller's step() inlined into one function each --
// noipa: never inlined into the timing loop, never specialised for its callers.
extern "C" {
[[gnu::noipa]] float adrc_bench_step_adrc1_float(void* c, float r, float y) {
  return static_cast<adrc::Adrc1f*>(c)->step(r, y);
}
[[gnu::noipa]] float adrc_bench_step_adrc2_float(void* c, float r, float y) {
  return static_cast<adrc::Adrc2f*>(c)->step(r, y);
}
[[gnu::noipa]] float adrc_bench_step_pidf1_float(void* c, float r, float y) {
  return static_cast<adrc::Pidf1f*>(c)->step(r, y);
}
[[gnu::noipa]] float adrc_bench_step_pidf2_float(void* c, float r, float y) {
  return static_cast<adrc::Pidf2f*>(c)->step(r, y);
}
// The delay-aware ADRC (capacity 16, d = 10: adrc::bench::kDelaySamples).
[[gnu::noipa]] float adrc_bench_step_dadrc1_float(void* c, float r, float y) {
  return static_cast<adrc::DelayAwareAdrc<float, 1, adrc::bench::kDelayCapacity>*>(c)->step(r, y);
}
[[gnu::noipa]] float adrc_bench_step_dadrc2_float(void* c, float r, float y) {
  return static_cast<adrc::DelayAwareAdrc<float, 2, adrc::bench::kDelayCapacity>*>(c)->step(r, y);
}
#if ADRC_BENCH_DOUBLE
[[gnu::noipa]] double adrc_bench_step_adrc1_double(void* c, double r, double y) {
  return static_cast<adrc::Adrc1d*>(c)->step(r, y);
}
[[gnu::noipa]] double adrc_bench_step_adrc2_double(void* c, double r, double y) {
  return static_cast<adrc::Adrc2d*>(c)->step(r, y);
}
[[gnu::noipa]] double adrc_bench_step_pidf1_double(void* c, double r, double y) {
  return static_cast<adrc::Pidf1d*>(c)->step(r, y);
}
[[gnu::noipa]] double adrc_bench_step_pidf2_double(void* c, double r, double y) {
  return static_cast<adrc::Pidf2d*>(c)->step(r, y);
}
#endif
// Q15, run time: the set in the object.
#define ADRC_BENCH_Q15_STEP(name, type)                                                     \
  [[gnu::noipa]] std::int16_t adrc_bench_step_##name(void* c, std::int16_t r, std::int16_t y) { \
    return static_cast<type*>(c)->step(Q15::from_raw(r), Q15::from_raw(y)).raw();           \
  }
ADRC_BENCH_Q15_STEP(adrc1_q15, adrc::Q15Adrc<1>)
ADRC_BENCH_Q15_STEP(adrc2_q15, adrc::Q15Adrc<2>)
ADRC_BENCH_Q15_STEP(pidf1_q15, adrc::Q15Pidf<1>)
ADRC_BENCH_Q15_STEP(pidf2_q15, adrc::Q15Pidf<2>)
ADRC_BENCH_Q15_STEP(exact1_q15, adrc::Q15PidfExact<1>)
ADRC_BENCH_Q15_STEP(exact2_q15, adrc::Q15PidfExact<2>)
ADRC_BENCH_Q15_STEP(adrc2x_q15, adrc::Q15Adrc<2 ADRC_BENCH_COMMA adrc::Q15Precision::kExtended>)
ADRC_BENCH_Q15_STEP(dadrc1_q15, adrc::Q15DelayAwareAdrc<1 ADRC_BENCH_COMMA adrc::bench::kDelayCapacity>)
ADRC_BENCH_Q15_STEP(dadrc2_q15, adrc::Q15DelayAwareAdrc<2 ADRC_BENCH_COMMA adrc::bench::kDelayCapacity>)
}  // extern "C"

// Q15, compile time: the set a template argument (the same designs).
namespace adrc::bench {
template <typename Ctrl, Variant V = Variant::kScenario>
using Fixed = Q15Fixed<kSet<Ctrl, Ctrl::kOrder, V>>;
using Adrc2x = Q15Adrc<2, Q15Precision::kExtended>;

/// CMSIS-DSP's arm_pid_q15 by its published definition (the reference row):
/// A0 = Kp + Ki + Kd, A1 = -(Kp + 2 Kd), A2 = Kd in Q15 (Ki per sample);
/// y(k) = y(k-1) + A0 e(k) + A1 e(k-1) + A2 e(k-2), the sum in a 64-bit
/// accumulator with y(k-1) in Q30, shifted back by 15 and saturated to Q15;
/// the state e(k-1), e(k-2), y(k-1). As CMSIS writes it: A1 and A2 packed in
/// one word and e(k-1), e(k-2) in another, so that the DSP extension's
/// dual multiply-accumulate (SMLALD) forms both products at once; without
/// it, three products into the 64-bit sum. The one addition to CMSIS's
/// function: the error e = r - y (saturated) from the step's (r, y).
/// The gains are the order-1 scenario's PI (kp, ki h) in Q15 of U per Y,
/// scaled into range (the reference measures the recurrence, not a loop).
struct CmsisPidQ15 {
  std::int16_t a0 = 0;
  std::int16_t a1 = 0, a2 = 0;   // packed: a1 in the low half (CMSIS's A1 | A2 << 16)
  std::int16_t e1 = 0, e2 = 0;   // packed: state[0], state[1]
  std::int16_t y1 = 0;           // state[2]
  /// CMSIS's __SSAT(x, 16): SSAT with the DSP extension, two compares without.
  static std::int16_t ssat16(std::int32_t x) {
#if defined(__ARM_FEATURE_DSP)
    return static_cast<std::int16_t>(__ssat(x, 16));
#else
    return static_cast<std::int16_t>(x > 32767 ? 32767 : (x < -32768 ? -32768 : x));
#endif
  }
  std::int16_t step(std::int16_t r, std::int16_t y) {
    const std::int16_t e = ssat16(r - y);
    std::int64_t acc = static_cast<std::int32_t>(a0) * e;
#if defined(__ARM_FEATURE_DSP)
    std::uint32_t gains = 0, state = 0;
    std::memcpy(&gains, &a1, sizeof gains);
    std::memcpy(&state, &e1, sizeof state);
    acc = __smlald(static_cast<int16x2_t>(gains), static_cast<int16x2_t>(state), acc);
#else
    acc += static_cast<std::int32_t>(a1) * e1;
    acc += static_cast<std::int32_t>(a2) * e2;
#endif
    acc += static_cast<std::int32_t>(y1) << 15;
    y1 = ssat16(static_cast<std::int32_t>(acc >> 15));  // as CMSIS: (q31_t)(acc >> 15), then saturated
    e2 = e1;
    e1 = e;
    return y1;
  }
};
}  // namespace adrc::bench

extern "C" {
#define ADRC_BENCH_Q15_FIXED(name, type)                                                          \
  [[gnu::noipa]] std::int16_t adrc_bench_step_##name(void* c, std::int16_t r, std::int16_t y) {   \
    return static_cast<adrc::bench::Fixed<type>*>(c)->step(Q15::from_raw(r), Q15::from_raw(y)).raw(); \
  }
ADRC_BENCH_Q15_FIXED(adrc1_q15c, adrc::Q15Adrc<1>)
ADRC_BENCH_Q15_FIXED(adrc2_q15c, adrc::Q15Adrc<2>)
ADRC_BENCH_Q15_FIXED(pidf1_q15c, adrc::Q15Pidf<1>)
ADRC_BENCH_Q15_FIXED(pidf2_q15c, adrc::Q15Pidf<2>)
ADRC_BENCH_Q15_FIXED(exact1_q15c, adrc::Q15PidfExact<1>)
ADRC_BENCH_Q15_FIXED(exact2_q15c, adrc::Q15PidfExact<2>)
[[gnu::noipa]] std::int16_t adrc_bench_step_adrc2x_q15c(void* c, std::int16_t r, std::int16_t y) {
  using Ctrl = adrc::bench::Fixed<adrc::bench::Adrc2x, adrc::bench::Variant::kFastRate>;
  return static_cast<Ctrl*>(c)->step(Q15::from_raw(r), Q15::from_raw(y)).raw();
}
[[gnu::noipa]] std::int16_t adrc_bench_step_cmsis_q15(void* c, std::int16_t r, std::int16_t y) {
  return static_cast<adrc::bench::CmsisPidQ15*>(c)->step(r, y);
}
#undef ADRC_BENCH_Q15_FIXED
#undef ADRC_BENCH_Q15_STEP

// ---- apply(): the coefficient set through a pointer, one function each ------
#define ADRC_BENCH_APPLY(name, type)                                                   \
  [[gnu::noipa]] int adrc_bench_apply_##name(void* c, const void* set) {                \
    using Ctrl = type;                                                                 \
    return static_cast<int>(                                                           \
        static_cast<Ctrl*>(c)->apply(*static_cast<const adrc::Designed<Ctrl::Coefficients>*>(set))); \
  }
ADRC_BENCH_APPLY(adrc1_float, adrc::Adrc1f)
ADRC_BENCH_APPLY(adrc2_float, adrc::Adrc2f)
ADRC_BENCH_APPLY(pidf1_float, adrc::Pidf1f)
ADRC_BENCH_APPLY(pidf2_float, adrc::Pidf2f)
ADRC_BENCH_APPLY(adrc1_q15, adrc::Q15Adrc<1>)
ADRC_BENCH_APPLY(adrc2_q15, adrc::Q15Adrc<2>)
ADRC_BENCH_APPLY(pidf1_q15, adrc::Q15Pidf<1>)
ADRC_BENCH_APPLY(pidf2_q15, adrc::Q15Pidf<2>)
#undef ADRC_BENCH_APPLY

// ---- Published<Ctrl> (adrc/published.hpp): bench_published.cpp, a
// translation unit of its own so that its copies of the steps do not change
// GCC's inlining of the step paths above.
#define ADRC_BENCH_PUBLISHED_DECL(name, S)                       \
  extern volatile S g_published_sink_##name;                    \
  extern S g_published_r_##name, g_published_y_##name;           \
  S adrc_bench_pstep_##name(void* c, S r, S y);                  \
  int adrc_bench_publish_##name(void* c, const void* set);       \
  int adrc_bench_publish_step_##name(void* c, const void* set);
ADRC_BENCH_PUBLISHED_DECL(adrc1_float, float)
ADRC_BENCH_PUBLISHED_DECL(adrc2_float, float)
ADRC_BENCH_PUBLISHED_DECL(pidf1_float, float)
ADRC_BENCH_PUBLISHED_DECL(pidf2_float, float)
ADRC_BENCH_PUBLISHED_DECL(adrc1_q15, std::int16_t)
ADRC_BENCH_PUBLISHED_DECL(adrc2_q15, std::int16_t)
ADRC_BENCH_PUBLISHED_DECL(pidf1_q15, std::int16_t)
ADRC_BENCH_PUBLISHED_DECL(pidf2_q15, std::int16_t)
#undef ADRC_BENCH_PUBLISHED_DECL

// The empty calls, with the step paths' and apply's signatures: a single
// return each (written in assembly so that no compiler can add to it). What
// they return is never used.
float adrc_bench_empty_float(void* c, float r, float y);
double adrc_bench_empty_double(void* c, double r, double y);
std::int16_t adrc_bench_empty_q15(void* c, std::int16_t r, std::int16_t y);
int adrc_bench_empty_apply(void* c, const void* set);
}
ADRC_BOARD_EMPTY_FUNCTION(adrc_bench_empty_float);
ADRC_BOARD_EMPTY_FUNCTION(adrc_bench_empty_double);
ADRC_BOARD_EMPTY_FUNCTION(adrc_bench_empty_q15);
ADRC_BOARD_EMPTY_FUNCTION(adrc_bench_empty_apply);


namespace {

namespace sh = adrc::board::semihosting;
using adrc::bench::DoubleSamples;
using adrc::bench::FloatSamples;
using adrc::bench::OrderScenario;
using adrc::bench::Q15Samples;

namespace counter = adrc::board::free_counter;

// bench/profile.py builds this image with fewer ticks (ADRC_BENCH_MAX_TICKS,
// a multiple of kChunk) and one replay (ADRC_BENCH_REPEATS) to trace it.
#ifndef ADRC_BENCH_MAX_TICKS
#define ADRC_BENCH_MAX_TICKS 1000000
#endif
#ifndef ADRC_BENCH_REPEATS
#define ADRC_BENCH_REPEATS 4
#endif
constexpr int kChunk = 250;                   // ticks recorded, then replayed and timed
constexpr int kRepeats = ADRC_BENCH_REPEATS;  // timed replays per chunk
constexpr int kMaxTicks = ADRC_BENCH_MAX_TICKS;

template <typename S>
using StepFn = S (*)(void*, S, S);

template <typename S>
volatile S g_sink{};
template <typename S>
S g_r[kChunk];
template <typename S>
S g_y[kChunk];

/// Counts of n calls fn(ctrl, r[k], y[k]); the same code for every fn.
template <typename S>
[[gnu::noipa]] std::uint32_t time_calls(StepFn<S> fn, void* ctrl, const S* r, const S* y, int n) {
  const std::uint32_t start = counter::read();
  for (int k = 0; k < n; ++k) g_sink<S> = fn(ctrl, r[k], y[k]);
  return counter::elapsed(start, counter::read());
}

int g_failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    ++g_failures;
    sh::write("FAIL ");
    sh::write(what);
    sh::write("\n");
  }
}

/// scaled / 10^decimals with `decimals` decimals (integers only).
void write_scaled(std::uint64_t scaled, int decimals) {
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10U;
  sh::write_uint(scaled / scale);
  if (decimals == 0) return;
  sh::write(".");
  for (std::uint64_t digit = scale / 10U; digit > 0U; digit /= 10U) sh::write_uint((scaled / digit) % 10U);
}

/// A float with 6 decimals, rounded to nearest (float arithmetic only).
void write_float6(float value) {
  if (value < 0.0F) {
    sh::write("-");
    value = -value;
  }
  write_scaled(static_cast<std::uint32_t>(value * 1e6F + 0.5F), 6);  // |value| < 4294 here
}

/// Instructions per count as kCountNum / kCountDen: 1e9 / core clock under
/// -icount shift=0 (SysTick), 1 (minstret).
#if defined(__riscv)
constexpr std::uint64_t kCountNum = 1U, kCountDen = 1U;
#else
constexpr std::uint64_t kCountNum = 1000000000ULL, kCountDen = adrc::board::kCoreClockHz;
#endif

/// Hundredths of an instruction per call: counts of the calls less those of
/// the empty calls, at kCountNum / kCountDen instructions per count, rounded
/// to nearest; integers only.
std::uint64_t centi_instructions(std::uint64_t counts, std::uint64_t empty_counts, std::uint64_t calls) {
  const std::uint64_t net = counts > empty_counts ? counts - empty_counts : 0U;
  const std::uint64_t den = kCountDen * calls;
  return (net * 100U * kCountNum + den / 2U) / den;
}

const adrc::bench::StepFootprint& footprint(const char* name) {
  for (const auto& f : adrc::bench::kStepFootprints) {
    if (std::strcmp(f.name, name) == 0) return f;
  }
  check(false, "a footprint for every step path");
  return adrc::bench::kStepFootprints[0];
}

/// The scenario at its own sample period, or at the fast-rate row's (then
/// the BENCH line says h_us= after arith=, and the run lasts as many seconds
/// as the scenario: kFastRatio times the ticks).
struct Rate {
  bool fast = false;
  const char* h_us = nullptr;  // "100" for the fast-rate row
};
constexpr int kFastRatio = 10;  // kSamplePeriod_s / kFastSamplePeriod_s
static_assert(adrc::bench::kSamplePeriod_s == kFastRatio * adrc::bench::kFastSamplePeriod_s);

/// The nominal plant at each sample period, discretised at compile time.
constexpr adrc::bench::Plant<float> kPlants[3] = {{1, adrc::bench::kSamplePeriod_s},
                                                  {2, adrc::bench::kSamplePeriod_s},
                                                  {2, adrc::bench::kFastSamplePeriod_s}};

/// How a row's controller is made ready: configure() with the scenario's
/// set (run time), nothing (compile time: configured by its type), the
/// reference's gains.
template <typename T, typename = void>
struct IsCompileTime : std::false_type {};
template <typename T>
struct IsCompileTime<T, std::enable_if_t<!T::kRuntime>> : std::true_type {};

template <typename Ctrl>
bool ready(Ctrl& ctrl, adrc::bench::Variant variant) {
  if constexpr (std::is_same_v<Ctrl, adrc::bench::CmsisPidQ15>) {
    // The order-1 scenario's PI in Q15 (U per Y: Y/U = 1/4), kp = 22.9 and
    // ki h = 0.076: A0 = (kp + ki h) / 4 / 8 (scaled by 1/8 into range), A1 = -kp / 32.
    ctrl.a0 = Q15::from_double((22.857 + 0.0762) / 32.0).raw();
    ctrl.a1 = Q15::from_double(-22.857 / 32.0).raw();
    ctrl.a2 = 0;
    return true;
  } else if constexpr (IsCompileTime<Ctrl>::value) {
    static_cast<void>(ctrl);
    static_cast<void>(variant);
    return true;  // configured by its type
  } else {
    return adrc::bench::configure(ctrl, variant) == adrc::Status::kOk;
  }
}

/// Runs the scenario of order `Order` with `Ctrl` and prints its BENCH line.
template <typename Ctrl, typename Samples, int Order>
Ctrl run(const char* ctrl_name, const char* arith, const char* path, StepFn<typename Samples::Sample> step,
         StepFn<typename Samples::Sample> empty, const Rate& rate = {}, const char* form = nullptr,
         bool configured_by_type = false) {
  using S = typename Samples::Sample;
  const OrderScenario& s = adrc::bench::scenario<Order>();
  constexpr adrc::bench::FloatScaling fs = adrc::bench::float_scaling(adrc::bench::scenario<Order>().scaling);
  const int scenario_ticks = rate.fast ? s.ticks * kFastRatio : s.ticks;
  const int ticks = scenario_ticks < kMaxTicks ? scenario_ticks : kMaxTicks;
  Ctrl ctrl;
  const auto variant = rate.fast ? adrc::bench::Variant::kFastRate : adrc::bench::Variant::kScenario;
  if (!configured_by_type) check(ready(ctrl, variant), path);
  const Ctrl configured = ctrl;
  const bool reference = form != nullptr && std::strcmp(form, "reference") == 0;

  adrc::bench::Plant<float> plant = rate.fast ? kPlants[2] : kPlants[Order - 1];
  const S r = Samples::from_value(static_cast<float>(adrc::bench::kReference), fs);
  std::uint64_t step_counts = 0;
  std::uint64_t empty_counts = 0;
  bool replay_equal = true;
  for (int done = 0; done < ticks; done += kChunk) {
    const Ctrl before = ctrl;
    S u{};
    for (int k = 0; k < kChunk; ++k) {  // the closed loop, not timed
      g_r<S>[k] = r;
      g_y<S>[k] = Samples::from_value(plant.y(), fs);
      u = step(&ctrl, r, g_y<S>[k]);
      plant.advance(Samples::to_value(u, fs));
    }
    for (int rep = 0; rep < kRepeats; ++rep) {  // the same calls, timed
      ctrl = before;
      step_counts += time_calls<S>(step, &ctrl, g_r<S>, g_y<S>, kChunk);
    }
    const S replayed = g_sink<S>;
    replay_equal = replay_equal && replayed == u;
    for (int rep = 0; rep < kRepeats; ++rep) {
      empty_counts += time_calls<S>(empty, &ctrl, g_r<S>, g_y<S>, kChunk);
    }
  }
  const auto calls = static_cast<std::uint64_t>(kRepeats) * static_cast<std::uint64_t>(ticks);
  const std::uint64_t instructions = centi_instructions(step_counts, empty_counts, calls);
  const float y_end = plant.y();
  check(replay_equal, "the timed replay gives the closed loop's commands");
  check(reference || ticks < scenario_ticks || (y_end > 0.99F && y_end < 1.01F), "the closed loop settles at r = 1");

  const auto& fp = footprint(path);
  sh::write("BENCH core=" ADRC_BENCH_CORE " ctrl=");
  sh::write(ctrl_name);
  sh::write(" arith=");
  sh::write(arith);
  if (rate.h_us != nullptr) {
    sh::write(" h_us=");
    sh::write(rate.h_us);
  }
  if (form != nullptr) {
    sh::write(" form=");
    sh::write(form);
  }
  sh::write(" opt=" ADRC_BENCH_OPT ADRC_BENCH_PATH_FIELD " insn_per_step=");
  write_scaled(instructions, 2);
  sh::write(" state_bytes=");
  sh::write_uint(sizeof(Ctrl));
  sh::write(" code_bytes=");
  sh::write_uint(fp.code_bytes);
  sh::write(" stack_bytes=");
  sh::write_uint(fp.stack_bytes);
  sh::write("\n# ");
  sh::write(path);
  sh::write(": ");
  sh::write_uint(calls);
  sh::write(" timed calls; counts: step ");
  sh::write_uint(step_counts);
  sh::write(", empty ");
  sh::write_uint(empty_counts);
  sh::write("; y at the end ");
  write_float6(y_end);
  sh::write(replay_equal ? "; replay equals the closed loop\n" : "; REPLAY DIFFERS\n");
  return configured;
}

using ApplyFn = int (*)(void*, const void*);

/// Counts of n calls fn(ctrl, set), alternating the two sets.
[[gnu::noipa]] std::uint32_t time_apply(ApplyFn fn, void* ctrl, const void* a, const void* b, int n) {
  const std::uint32_t start = counter::read();
  for (int k = 0; k < n; ++k) g_sink<int> = fn(ctrl, (k & 1) != 0 ? b : a);
  return counter::elapsed(start, counter::read());
}

/// apply() of `Ctrl` in the scenario's steady state, alternating the
/// scenario's set and the faster one; prints its BENCH line.
template <typename Ctrl, typename Samples, int Order>
void run_apply(const char* ctrl_name, const char* arith, StepFn<typename Samples::Sample> step, ApplyFn apply) {
  using S = typename Samples::Sample;
  using adrc::bench::kSet;
  using adrc::bench::Variant;
  const OrderScenario& s = adrc::bench::scenario<Order>();
  constexpr adrc::bench::FloatScaling fs = adrc::bench::float_scaling(adrc::bench::scenario<Order>().scaling);
  Ctrl ctrl;
  check(adrc::bench::configure(ctrl) == adrc::Status::kOk, "apply: configure");
  adrc::bench::Plant<float> plant = kPlants[Order - 1];
  const S r = Samples::from_value(static_cast<float>(adrc::bench::kReference), fs);
  for (int k = 0; k < s.ticks; ++k) {  // settled
    plant.advance(Samples::to_value(step(&ctrl, r, Samples::from_value(plant.y(), fs)), fs));
  }
  const auto& a = kSet<Ctrl, Order, Variant::kScenario>;
  const auto& b = kSet<Ctrl, Order, Variant::kFaster>;
  constexpr int kCalls = 200;
  std::uint64_t counts = 0;
  std::uint64_t empty_counts = 0;
  for (int rep = 0; rep < kRepeats; ++rep) {
    const Ctrl before = ctrl;
    counts += time_apply(apply, &ctrl, &a, &b, kCalls);
    check(g_sink<int> == 0, "apply() accepts the benchmark's sets");
    ctrl = before;
    empty_counts += time_apply(adrc_bench_empty_apply, &ctrl, &a, &b, kCalls);
  }
  sh::write("BENCH core=" ADRC_BENCH_CORE " ctrl=");
  sh::write(ctrl_name);
  sh::write(" arith=");
  sh::write(arith);
  sh::write(" opt=" ADRC_BENCH_OPT ADRC_BENCH_PATH_FIELD " op=apply insn_per_call=");
  write_scaled(centi_instructions(counts, empty_counts, static_cast<std::uint64_t>(kRepeats) * kCalls), 2);
  sh::write("\n");
}

/// Published<Ctrl>: the step with nothing published against the bare
/// step (the same closed-loop samples, the empty-call subtraction), and the
/// tick that takes a publication: publish_set() + step() less publish_set()
/// alone (alternating the scenario's and the faster set). Prints
///   BENCH ... op=published_step insn_per_call=<x> bare_insn_per_call=<x>
///   BENCH ... op=publish insn_per_call=<x>
///   BENCH ... op=published_take_step insn_per_call=<x>
template <typename Ctrl, typename Samples, int Order>
void run_published(const char* ctrl_name, const char* arith, StepFn<typename Samples::Sample> bare,
                   StepFn<typename Samples::Sample> published, StepFn<typename Samples::Sample> empty,
                   ApplyFn publish, ApplyFn publish_step, typename Samples::Sample* r_slot,
                   typename Samples::Sample* y_slot) {
  using S = typename Samples::Sample;
  using adrc::bench::kSet;
  using adrc::bench::Variant;
  constexpr adrc::bench::FloatScaling fs = adrc::bench::float_scaling(adrc::bench::scenario<Order>().scaling);
  adrc::Published<Ctrl> p;
  Ctrl c;
  check(adrc::bench::configure(p.controller()) == adrc::Status::kOk, "published: configure");
  check(adrc::bench::configure(c) == adrc::Status::kOk, "published: configure");
  adrc::bench::Plant<float> plant = kPlants[Order - 1];
  const S r = Samples::from_value(static_cast<float>(adrc::bench::kReference), fs);
  std::uint64_t counts_pub = 0, counts_bare = 0, counts_empty = 0;
  bool equal = true;
  constexpr int kChunks = 40;  // 10000 ticks from the start: the transient and the settled loop
  for (int chunk = 0; chunk < kChunks; ++chunk) {
    S u{};
    const Ctrl before_bare = c;
    const adrc::Published<Ctrl> before_pub = p;
    for (int k = 0; k < kChunk; ++k) {
      g_r<S>[k] = r;
      g_y<S>[k] = Samples::from_value(plant.y(), fs);
      u = bare(&c, r, g_y<S>[k]);
      equal = equal && published(&p, r, g_y<S>[k]) == u;
      plant.advance(Samples::to_value(u, fs));
    }
    for (int rep = 0; rep < kRepeats; ++rep) {
      c = before_bare;
      counts_bare += time_calls<S>(bare, &c, g_r<S>, g_y<S>, kChunk);
      p = before_pub;
      counts_pub += time_calls<S>(published, &p, g_r<S>, g_y<S>, kChunk);
      counts_empty += time_calls<S>(empty, &c, g_r<S>, g_y<S>, kChunk);
    }
  }
  check(equal, "published: nothing published steps as the bare controller");
  const auto calls = static_cast<std::uint64_t>(kRepeats) * kChunks * kChunk;
  sh::write("BENCH core=" ADRC_BENCH_CORE " ctrl=");
  sh::write(ctrl_name);
  sh::write(" arith=");
  sh::write(arith);
  sh::write(" opt=" ADRC_BENCH_OPT " op=published_step insn_per_call=");
  write_scaled(centi_instructions(counts_pub, counts_empty, calls), 2);
  sh::write(" bare_insn_per_call=");
  write_scaled(centi_instructions(counts_bare, counts_empty, calls), 2);
  sh::write(" state_bytes=");
  sh::write_uint(sizeof(adrc::Published<Ctrl>));
  sh::write("\n");

  // The take: in the settled loop, a set published before every step.
  *r_slot = r;
  *y_slot = Samples::from_value(plant.y(), fs);
  const auto& a = kSet<Ctrl, Order, Variant::kScenario>;
  const auto& b = kSet<Ctrl, Order, Variant::kFaster>;
  constexpr int kCalls = 200;
  std::uint64_t counts_publish = 0, counts_publish_step = 0, counts_empty_apply = 0;
  for (int rep = 0; rep < kRepeats; ++rep) {
    const adrc::Published<Ctrl> before = p;
    counts_publish_step += time_apply(publish_step, &p, &a, &b, kCalls);
    check(g_sink<int> == 0 && !p.pending() && p.take_status() == adrc::Status::kOk, "published: every set taken");
    p = before;
    counts_publish += time_apply(publish, &p, &a, &b, kCalls);
    p = before;
    counts_empty_apply += time_apply(adrc_bench_empty_apply, &p, &a, &b, kCalls);
  }
  const auto apply_calls = static_cast<std::uint64_t>(kRepeats) * kCalls;
  const std::uint64_t publish_ci = centi_instructions(counts_publish, counts_empty_apply, apply_calls);
  const std::uint64_t both_ci = centi_instructions(counts_publish_step, counts_empty_apply, apply_calls);
  sh::write("BENCH core=" ADRC_BENCH_CORE " ctrl=");
  sh::write(ctrl_name);
  sh::write(" arith=");
  sh::write(arith);
  sh::write(" opt=" ADRC_BENCH_OPT " op=publish insn_per_call=");
  write_scaled(publish_ci, 2);
  sh::write("\nBENCH core=" ADRC_BENCH_CORE " ctrl=");
  sh::write(ctrl_name);
  sh::write(" arith=");
  sh::write(arith);
  sh::write(" opt=" ADRC_BENCH_OPT " op=published_take_step insn_per_call=");
  write_scaled(both_ci > publish_ci ? both_ci - publish_ci : 0U, 2);
  sh::write("\n");
}

}  // namespace

int main() {
  adrc::board::init();
  counter::start();
  sh::write("adrc benchmark firmware, core " ADRC_BENCH_CORE ", board ");
  sh::write(adrc::board::kBoardName);
#if defined(__riscv)
  sh::write(", counter minstret = 1 instruction per count; gcc " __VERSION__ " " ADRC_BENCH_OPT_FLAGS "\n");
#else
  sh::write(", counter SysTick at ");
  sh::write_uint(adrc::board::kCoreClockHz);
  sh::write(" Hz = ");
  write_scaled((kCountNum * 10000ULL + kCountDen / 2U) / kCountDen, 4);
  sh::write(" instructions per count under -icount shift=0; gcc " __VERSION__ " " ADRC_BENCH_OPT_FLAGS "\n");
#endif

  run<adrc::Adrc1f, FloatSamples, 1>("adrc1", "float", "adrc1_float", adrc_bench_step_adrc1_float,
                                     adrc_bench_empty_float);
  run<adrc::Adrc2f, FloatSamples, 2>("adrc2", "float", "adrc2_float", adrc_bench_step_adrc2_float,
                                     adrc_bench_empty_float);
  run<adrc::Pidf1f, FloatSamples, 1>("pidf1", "float", "pidf1_float", adrc_bench_step_pidf1_float,
                                     adrc_bench_empty_float);
  run<adrc::Pidf2f, FloatSamples, 2>("pidf2", "float", "pidf2_float", adrc_bench_step_pidf2_float,
                                     adrc_bench_empty_float);
#if ADRC_BENCH_DOUBLE
  run<adrc::Adrc1d, DoubleSamples, 1>("adrc1", "double", "adrc1_double", adrc_bench_step_adrc1_double,
                                      adrc_bench_empty_double);
  run<adrc::Adrc2d, DoubleSamples, 2>("adrc2", "double", "adrc2_double", adrc_bench_step_adrc2_double,
                                      adrc_bench_empty_double);
  run<adrc::Pidf1d, DoubleSamples, 1>("pidf1", "double", "pidf1_double", adrc_bench_step_pidf1_double,
                                      adrc_bench_empty_double);
  run<adrc::Pidf2d, DoubleSamples, 2>("pidf2", "double", "pidf2_double", adrc_bench_step_pidf2_double,
                                      adrc_bench_empty_double);
#endif
  // Q15: every controller in both forms. The compile-time controllers are
  // configured by their type (Q15Fixed); the bits are the run-time ones.
  using adrc::bench::Fixed;
  using adrc::bench::Variant;
  const char* const kRun = "runtime";
  const char* const kFixed = "constexpr";
  run<adrc::Q15Adrc<1>, Q15Samples, 1>("adrc1", "q15", "adrc1_q15", adrc_bench_step_adrc1_q15, adrc_bench_empty_q15,
                                       {}, kRun);
  run<Fixed<adrc::Q15Adrc<1>>, Q15Samples, 1>("adrc1", "q15", "adrc1_q15c", adrc_bench_step_adrc1_q15c,
                                              adrc_bench_empty_q15, {}, kFixed, true);
  run<adrc::Q15Adrc<2>, Q15Samples, 2>("adrc2", "q15", "adrc2_q15", adrc_bench_step_adrc2_q15, adrc_bench_empty_q15,
                                       {}, kRun);
  run<Fixed<adrc::Q15Adrc<2>>, Q15Samples, 2>("adrc2", "q15", "adrc2_q15c", adrc_bench_step_adrc2_q15c,
                                              adrc_bench_empty_q15, {}, kFixed, true);
  run<adrc::Q15Pidf<1>, Q15Samples, 1>("pidf1", "q15", "pidf1_q15", adrc_bench_step_pidf1_q15, adrc_bench_empty_q15,
                                       {}, kRun);
  run<Fixed<adrc::Q15Pidf<1>>, Q15Samples, 1>("pidf1", "q15", "pidf1_q15c", adrc_bench_step_pidf1_q15c,
                                              adrc_bench_empty_q15, {}, kFixed, true);
  run<adrc::Q15Pidf<2>, Q15Samples, 2>("pidf2", "q15", "pidf2_q15", adrc_bench_step_pidf2_q15, adrc_bench_empty_q15,
                                       {}, kRun);
  run<Fixed<adrc::Q15Pidf<2>>, Q15Samples, 2>("pidf2", "q15", "pidf2_q15c", adrc_bench_step_pidf2_q15c,
                                              adrc_bench_empty_q15, {}, kFixed, true);
  run<adrc::Q15PidfExact<1>, Q15Samples, 1>("exact1", "q15", "exact1_q15", adrc_bench_step_exact1_q15,
                                            adrc_bench_empty_q15, {}, kRun);
  run<Fixed<adrc::Q15PidfExact<1>>, Q15Samples, 1>("exact1", "q15", "exact1_q15c", adrc_bench_step_exact1_q15c,
                                                   adrc_bench_empty_q15, {}, kFixed, true);
  run<adrc::Q15PidfExact<2>, Q15Samples, 2>("exact2", "q15", "exact2_q15", adrc_bench_step_exact2_q15,
                                            adrc_bench_empty_q15, {}, kRun);
  run<Fixed<adrc::Q15PidfExact<2>>, Q15Samples, 2>("exact2", "q15", "exact2_q15c", adrc_bench_step_exact2_q15c,
                                                   adrc_bench_empty_q15, {}, kFixed, true);
  // The fast-rate row: the order-2 ADRC at h = 0.1 ms, whose design needs
  // the extended precision (x1 and x2 summed exactly).
  static_assert(adrc::precision_of(adrc::bench::kSet<adrc::bench::Adrc2x, 2, Variant::kFastRate>.coefficients) ==
                adrc::Q15Precision::kExtended);
  run<adrc::bench::Adrc2x, Q15Samples, 2>("adrc2", "q15", "adrc2x_q15", adrc_bench_step_adrc2x_q15,
                                          adrc_bench_empty_q15, Rate{true, "100"}, kRun);
  run<Fixed<adrc::bench::Adrc2x, Variant::kFastRate>, Q15Samples, 2>(
      "adrc2", "q15", "adrc2x_q15c", adrc_bench_step_adrc2x_q15c, adrc_bench_empty_q15, Rate{true, "100"}, kFixed,
      true);
  // The delay-aware ADRC: the scenario's sets with d = 10 (capacity 16).
  using DelayAware1f = adrc::DelayAwareAdrc<float, 1, adrc::bench::kDelayCapacity>;
  using DelayAware2f = adrc::DelayAwareAdrc<float, 2, adrc::bench::kDelayCapacity>;
  run<DelayAware1f, FloatSamples, 1>("dadrc1", "float", "dadrc1_float", adrc_bench_step_dadrc1_float,
                                     adrc_bench_empty_float);
  run<DelayAware2f, FloatSamples, 2>("dadrc2", "float", "dadrc2_float", adrc_bench_step_dadrc2_float,
                                     adrc_bench_empty_float);
  run<adrc::Q15DelayAwareAdrc<1, adrc::bench::kDelayCapacity>, Q15Samples, 1>(
      "dadrc1", "q15", "dadrc1_q15", adrc_bench_step_dadrc1_q15, adrc_bench_empty_q15, {}, kRun);
  run<adrc::Q15DelayAwareAdrc<2, adrc::bench::kDelayCapacity>, Q15Samples, 2>(
      "dadrc2", "q15", "dadrc2_q15", adrc_bench_step_dadrc2_q15, adrc_bench_empty_q15, {}, kRun);
  // The reference: CMSIS-DSP's recurrence in the order-1 scenario's loop.
  run<adrc::bench::CmsisPidQ15, Q15Samples, 1>("arm_pid_q15", "q15", "cmsis_q15", adrc_bench_step_cmsis_q15,
                                               adrc_bench_empty_q15, {}, "reference");

  run_apply<adrc::Adrc1f, FloatSamples, 1>("adrc1", "float", adrc_bench_step_adrc1_float, adrc_bench_apply_adrc1_float);
  run_apply<adrc::Adrc2f, FloatSamples, 2>("adrc2", "float", adrc_bench_step_adrc2_float, adrc_bench_apply_adrc2_float);
  run_apply<adrc::Pidf1f, FloatSamples, 1>("pidf1", "float", adrc_bench_step_pidf1_float, adrc_bench_apply_pidf1_float);
  run_apply<adrc::Pidf2f, FloatSamples, 2>("pidf2", "float", adrc_bench_step_pidf2_float, adrc_bench_apply_pidf2_float);
  run_apply<adrc::Q15Adrc<1>, Q15Samples, 1>("adrc1", "q15", adrc_bench_step_adrc1_q15, adrc_bench_apply_adrc1_q15);
  run_apply<adrc::Q15Adrc<2>, Q15Samples, 2>("adrc2", "q15", adrc_bench_step_adrc2_q15, adrc_bench_apply_adrc2_q15);
  run_apply<adrc::Q15Pidf<1>, Q15Samples, 1>("pidf1", "q15", adrc_bench_step_pidf1_q15, adrc_bench_apply_pidf1_q15);
  run_apply<adrc::Q15Pidf<2>, Q15Samples, 2>("pidf2", "q15", adrc_bench_step_pidf2_q15, adrc_bench_apply_pidf2_q15);

#define ADRC_BENCH_RUN_PUBLISHED(type, samples, order, ctrl, arith, name, empty)                               \
  run_published<type, samples, order>(ctrl, arith, adrc_bench_step_##name, adrc_bench_pstep_##name, empty,     \
                                      adrc_bench_publish_##name, adrc_bench_publish_step_##name,               \
                                      &g_published_r_##name, &g_published_y_##name)
  ADRC_BENCH_RUN_PUBLISHED(adrc::Adrc1f, FloatSamples, 1, "adrc1", "float", adrc1_float, adrc_bench_empty_float);
  ADRC_BENCH_RUN_PUBLISHED(adrc::Adrc2f, FloatSamples, 2, "adrc2", "float", adrc2_float, adrc_bench_empty_float);
  ADRC_BENCH_RUN_PUBLISHED(adrc::Pidf1f, FloatSamples, 1, "pidf1", "float", pidf1_float, adrc_bench_empty_float);
  ADRC_BENCH_RUN_PUBLISHED(adrc::Pidf2f, FloatSamples, 2, "pidf2", "float", pidf2_float, adrc_bench_empty_float);
  ADRC_BENCH_RUN_PUBLISHED(adrc::Q15Adrc<1>, Q15Samples, 1, "adrc1", "q15", adrc1_q15, adrc_bench_empty_q15);
  ADRC_BENCH_RUN_PUBLISHED(adrc::Q15Adrc<2>, Q15Samples, 2, "adrc2", "q15", adrc2_q15, adrc_bench_empty_q15);
  ADRC_BENCH_RUN_PUBLISHED(adrc::Q15Pidf<1>, Q15Samples, 1, "pidf1", "q15", pidf1_q15, adrc_bench_empty_q15);
  ADRC_BENCH_RUN_PUBLISHED(adrc::Q15Pidf<2>, Q15Samples, 2, "pidf2", "q15", pidf2_q15, adrc_bench_empty_q15);
#undef ADRC_BENCH_RUN_PUBLISHED

  sh::write(g_failures == 0 ? "bench: PASS\n" : "bench: FAIL\n");
  return g_failures == 0 ? 0 : 1;
}
