// Stack use of every controller's step() (docs/reliability.md).
//
// Each step() is wrapped in a noinline function adrc_stack_probe_<name>, so
// that GCC's -fstack-usage file of this object holds its frame with the step
// inlined: check_stack_usage.cmake fails the build when one is above the
// core's bound (ADRC_STACK_BOUND). At run time (QEMU) each probe is also
// measured by painting the stack below the caller and finding the deepest
// word written, which includes what the .su files cannot show: libgcc's
// soft-float routines on the Cortex-M0+. Each probe runs the step's paths:
// automatic, limited, manual and (float) a rejected sample.
#include <cstdint>

#include "adrc/adrc.hpp"
#include "adrc/board/core.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "target_check.hpp"

#ifndef ADRC_STACK_BOUND
#error "ADRC_STACK_BOUND (bytes) comes from tests/target/CMakeLists.txt"
#endif

namespace {

adrc::Adrc1f g_adrc1f;
adrc::Adrc2f g_adrc2f;
adrc::Pidf1f g_pidf1f;
adrc::Pidf2f g_pidf2f;
adrc::PidfExact<float, 1> g_exact1f;
adrc::PidfExact<float, 2> g_exact2f;
adrc::Q15Adrc<1> g_q15adrc1;
adrc::Q15Adrc<2> g_q15adrc2;
adrc::Q15Pidf<1> g_q15pidf1;
adrc::Q15Pidf<2> g_q15pidf2;
adrc::Q15PidfExact<1> g_q15exact1;
adrc::Q15PidfExact<2> g_q15exact2;
// The extended precision (64-bit values; docs/fixed-point.md, "Two precisions").
constexpr adrc::Q15Precision kX = adrc::Q15Precision::kExtended;
adrc::Q15Adrc<1, kX> g_q15adrc1x;
adrc::Q15Adrc<2, kX> g_q15adrc2x;
adrc::Q15Pidf<1, kX> g_q15pidf1x;
adrc::Q15Pidf<2, kX> g_q15pidf2x;

// Inputs and outputs the compiler cannot see through.
volatile float g_r = 1.0F;
volatile float g_y = 0.0F;
volatile std::int16_t g_rq = 16384;
volatile std::int16_t g_yq = 0;
volatile float g_sink_f = 0.0F;
volatile std::int16_t g_sink_q = 0;

}  // namespace

