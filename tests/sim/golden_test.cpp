// The reference models against the independent golden data of tests/golden:
// every case listed in cases.json (a case added there is picked up here).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "adrc/tuning.hpp"
#include "adrc_sim/closed_loop.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/golden.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "sim_test_util.hpp"

namespace adrc_sim {
// Shown by GoogleTest (and in the CTest names) instead of the object's bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }
}  // namespace adrc_sim

namespace {

using adrc_sim::GoldenCase;
using adrc_sim_test::rel_err;
using adrc_sim_test::sci;

const std::string kGoldenDir = ADRC_GOLDEN_DIR;

std::vector<GoldenCase> cases_or_empty() {
  try {
    return adrc_sim::load_golden_cases(kGoldenDir);
  } catch (const std::exception&) {
    return {};  // reported by SimGoldenFiles.CasesLoad
  }
}

adrc_sim::StateSpace plant_of(const GoldenCase& c) {
  return c.plant_order == 1 ? adrc_sim::first_order_plant(c.plant_gain, c.plant_time_s)
                            : adrc_sim::second_order_plant(c.plant_gain, c.plant_time_s, c.plant_damping);
}

std::string file_of(const GoldenCase& c, const char* suffix) { return kGoldenDir + "/" + c.name + suffix; }

TEST(SimGoldenFiles, CasesLoad) {
  const std::vector<GoldenCase> cases = adrc_sim::load_golden_cases(kGoldenDir);
  EXPECT_FALSE(cases.empty());
}

class SimGolden : public ::testing::TestWithParam<GoldenCase> {};

void expect_rel(double actual, const nlohmann::json& expected, const std::string& what) {
  const double e = expected.get<double>();
  EXPECT_LE(rel_err(actual, e), 1e-12) << what << ": " << actual << " vs " << e;
}

TEST_P(SimGolden, GainsMatch) {
  const GoldenCase& c = GetParam();
  const nlohmann::json& j = c.raw;
  ASSERT_EQ(adrc::validate(c.design, adrc::Seconds{c.sample_period_s}), adrc::Status::kOk);
  const adrc::AdrcGains g = adrc::adrc_gains(c.design);
  expect_rel(g.k_p, j.at("KP"), "KP");
  expect_rel(g.k_d, j.at("KD"), "KD");
  expect_rel(g.wc_rad_s, j.at("wc"), "wc");
  expect_rel(g.wo_rad_s, j.at("wo"), "wo");
  const auto n = static_cast<std::size_t>(c.design.order) + 1;
  ASSERT_EQ(j.at("L_continuous").size(), n);
  for (std::size_t i = 0; i < n; ++i) expect_rel(g.observer_gains[i], j.at("L_continuous")[i], "L_continuous");
  const adrc::PidfGains p = adrc::pidf_equivalent(c.design);
  const nlohmann::json& jp = j.at("pidf");
  expect_rel(p.kp, jp.at("kp"), "kp");
  expect_rel(p.ki, jp.at("ki"), "ki");
  expect_rel(p.kd, jp.at("kd"), "kd");
  expect_rel(p.tf_s, jp.at("Tf"), "Tf");
  if (jp.at("d").is_null()) {
    EXPECT_EQ(p.d, 0.0);  // first-order filter
  } else {
    expect_rel(p.d, jp.at("d"), "d");
  }
  expect_rel(p.b, jp.at("b"), "b");
  const adrc::DiscreteObserver o = adrc::discrete_observer(c.design, c.sample_period_s);
  expect_rel(o.beta, j.at("beta"), "beta");
  ASSERT_EQ(j.at("L_discrete").size(), n);
  for (std::size_t i = 0; i < n; ++i) expect_rel(o.observer_gains[i], j.at("L_discrete")[i], "L_discrete");
}

TEST_P(SimGolden, FrequencyResponsesMatch) {
  const GoldenCase& c = GetParam();
  const adrc_sim::CsvTable t = adrc_sim::read_csv(file_of(c, "_freq.csv"));
  ASSERT_GT(t.rows(), 0U);
  const adrc_sim::StateSpace adrc = adrc_sim::adrc_continuous(c.design);
  const adrc_sim::StateSpace pidf = adrc_sim::pidf_equivalent(c.design);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double w = t.column("w")[i];
    const auto col = [&](const char* name) { return t.column(name)[i]; };
    const adrc_sim::ControllerResponse a = adrc_sim::controller_response(adrc, w);
    const adrc_sim::ControllerResponse p = adrc_sim::controller_response(pidf, w);
    const double errs[] = {rel_err(a.cr, {col("adrc_cr_re"), col("adrc_cr_im")}),
                           rel_err(a.cy, {col("adrc_cy_re"), col("adrc_cy_im")}),
                           rel_err(p.cr, {col("pidf_cr_re"), col("pidf_cr_im")}),
                           rel_err(p.cy, {col("pidf_cy_re"), col("pidf_cy_im")})};
    for (double e : errs) {
      worst = std::max(worst, e);
      EXPECT_LE(e, 1e-9) << "w " << w;
    }
  }
  RecordProperty("worst_relative_error", sci(worst));
  std::printf("%s: worst relative error %s\n", c.name.c_str(), sci(worst).c_str());
}

