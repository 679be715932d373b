// adrc identify on synthetic bench tests: known plants K / (T s + 1)^n e^(-s L)
// sampled exactly (adrc_sim's ZOH with dead time), step and bump inputs,
// seeded measurement noise of 0.3 % of the response; the FOPDT fit (n = 1)
// and the SOPDT fit (n = 2, both time constants T) must give K within 3 %,
// the sum of the time constants within 5 %, L within 20 % or two samples,
// b0 = K / T^n within 10 %. Bad files give one
// clear error naming --csv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "adrc_sim/margins.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_tools/identify.hpp"
#include "adrc_tools/usage_error.hpp"

namespace {

struct Plant {
  int order;
  double k, t, delay, h;
  bool bump;
};

std::string write_test(const Plant& p, unsigned seed, const std::string& name) {
  const auto cont = p.order == 1 ? adrc_sim::first_order_plant(p.k, p.t) : adrc_sim::second_order_plant(p.k, p.t, 1.0);
  const auto sys = adrc_sim::as_state_space(adrc_sim::discretize_with_delay(cont, p.h, p.delay));
  const double settle = p.order * p.t + p.delay;
  const auto n = static_cast<std::size_t>(std::ceil(8.0 * settle / p.h)) + 40;
  const std::size_t start = 20;  // samples before the step
  const double u0 = 0.3, du = 0.5, y_offset = 1.7;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.003 * std::fabs(p.k * du));
  const std::string path = testing::TempDir() + name;
  std::ofstream out(path);
  out << "t,u,y\n";
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.states());
  // The plant rests at u0: deviations from it (a linear plant).
  for (std::size_t k = 0; k < n; ++k) {
    const bool on = k >= start && (!p.bump || k < start + static_cast<std::size_t>(std::ceil(2.0 * settle / p.h)));
    const double u = u0 + (on ? du : 0.0);
    const double y = y_offset + p.k * u0 + (sys.c * x)(0) + noise(rng);
    char line[128];
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g\n", static_cast<double>(k) * p.h, u, y);
    out << line;
    x = sys.a * x + sys.b.col(0) * (u - u0);
  }
  return path;
}

TEST(AdrcIdentify, RecoversKnownPlants) {
  const Plant plants[] = {
      {1, 1.0, 1.0, 0.1, 0.01, false},  {1, 2.5, 0.3, 0.0, 0.005, false}, {1, -0.8, 5.0, 1.3, 0.1, false},
      {1, 1.5, 2.0, 0.25, 0.02, true},  {2, 1.0, 1.0, 0.2, 0.01, false},  {2, 4.0, 0.5, 0.0, 0.01, false},
      {2, -2.0, 3.0, 0.8, 0.05, true},  {2, 0.5, 0.2, 0.035, 0.002, false},
  };
  unsigned seed = 1;
  for (const Plant& p : plants) {
    ++seed;
    const std::string path = write_test(p, seed, "identify_" + std::to_string(seed) + ".csv");
    adrc::tools::IdentifyOptions options;
    options.model = p.order == 1 ? adrc::tools::ModelKind::kFopdt : adrc::tools::ModelKind::kSopdt;
    const adrc::tools::Identified m = adrc::tools::identify_csv(path, options);
    const std::string what = "order " + std::to_string(p.order) + " K " + std::to_string(p.k) + " T " +
                             std::to_string(p.t) + " L " + std::to_string(p.delay) + (p.bump ? " bump" : " step") +
                             ": K " + std::to_string(m.model.gain) + " T1 " + std::to_string(m.model.t1_s) + " T2 " +
                             std::to_string(m.model.t2_s) + " L " + std::to_string(m.model.delay_s);
    EXPECT_NEAR(m.model.gain, p.k, 0.03 * std::fabs(p.k)) << what;
    // Two equal time constants: their sum is well determined, their split is not (to first order).
    EXPECT_NEAR(m.model.lag_s(), p.order * p.t, 0.05 * p.order * p.t) << what;
    EXPECT_NEAR(m.model.delay_s, p.delay, std::fmax(0.2 * p.delay, 2.0 * p.h)) << what;
    const double b0 = p.k / std::pow(p.t, p.order);
    const double fitted_b0 = p.order == 1 ? m.b0.value : m.b0_order2.value;
    EXPECT_NEAR(fitted_b0, b0, 0.1 * std::fabs(b0)) << what;
    EXPECT_NEAR(m.sample_period_s, p.h, 1e-9 * p.h);
    ASSERT_TRUE(m.usable()) << what << ": " << (m.refusals.empty() ? "" : m.refusals.front());
    // The suggestion is a design that adrc check finds stable with margins on the identified model.
    EXPECT_TRUE(m.check.margins.stable) << what;
    EXPECT_GE(m.check.margins.gain_margin, 2.0) << what;
    EXPECT_GE(m.check.margins.phase_margin_deg, 30.0) << what;
    EXPECT_GT(m.check.margins.delay_margin_s, 0.0) << what;
    const auto& q = m.suggestion.request;
    EXPECT_EQ(adrc::validate(q.design, adrc::Seconds{q.sample_period_s}), adrc::Status::kOk) << what;
  }
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

void expect_csv_error(const std::string& path, const std::string& part) {
  try {
    (void)adrc::tools::identify_csv(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const adrc::tools::UsageError& e) {
    EXPECT_EQ(e.option(), "--csv");
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(AdrcIdentify, RejectsDataWithoutAStepTooShortOrNaN) {
  std::string flat = "t,u,y\n", shortish = "t,u,y\n", nan = "t,u,y\n", late = "t,u,y\n";
  for (int k = 0; k < 50; ++k) {
    const std::string t = std::to_string(0.1 * k);
    flat += t + ",1," + std::to_string(0.01 * (k % 3)) + "\n";
    late += t + "," + (k >= 45 ? "2" : "1") + ",0\n";
    nan += t + ",1," + (k == 17 ? "nan" : "0") + "\n";
  }
  for (int k = 0; k < 12; ++k) shortish += std::to_string(0.1 * k) + "," + (k >= 3 ? "1" : "0") + ",0\n";
  expect_csv_error(write_text("flat.csv", flat), "u never changes");
  expect_csv_error(write_text("short.csv", shortish), "too short");
  expect_csv_error(write_text("late.csv", late), "too short after the step");
  expect_csv_error(write_text("nan.csv", nan), "line 19: y = 'nan' is not a finite number");
  expect_csv_error(write_text("nocol.csv", "time,u,y\n0,0,0\n"), "lacks a column t, u or y");
  expect_csv_error(testing::TempDir() + "missing.csv", "cannot read");
}

}  // namespace
