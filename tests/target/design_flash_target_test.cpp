// The flash a compile-time design saves (docs/controllers.md, "Design, then
// apply"): the same Adrc<float, 1> loop built twice, once designed at run
// time (ADRC_DESIGN_AT_RUN_TIME=1: configure(design, h) and
// apply(design(...)) in the firmware, which links the design's double
// arithmetic: soft double on the cores without a double FPU) and once from
// `constexpr` sets (0: configure(set), apply(other_set); built with
// NO_SOFT_DOUBLE). design_flash.cmake runs both under QEMU, requires the same
// command bits from both, and prints their sizes (text + data) and the
// difference:
//   DESIGN_FLASH core=<core> ctrl=adrc1_float run_time_design=<bytes> constexpr_sets=<bytes> saved=<bytes>
//
// The loop: r = 1, 1000 ticks at h = 1 ms on y' = u - y (Euler, float), the
// design Tset 1 s, g 10, b0 1, switched at tick 500 to Tset 0.5 s. Prints
// `u=<float bits>` of the last tick.
#include <cstdint>

#include "adrc/adrc.hpp"
#include "board.hpp"
#include "target_check.hpp"

#ifndef ADRC_DESIGN_AT_RUN_TIME
#error "define ADRC_DESIGN_AT_RUN_TIME to 0 or 1"
#endif

namespace {

using Ctrl = adrc::Adrc<float, 1>;
constexpr adrc::Seconds kSamplePeriod{0.001};
constexpr adrc::AdrcDesign kSlow{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
constexpr adrc::AdrcDesign kFast{1, adrc::Seconds{0.5}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};

#if ADRC_DESIGN_AT_RUN_TIME
// Read at run time (volatile), so that the compiler cannot fold the design.
volatile double g_settling_time_s = 1.0;
#else
// The pattern: the sets in flash, their status checked at compile time.
constexpr auto kSlowSet = Ctrl::design(kSlow, kSamplePeriod);
constexpr auto kFastSet = Ctrl::design(kFast, kSamplePeriod);
static_assert(kSlowSet.status == adrc::Status::kOk && kFastSet.status == adrc::Status::kOk);
#endif

}  // namespace

int main() {
  using adrc::target_test::check;
  adrc::board::init();
  Ctrl ctrl;
#if ADRC_DESIGN_AT_RUN_TIME
  adrc::AdrcDesign slow = kSlow;
  adrc::AdrcDesign fast = kFast;
  slow.settling_time_s = g_settling_time_s;
  fast.settling_time_s = g_settling_time_s * 0.5;
  check(ctrl.configure(slow, kSamplePeriod) == adrc::Status::kOk, "configure(design, h)");
#else
  check(ctrl.configure(kSlowSet) == adrc::Status::kOk, "configure(set)");
#endif
  float y = 0.0F;
  float u = 0.0F;
  for (int k = 0; k < 1000; ++k) {
    if (k == 500) {
#if ADRC_DESIGN_AT_RUN_TIME
      check(ctrl.apply(Ctrl::design(fast, kSamplePeriod)) == adrc::Status::kOk, "apply(design(...))");
#else
      check(ctrl.apply(kFastSet) == adrc::Status::kOk, "apply(set)");
#endif
    }
    u = ctrl.step(1.0F, y);
    y += 0.001F * (u - y);
  }
  adrc::target_test::sh::write("u=");
  adrc::target_test::sh::write_hex(adrc::target_test::float_bits(u));
  adrc::target_test::sh::write("\n");
  return adrc::target_test::finish("design_flash_target_test");
}
