// Tuning at compile time (static_assert) and its consistency at run time.
#include "adrc/tuning.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using adrc::AdrcDesign;
using adrc::Status;

constexpr AdrcDesign kPaperOrder1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
constexpr AdrcDesign kPaperOrder2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};

// Compile-time checks: a firmware configuration can be verified by static_assert.
static_assert(adrc::validate(kPaperOrder1) == Status::kOk);
static_assert(adrc::validate(kPaperOrder1, adrc::Seconds{0.001}) == Status::kOk);
static_assert(adrc::validate(AdrcDesign{3, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}) ==
              Status::kInvalidOrder);
static_assert(adrc::validate(kPaperOrder1, adrc::Seconds{0.5}) == Status::kSamplePeriodTooLarge);
static_assert(adrc::adrc_gains(kPaperOrder1).k_p == 4.0);
static_assert(adrc::adrc_gains(kPaperOrder1).wo_rad_s == 40.0);
static_assert(adrc::adrc_gains(kPaperOrder2).k_d == 2.4);
static_assert(adrc::discrete_observer(kPaperOrder1, 0.001).beta > 0.96078943915232 &&
              adrc::discrete_observer(kPaperOrder1, 0.001).beta < 0.96078943915233);
static_assert(adrc::pidf_equivalent(kPaperOrder1).b == 0.175);

TEST(Tuning, ConstexprAndRuntimeAgree) {
  const AdrcDesign runtime_design{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  constexpr auto compile_time = adrc::discrete_observer(kPaperOrder1, 0.001);
  const auto run_time = adrc::discrete_observer(runtime_design, 0.001);
  EXPECT_EQ(compile_time.beta, run_time.beta);
  EXPECT_EQ(compile_time.observer_gains[1], run_time.observer_gains[1]);
  EXPECT_NEAR(run_time.beta, std::exp(-0.04), 1e-16);
}

TEST(Tuning, SecondOrderPidfMatchesFormulas) {
  const auto p = adrc::pidf_equivalent(kPaperOrder2);
  const double g = 10.0, ts = 5.0, q = 3 * g * g + 6 * g + 1;
  EXPECT_NEAR(p.tf_s, ts / (6 * std::sqrt(q)), 1e-15);
  EXPECT_NEAR(p.d, (3 * g + 2) / (2 * std::sqrt(q)), 1e-15);
  EXPECT_NEAR(p.b * p.kp, 36.0 / (ts * ts), 1e-12);  // b kp = KP / b0
}

}  // namespace
