// The runtime ADRC (double and float) in closed loop against every
// tests/golden/*_discrete_step.csv: double within 1e-9 absolute, float within
// 1e-4 |r| in y and 1e-3 max|u| in u. Cases with limits run with the
// controller's own output limits (the limited u is what the observer sees).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "adrc/adrc.hpp"
#include "adrc_sim/golden.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"

namespace {

using adrc_sim::GoldenCase;

adrc_sim::StateSpace plant_of(const GoldenCase& c) {
  return c.plant_order == 1 ? adrc_sim::first_order_plant(c.plant_gain, c.plant_time_s)
                            : adrc_sim::second_order_plant(c.plant_gain, c.plant_time_s, c.plant_damping);
}

template <typename T>
adrc::OutputLimits<T> limits_of(const GoldenCase& c) {
  adrc::OutputLimits<T> l;
  if (c.umin) l.u_min = static_cast<T>(*c.umin);
  if (c.umax) l.u_max = static_cast<T>(*c.umax);
  return l;
}

template <typename T, int N>
adrc_sim::Trajectory run_case(const GoldenCase& c, std::size_t ticks) {
  adrc::Adrc<T, N> ctrl;
  EXPECT_EQ(ctrl.configure(c.design, adrc::Seconds{c.sample_period_s}, limits_of<T>(c)), adrc::Status::kOk);
  if constexpr (std::is_same_v<T, double>) {
    return adrc_sim::simulate_discrete(ctrl, plant_of(c), c.sample_period_s, ticks, c.r);
  } else {
    adrc::test::FloatAdaptor<adrc::Adrc<T, N>> a{&ctrl};
    return adrc_sim::simulate_discrete(a, plant_of(c), c.sample_period_s, ticks, c.r);
  }
}

template <typename T>
adrc_sim::Trajectory run_case(const GoldenCase& c, std::size_t ticks) {
  return c.design.order == 1 ? run_case<T, 1>(c, ticks) : run_case<T, 2>(c, ticks);
}

class RuntimeGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(RuntimeGolden, DoubleMatchesDiscreteStepWithin1e9) {
  const GoldenCase& c = GetParam();
  const auto golden = adrc_sim::read_csv(std::string(ADRC_GOLDEN_DIR) + "/" + c.name + "_discrete_step.csv");
  const auto sim = run_case<double>(c, golden.rows());
  EXPECT_LE(adrc::test::max_abs_diff(sim.y, golden.column("y")), 1e-9);
  EXPECT_LE(adrc::test::max_abs_diff(sim.u, golden.column("u")), 1e-9);
}

TEST_P(RuntimeGolden, FloatMatchesDiscreteStepWithinTolerance) {
  const GoldenCase& c = GetParam();
  const auto golden = adrc_sim::read_csv(std::string(ADRC_GOLDEN_DIR) + "/" + c.name + "_discrete_step.csv");
  const auto sim = run_case<float>(c, golden.rows());
  const double dy = adrc::test::max_abs_diff(sim.y, golden.column("y"));
  const double du = adrc::test::max_abs_diff(sim.u, golden.column("u"));
  std::printf("%s float: max|dy| = %.3g (|r| = %g), max|du| = %.3g (max|u| = %.3g)\n", c.name.c_str(), dy, c.r, du,
              adrc::test::max_abs(golden.column("u")));
  EXPECT_LE(dy, 1e-4 * std::fabs(c.r));
  EXPECT_LE(du, 1e-3 * adrc::test::max_abs(golden.column("u")));
}

std::vector<GoldenCase> cases() { return adrc_sim::load_golden_cases(ADRC_GOLDEN_DIR); }

INSTANTIATE_TEST_SUITE_P(AllGoldenCases, RuntimeGolden, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
