// On the target: bandwidth tuning and Herbst's discrete observer for the
// paper's case (order 1, Tset = 1 s, g = 10, b0 = 1, h = 1 ms) against the
// golden values, in double (soft-float except on the M7); the closed loop
// against tests/golden/o1_paper_discrete_step.csv in double and in float
// (the FPU where the core has one, else soft-float); IEEE-754 float arithmetic bit-exact,
// and the float loop bit-exact with the host where no FMA is used.
#include <cstdint>

#if defined(__ARM_FP)
#include "adrc/board/cortex_m.hpp"
#endif
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"
#include "board.hpp"
#include "paper_loop.hpp"
#include "target_check.hpp"

namespace {

using namespace adrc;
using namespace adrc::target_test;

// The design checked at compile time, too.
static_assert(validate(kPaperDesign, adrc::Seconds{kPaperSamplePeriod_s}) == Status::kOk);
static_assert(adrc_gains(kPaperDesign).k_p == 4.0);
static_assert(adrc_gains(kPaperDesign).wo_rad_s == 40.0);

constexpr double kTol = 1e-12;  // relative, double

// Inputs the compiler cannot fold: the computation runs on the target.
volatile double g_settling_time_s = 1.0;
volatile double g_observer_factor = 10.0;
volatile double g_b0 = 1.0;
volatile double g_sample_period_s = 0.001;
volatile float g_one = 1.0f;
volatile float g_three = 3.0f;
volatile float g_tenth = 0.1f;
volatile float g_fifth = 0.2f;

void check_design() {
  const AdrcDesign design{1, adrc::Seconds{g_settling_time_s}, adrc::ObserverFactor{g_observer_factor},
                          adrc::InputGain{g_b0}};
  const double h = g_sample_period_s;
  check(validate(design, adrc::Seconds{h}) == Status::kOk, "validate(paper design, adrc::Seconds{h}) == kOk");
  check(validate(AdrcDesign{3, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}) ==
            Status::kInvalidOrder,
        "order 3 rejected");
  const AdrcGains gains = adrc_gains(design);
  check_rel(gains.k_p, 4.0, kTol, "KP");
  check_rel(gains.wo_rad_s, 40.0, kTol, "wo");
  check_rel(gains.observer_gains[0], 80.0, kTol, "L_continuous[0]");
  check_rel(gains.observer_gains[1], 1600.0, kTol, "L_continuous[1]");
  const DiscreteObserver observer = discrete_observer(design, h);
  check_rel(observer.beta, 0.9607894391523232, kTol, "beta");
  check_rel(observer.observer_gains[0], 0.07688365361336424, kTol, "L_discrete[0]");
  check_rel(observer.observer_gains[1], 1.5374680819893667, kTol, "L_discrete[1]");
}

// Golden closed loop, r = 1 from k = 0: (k, y(k), u(k)).
struct GoldenRow {
  int k;
  double y;
  double u;
};
constexpr GoldenRow kGolden[] = {{0, 0.0, 4.0},
                                 {1, 0.0039980006665000338, 3.9840036887756987},
                                 {100, 0.32059118275046466, 2.893098453828193},
                                 {1000, 0.97732048944127115, 1.0628628853609343},
                                 {2000, 0.99948085332115155, 1.0014389665981898}};

template <typename T>
void check_closed_loop(double y_tol, double u_tol, const char* y_name, const char* u_name) {
  const AdrcDesign design{1, adrc::Seconds{g_settling_time_s}, adrc::ObserverFactor{g_observer_factor},
                          adrc::InputGain{g_b0}};
  const double h = g_sample_period_s;
  PaperAdrc<T> controller(adrc_gains(design), discrete_observer(design, h), design.b0);
  FirstOrderPlant<T> plant(1.0, 1.0, h);
  const GoldenRow* row = kGolden;
  for (int k = 0; k <= 2000; ++k) {
    const T y = plant.y;
    const T u = controller.update(static_cast<T>(g_one), y);
    if (k == row->k) {
      if (row->y == 0.0) {
        check(y == 0, y_name);
      } else {
        check_rel(static_cast<double>(y), row->y, y_tol, y_name);
      }
      check_rel(static_cast<double>(u), row->u, u_tol, u_name);
      ++row;
    }
    plant.apply(u);
  }
}

void check_float_bits() {
  check_bits(g_one / g_three, 0x3EAAAAAB, "1.0f / 3.0f");
  check_bits(g_tenth + g_fifth, 0x3E99999A, "0.1f + 0.2f");
  const float tiny = 1.4e-45f * g_one;  // smallest subnormal: the FPU must not flush it
  check_bits(tiny * (g_three - g_one), 0x00000002, "2 * min subnormal");
#if defined(__ARM_FEATURE_FMA)
  // GCC contracts a * b + c into vfma.f32 here (-ffp-contract=fast is its
  // default, also with -std=c++17): one rounding instead of two, so the float
  // loop ends a few ulp away from the host's; the golden check above bounds it.
  sh::write("note float loop: fused multiply-add in use, not bit-compared with the host\n");
#else
  // Without FMA the float loop performs the host's IEEE-754 operations one by
  // one: bit-exact after 1000 and 2000 ticks (bits from the host build).
  const AdrcDesign design{1, adrc::Seconds{g_settling_time_s}, adrc::ObserverFactor{g_observer_factor},
                          adrc::InputGain{g_b0}};
  PaperAdrc<float> controller(adrc_gains(design), discrete_observer(design, g_sample_period_s), 1.0);
  FirstOrderPlant<float> plant(1.0, 1.0, g_sample_period_s);
  for (int k = 0; k <= 2000; ++k) {
    const float y = plant.y;
    const float u = controller.update(g_one, y);
    if (k == 1000) check_bits(y, 0x3F7A31B0, "float loop y(1000)");
    if (k == 2000) {
      check_bits(y, 0x3F7FDE0D, "float loop y(2000)");
      check_bits(u, 0x3F802FAE, "float loop u(2000)");
    }
    plant.apply(u);
  }
#endif
}

}  // namespace

int main() {
  board::init();
  board::log("adrc tuning target test on ");
  board::log(board::kBoardName);
  board::log("\n");
  sh::write("tuning_target_test on ");
  sh::write(board::kBoardName);
#if defined(__ARM_FP)
  sh::write(" (hardware float)\n");
  check(((board::cortex_m::reg(board::cortex_m::kScbCpacr) >> 20) & 0xFU) == 0xFU,
        "start-up enabled the FPU (CPACR CP10, CP11)");
#else
  sh::write(" (soft-float)\n");
#endif
  check_design();
  check_closed_loop<double>(1e-12, 1e-12, "double loop y", "double loop u");
  check_closed_loop<float>(1e-5, 1e-4, "float loop y", "float loop u");
  check_float_bits();
  return finish("tuning_target_test");
}
