// The named quantities (adrc/units.hpp) and the configuration types built
// from them: values, literals, constexpr use, and that a design through them
// gives the same coefficients bit for bit as the same numbers did before.
// The mistakes they exist to refuse are the compile_mistake_* tests.
#include "adrc/units.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/limits.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"

namespace {

using namespace adrc::literals;

// Literals: the integer forms are the double of the decimal value, exactly.
static_assert((1_s).value() == 1.0);
static_assert((0.5_s).value() == 0.5);
static_assert((1_ms).value() == 0.001);
static_assert((2_ms).value() == 0.002);
static_assert((250_ms).value() == 0.25);
static_assert((50_us).value() == 50e-6);
static_assert((100_us).value() == 1e-4);
static_assert((0.5_ms).value() == 0.0005);
static_assert(adrc::Seconds{}.value() == 0.0);

// Literal types, trivially copyable, no bigger than their double.
static_assert(std::is_trivially_copyable_v<adrc::Seconds> && sizeof(adrc::Seconds) == sizeof(double));
static_assert(std::is_trivially_copyable_v<adrc::PerSecond> && std::is_trivially_copyable_v<adrc::YFullScale>);
static_assert(std::is_trivially_copyable_v<adrc::AdrcDesign> && std::is_trivially_copyable_v<adrc::Q15Scaling>);
static_assert(std::is_trivially_copyable_v<adrc::OutputLimits<float>>);
static_assert(!std::is_aggregate_v<adrc::AdrcDesign> && !std::is_aggregate_v<adrc::Q15Scaling>);

// The fields keep their names and SI units.
constexpr adrc::AdrcDesign kDesign{2, 5_s, adrc::ObserverFactor{8}, adrc::InputGain{-2.5}};
static_assert(kDesign.order == 2 && kDesign.settling_time_s == 5.0 && kDesign.observer_factor == 8.0 &&
              kDesign.b0 == -2.5);
constexpr adrc::AdrcDesign kDefault{};
static_assert(kDefault.order == 1 && kDefault.settling_time_s == 1.0 && kDefault.observer_factor == 10.0 &&
              kDefault.b0 == 1.0);
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{3.3}, adrc::UFullScale{12}};
static_assert(kScaling.y_full_scale == 3.3 && kScaling.u_full_scale == 12.0);
static_assert(adrc::Q15Scaling{}.y_full_scale == 1.0 && adrc::Q15Scaling{}.u_full_scale == 1.0);

constexpr adrc::OutputLimits<float> kNone{};
constexpr adrc::OutputLimits<float> kBounds{-1.5F, 1.5F};
constexpr adrc::OutputLimits<float> kRated{-1.5F, 1.5F, adrc::PerSecond{200}};
static_assert(kNone.u_min == -std::numeric_limits<float>::infinity() &&
              kNone.rate_per_s == std::numeric_limits<float>::infinity());
static_assert(kBounds.u_min == -1.5F && kBounds.u_max == 1.5F &&
              kBounds.rate_per_s == std::numeric_limits<float>::infinity());
static_assert(kRated.rate_per_s == 200.0F);
static_assert(adrc::OutputLimits<double>{-1.0, 1.0, adrc::PerSecond{0.1}}.rate_per_s == 0.1);

// A pure change of the interface: 1_ms and Seconds{0.001} are the same h.
constexpr auto kByLiteral = adrc::Adrc1f::design({1, 1_s, adrc::ObserverFactor{10}, adrc::InputGain{1}}, 1_ms, kRated);
constexpr auto kByValue = adrc::Adrc1f::design(
    {1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, adrc::Seconds{0.001}, kRated);
static_assert(kByLiteral.status == adrc::Status::kOk);
static_assert(kByLiteral.coefficients.law.observer_gain_w == kByValue.coefficients.law.observer_gain_w &&
              kByLiteral.coefficients.law.beta2 == kByValue.coefficients.law.beta2 &&
              kByLiteral.coefficients.limits.max_step == kByValue.coefficients.limits.max_step);

TEST(Units, TheLimitsInForceReadBackAsConfigured) {
  adrc::Adrc1f c;
  ASSERT_EQ(c.configure(kDefault, 1_ms, kRated), adrc::Status::kOk);
  const adrc::OutputLimits<float> read = c.limits();
  EXPECT_EQ(read.u_min, kRated.u_min);
  EXPECT_EQ(read.u_max, kRated.u_max);
  EXPECT_EQ(read.rate_per_s, kRated.rate_per_s);
  EXPECT_EQ(c.sample_period_s(), 0.001F);
}

TEST(Units, ARatePerSecondIsMultipliedByTheSamplePeriod) {
  // 200 units per second at h = 1 ms: 0.2 per tick, never the 200 itself.
  EXPECT_FLOAT_EQ(kByLiteral.coefficients.limits.max_step, 0.2F);
  const auto at_10_ms = adrc::Adrc1f::design(kDefault, 10_ms, kRated);
  ASSERT_EQ(at_10_ms.status, adrc::Status::kOk);
  EXPECT_FLOAT_EQ(at_10_ms.coefficients.limits.max_step, 2.0F);
}

}  // namespace
