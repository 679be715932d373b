// Compile check (tests/core/CMakeLists.txt, the compile_mistake_* tests):
// configuration mistakes that must not compile. Built once as is (the
// correct forms: it must compile, which proves the harness can pass) and
// once per mistake with -DCASE_<NAME>, which swaps one correct line for the
// mistake; each of those builds must fail with a diagnostic that names the
// cause (tests/core/compile_mistake.cmake checks both).
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/tick_loop.hpp"
#include "adrc/units.hpp"

namespace {

using namespace adrc::literals;

constexpr adrc::AdrcDesign kDesign{1, 1.0_s, adrc::ObserverFactor{10}, adrc::InputGain{1}};
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{2}, adrc::UFullScale{8}};

// Every quantity has its own type; none converts into another.
static_assert(!std::is_convertible_v<double, adrc::Seconds>);
static_assert(!std::is_convertible_v<adrc::Seconds, double>);
static_assert(!std::is_convertible_v<adrc::PerSecond, adrc::Seconds>);
static_assert(!std::is_convertible_v<adrc::ObserverFactor, adrc::InputGain>);
static_assert(!std::is_convertible_v<adrc::YFullScale, adrc::UFullScale>);
static_assert(std::is_trivially_copyable_v<adrc::AdrcDesign> && std::is_trivially_copyable_v<adrc::Q15Scaling> &&
              std::is_trivially_copyable_v<adrc::OutputLimits<float>>);

// A compile-time controller of a refused design does not compile, and the
// compiler's message names the status (here: U too small for the states).
#if defined(CASE_Q15_FIXED_REFUSED_DESIGN)
constexpr auto kTight = adrc::Q15Adrc<2>::design({2, 1.0_s, adrc::ObserverFactor{10}, adrc::InputGain{1}}, 1_ms,
                                                 {adrc::YFullScale{1}, adrc::UFullScale{0.001}});
#else
constexpr auto kTight = adrc::Q15Adrc<2>::design({2, 1.0_s, adrc::ObserverFactor{10}, adrc::InputGain{1}}, 1_ms,
                                                 {adrc::YFullScale{1}, adrc::UFullScale{10}});
#endif

adrc::Status run() {
  adrc::Status s = adrc::Status::kOk;
  const auto keep = [&s](adrc::Status t) {
    if (t != adrc::Status::kOk) s = t;
  };

#if defined(CASE_DESIGN_FROM_DOUBLES)
  constexpr adrc::AdrcDesign d{1, 1.0, 1.0, 10.0};  // which is g, which is b0?
#elif defined(CASE_G_B0_SWAPPED)
  constexpr adrc::AdrcDesign d{1, 1.0_s, adrc::InputGain{1}, adrc::ObserverFactor{10}};
#elif defined(CASE_SETTLING_TIME_G_SWAPPED)
  constexpr adrc::AdrcDesign d{1, adrc::ObserverFactor{10}, 1.0_s, adrc::InputGain{1}};
#else
  constexpr adrc::AdrcDesign d{1, 1.0_s, adrc::ObserverFactor{10}, adrc::InputGain{1}};
#endif
  keep(adrc::validate(d));

  adrc::Adrc1f c;
#if defined(CASE_CONFIGURE_BARE_PERIOD)
  keep(c.configure(kDesign, 0.001, {-1.5F, 1.5F}));  // 1 ms? 1 s? 0.001 what?
#elif defined(CASE_CONFIGURE_BRACED_PERIOD)
  keep(c.configure(kDesign, {0.001}, {-1.5F, 1.5F}));
#elif defined(CASE_PER_SECOND_AS_PERIOD)
  keep(c.configure(kDesign, adrc::PerSecond{1000}, {-1.5F, 1.5F}));  // a rate is not a duration
#else
  keep(c.configure(kDesign, 1_ms, {-1.5F, 1.5F}));
#endif

#if defined(CASE_DESIGN_BARE_PERIOD)
  keep(adrc::Adrc1f::design(kDesign, 1.0).status);  // meant 1 ms
#else
  keep(adrc::Adrc1f::design(kDesign, 1_ms).status);
#endif

#if defined(CASE_RETUNE_BARE_PERIOD)
  keep(c.retune(kDesign, 2.0));
#else
  keep(c.retune(kDesign, 2_ms));
#endif

#if defined(CASE_VALIDATE_BARE_PERIOD)
  keep(adrc::validate(kDesign, 0.001));
#else
  keep(adrc::validate(kDesign, 1_ms));
#endif

#if defined(CASE_Q15_BARE_PERIOD)
  keep(adrc::design_q15_adrc<1>(kDesign, 0.001, kScaling).status);
#else
  keep(adrc::design_q15_adrc<1>(kDesign, 1_ms, kScaling).status);
#endif

#if defined(CASE_RATE_BARE)
  const adrc::OutputLimits<float> limits{-1.5F, 1.5F, 5.0F};  // per second or per tick?
#else
  const adrc::OutputLimits<float> limits{-1.5F, 1.5F, adrc::PerSecond{5000}};
#endif
  keep(c.set_limits(limits));

#if defined(CASE_SCALING_FROM_DOUBLES)
  constexpr adrc::Q15Scaling scaling{2.0, 8.0};
#elif defined(CASE_SCALING_Y_U_SWAPPED)
  constexpr adrc::Q15Scaling scaling{adrc::UFullScale{8}, adrc::YFullScale{2}};
#else
  constexpr adrc::Q15Scaling scaling{adrc::YFullScale{2}, adrc::UFullScale{8}};
#endif
  keep(adrc::validate(scaling));

  adrc::PidfExact<float, 1> exact;
#if defined(CASE_TRACKING_TIME_BARE)
  keep(exact.configure(kDesign, 1_ms, {}, adrc::AntiWindup::kTracking, 0.05));
#else
  keep(exact.configure(kDesign, 1_ms, {}, adrc::AntiWindup::kTracking, 50_ms));
#endif

#if defined(CASE_TICK_LOOP_BARE_PERIOD)
  keep(adrc::check_sample_period(adrc::tick_loop_config(1'000'000, 1000), 1'000'000, 0.001));
#else
  keep(adrc::check_sample_period(adrc::tick_loop_config(1'000'000, 1000), 1'000'000, 1_ms));
#endif

#if defined(CASE_PIDF_GAINS_POSITIONAL)
  const adrc::PidfGains gains{2.0, 0.5, 0.0, 0.01};  // which is ki, which is Tf?
#else
  adrc::PidfGains gains;
  gains.kp = 2.0;
  gains.ki = 0.5;
  gains.tf_s = 0.01;
#endif
  keep(adrc::Pidf1f::design(gains, 1_ms).status);

  [[maybe_unused]] adrc::Q15Fixed<kTight> fixed;

#if defined(CASE_SECONDS_AS_DOUBLE)
  const double h_s = 1_ms;  // read it with value()
#else
  const double h_s = (1_ms).value();
#endif
  return h_s > 0.0 ? s : adrc::Status::kInvalidSamplePeriod;
}

}  // namespace

int main() { return run() == adrc::Status::kOk ? 0 : 1; }