TEST_P(SimGolden, DiscreteStepMatches) {
  const GoldenCase& c = GetParam();
  const adrc_sim::CsvTable t = adrc_sim::read_csv(file_of(c, "_discrete_step.csv"));
  ASSERT_GT(t.rows(), 1U);
  adrc_sim::Limits limits;
  if (c.umin) limits.umin = *c.umin;
  if (c.umax) limits.umax = *c.umax;
  adrc_sim::LinearController controller(adrc_sim::adrc_discrete_observer_form(c.design, c.sample_period_s));
  const adrc_sim::Trajectory run =
      adrc_sim::simulate_discrete(controller, plant_of(c), c.sample_period_s, t.column("r"), limits);
  double worst_y = 0.0;
  double worst_u = 0.0;
  for (std::size_t k = 0; k < t.rows(); ++k) {
    ASSERT_EQ(t.column("k")[k], static_cast<double>(k));
    ASSERT_NEAR(run.t[k], t.column("t")[k], 1e-12);
    worst_y = std::max(worst_y, std::abs(run.y[k] - t.column("y")[k]));
    worst_u = std::max(worst_u, std::abs(run.u[k] - t.column("u")[k]));
    ASSERT_NEAR(run.y[k], t.column("y")[k], 1e-9) << "tick " << k;
    ASSERT_NEAR(run.u[k], t.column("u")[k], 1e-9) << "tick " << k;
  }
  RecordProperty("worst_abs_error_y", sci(worst_y));
  RecordProperty("worst_abs_error_u", sci(worst_u));
  std::printf("%s: worst |dy| %s, |du| %s over %zu ticks\n", c.name.c_str(), sci(worst_y).c_str(),
              sci(worst_u).c_str(), t.rows());
}

TEST_P(SimGolden, ContinuousStepMatches) {
  const GoldenCase& c = GetParam();
  const adrc_sim::CsvTable t = adrc_sim::read_csv(file_of(c, "_continuous_step.csv"));
  ASSERT_GT(t.rows(), 1U);
  const adrc_sim::StateSpace loop = adrc_sim::close_loop(adrc_sim::adrc_continuous(c.design), plant_of(c));
  const adrc_sim::Trajectory run = adrc_sim::simulate_continuous_step(loop, t.column("t"), c.r);
  double worst_y = 0.0;
  double worst_u = 0.0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    worst_y = std::max(worst_y, std::abs(run.y[i] - t.column("y")[i]));
    worst_u = std::max(worst_u, std::abs(run.u[i] - t.column("u")[i]));
    ASSERT_NEAR(run.y[i], t.column("y")[i], 1e-6) << "t " << t.column("t")[i];
    ASSERT_NEAR(run.u[i], t.column("u")[i], 1e-6) << "t " << t.column("t")[i];
  }
  RecordProperty("worst_abs_error_y", sci(worst_y));
  RecordProperty("worst_abs_error_u", sci(worst_u));
  std::printf("%s: worst |dy| %s, |du| %s\n", c.name.c_str(), sci(worst_y).c_str(), sci(worst_u).c_str());
}

INSTANTIATE_TEST_SUITE_P(sim, SimGolden, ::testing::ValuesIn(cases_or_empty()),
                         [](const ::testing::TestParamInfo<GoldenCase>& param_info) {
                           std::string name = param_info.param.name;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

}  // namespace