extern "C" {
// One step each, nothing else: the frame in the .su file is the step's.
[[gnu::noinline]] void adrc_stack_probe_adrc1f() { g_sink_f = g_adrc1f.step(g_r, g_y); }
[[gnu::noinline]] void adrc_stack_probe_adrc2f() { g_sink_f = g_adrc2f.step(g_r, g_y); }
[[gnu::noinline]] void adrc_stack_probe_pidf1f() { g_sink_f = g_pidf1f.step(g_r, g_y); }
[[gnu::noinline]] void adrc_stack_probe_pidf2f() { g_sink_f = g_pidf2f.step(g_r, g_y); }
[[gnu::noinline]] void adrc_stack_probe_pidf_exact1f() { g_sink_f = g_exact1f.step(g_r, g_y); }
[[gnu::noinline]] void adrc_stack_probe_pidf_exact2f() { g_sink_f = g_exact2f.step(g_r, g_y); }
[[gnu::noinline]] void adrc_stack_probe_q15adrc1() {
  g_sink_q = g_q15adrc1.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15adrc2() {
  g_sink_q = g_q15adrc2.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15pidf1() {
  g_sink_q = g_q15pidf1.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15pidf2() {
  g_sink_q = g_q15pidf2.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15pidf_exact1() {
  g_sink_q = g_q15exact1.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15pidf_exact2() {
  g_sink_q = g_q15exact2.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15adrc1x() {
  g_sink_q = g_q15adrc1x.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15adrc2x() {
  g_sink_q = g_q15adrc2x.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15pidf1x() {
  g_sink_q = g_q15pidf1x.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
[[gnu::noinline]] void adrc_stack_probe_q15pidf2x() {
  g_sink_q = g_q15pidf2x.step(adrc::Q15::from_raw(g_rq), adrc::Q15::from_raw(g_yq)).raw();
}
}

namespace {
/// The measurement's positive control: at least 64 bytes of stack, for sure.
[[gnu::noinline]] void uses_64_bytes() {
  volatile std::uint32_t words[16];
  for (std::uint32_t i = 0; i < 16; ++i) words[i] = i;
  g_sink_q = static_cast<std::int16_t>(words[15]);
}
}  // namespace

namespace {

using Probe = void (*)();
constexpr std::uint32_t kPaint = 0xC0DEFACEU;
constexpr std::uint32_t kWindowWords = 256;  // 1 KiB below the caller

/// Deepest stack use of `probe`, in bytes below this function's stack pointer.
/// No interrupt is enabled in this image, so nothing else writes there.
[[gnu::noinline]] std::uint32_t measure(Probe probe) {
  const std::uintptr_t sp = adrc::board::core::stack_pointer();
  auto* const window = reinterpret_cast<volatile std::uint32_t*>(sp - kWindowWords * 4U);
  for (std::uint32_t i = 0; i < kWindowWords; ++i) window[i] = kPaint;
  probe();
  std::uint32_t untouched = 0;
  while (untouched < kWindowWords && window[untouched] == kPaint) ++untouched;
  return (kWindowWords - untouched) * 4U;
}

struct Entry {
  const char* name;
  Probe probe;
  bool is_float;
  std::uint32_t deepest = 0;
};

/// The inputs of one path: automatic near the reference, far from it (the
/// limits act), then a non-finite sample (float only).
void set_inputs(int path, bool is_float) {
  g_r = 1.0F;
  g_rq = 16384;
  g_y = path == 0 ? 0.9F : -50.0F;
  g_yq = static_cast<std::int16_t>(path == 0 ? 14000 : -32768);
  if (path == 2 && is_float) g_y = __builtin_nanf("");
}

}  // namespace

int main() {
  using namespace adrc::target_test;
  const adrc::AdrcDesign d1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
      d2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  constexpr double kH = 1e-3;
  const adrc::OutputLimits<float> lf{-1.5F, 1.5F, adrc::PerSecond{100.0}};
  const adrc::OutputLimits<double> lq{-1.5, 1.5, adrc::PerSecond{100.0}};
  const adrc::Q15Scaling sc{adrc::YFullScale{2.0}, adrc::UFullScale{2.0}};
  adrc::PidfOptions<float> po;
  po.limits = lf;
  bool ok = g_adrc1f.configure(d1, adrc::Seconds{kH}, lf) == adrc::Status::kOk;
  ok = ok && g_adrc2f.configure(d2, adrc::Seconds{kH}, lf) == adrc::Status::kOk;
  ok = ok && g_pidf1f.configure(d1, adrc::Seconds{kH}, po) == adrc::Status::kOk;
  ok = ok && g_pidf2f.configure(d2, adrc::Seconds{kH}, po) == adrc::Status::kOk;
  ok = ok && g_exact1f.configure(d1, adrc::Seconds{kH}, lf) == adrc::Status::kOk;
  ok = ok && g_exact2f.configure(d2, adrc::Seconds{kH}, lf) == adrc::Status::kOk;
  ok = ok && g_q15adrc1.configure(adrc::design_q15_adrc<1>(d1, adrc::Seconds{kH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15adrc2.configure(adrc::design_q15_adrc<2>(d2, adrc::Seconds{kH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15pidf1.configure(adrc::design_q15_pidf<1>(d1, adrc::Seconds{kH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15pidf2.configure(adrc::design_q15_pidf<2>(d2, adrc::Seconds{kH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15exact1.configure(adrc::design_q15_pidf_exact<1>(d1, adrc::Seconds{kH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15exact2.configure(adrc::design_q15_pidf_exact<2>(d2, adrc::Seconds{kH}, sc, lq)) == adrc::Status::kOk;
  // The extended types at h = 0.1 ms, where the order-2 ADRC needs them.
  constexpr double kFastH = 1e-4;
  ok = ok && g_q15adrc1x.configure(adrc::design_q15_adrc<1>(d1, adrc::Seconds{kFastH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15adrc2x.configure(adrc::design_q15_adrc<2>(d2, adrc::Seconds{kFastH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15pidf1x.configure(adrc::design_q15_pidf<1>(d1, adrc::Seconds{kFastH}, sc, lq)) == adrc::Status::kOk;
  ok = ok && g_q15pidf2x.configure(adrc::design_q15_pidf<2>(d2, adrc::Seconds{kFastH}, sc, lq)) == adrc::Status::kOk;
  check(ok, "every controller configures");

  Entry entries[] = {
      {"Adrc<float, 1>::step", adrc_stack_probe_adrc1f, true},
      {"Adrc<float, 2>::step", adrc_stack_probe_adrc2f, true},
      {"Pidf<float, 1>::step", adrc_stack_probe_pidf1f, true},
      {"Pidf<float, 2>::step", adrc_stack_probe_pidf2f, true},
      {"PidfExact<float, 1>::step", adrc_stack_probe_pidf_exact1f, true},
      {"PidfExact<float, 2>::step", adrc_stack_probe_pidf_exact2f, true},
      {"Q15Adrc<1>::step", adrc_stack_probe_q15adrc1, false},
      {"Q15Adrc<2>::step", adrc_stack_probe_q15adrc2, false},
      {"Q15Pidf<1>::step", adrc_stack_probe_q15pidf1, false},
      {"Q15Pidf<2>::step", adrc_stack_probe_q15pidf2, false},
      {"Q15PidfExact<1>::step", adrc_stack_probe_q15pidf_exact1, false},
      {"Q15PidfExact<2>::step", adrc_stack_probe_q15pidf_exact2, false},
      {"Q15Adrc<1, kExtended>::step", adrc_stack_probe_q15adrc1x, false},
      {"Q15Adrc<2, kExtended>::step", adrc_stack_probe_q15adrc2x, false},
      {"Q15Pidf<1, kExtended>::step", adrc_stack_probe_q15pidf1x, false},
      {"Q15Pidf<2, kExtended>::step", adrc_stack_probe_q15pidf2x, false},
  };
  for (Entry& e : entries) {
    for (int path = 0; path < 3; ++path) {
      set_inputs(path, e.is_float);
      for (int tick = 0; tick < 50; ++tick) {
        const std::uint32_t depth = measure(e.probe);
        e.deepest = depth > e.deepest ? depth : e.deepest;
      }
    }
  }
  // Manual mode once for every controller, measured the same way.
  g_adrc1f.set_manual(0.5F);
  g_adrc2f.set_manual(0.5F);
  g_pidf1f.set_manual(0.5F);
  g_pidf2f.set_manual(0.5F);
  g_exact1f.set_manual(0.5F);
  g_exact2f.set_manual(0.5F);
  g_q15adrc1.set_manual(adrc::Q15::from_double(0.25));
  g_q15adrc2.set_manual(adrc::Q15::from_double(0.25));
  g_q15pidf1.set_manual(adrc::Q15::from_double(0.25));
  g_q15pidf2.set_manual(adrc::Q15::from_double(0.25));
  g_q15exact1.set_manual(adrc::Q15::from_double(0.25));
  g_q15exact2.set_manual(adrc::Q15::from_double(0.25));
  g_q15adrc1x.set_manual(adrc::Q15::from_double(0.25));
  g_q15adrc2x.set_manual(adrc::Q15::from_double(0.25));
  g_q15pidf1x.set_manual(adrc::Q15::from_double(0.25));
  g_q15pidf2x.set_manual(adrc::Q15::from_double(0.25));
  for (Entry& e : entries) {
    set_inputs(0, e.is_float);
    const std::uint32_t depth = measure(e.probe);
    e.deepest = depth > e.deepest ? depth : e.deepest;
  }

  const std::uint32_t control = measure(uses_64_bytes);
  sh::write("stack of the positive control (a 64-byte array): ");
  sh::write_uint(control);
  sh::write(" bytes measured\n");
  check(control >= 64 && control <= 96, "the measurement sees a 64-byte frame");
  for (const Entry& e : entries) {
    sh::write("stack ");
    sh::write(e.name);
    sh::write(": ");
    sh::write_uint(e.deepest);
    sh::write(" bytes measured (bound ");
    sh::write_uint(ADRC_STACK_BOUND);
    sh::write(")\n");
    check(e.deepest <= ADRC_STACK_BOUND, e.name);  // 0 is possible: a leaf step in registers only (M4F)
  }
  return finish("stack_usage_target_test");
}
