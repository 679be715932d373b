// The scenario options of adrc sim (adrc::tools::run_closed_loop): dead time,
// measurement noise, load step, rate limit and manual mode, each against an
// independent reference or the property it promises.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc_sim/margins.hpp"
#include "adrc_sim/simulate.hpp"
#include "adrc_tools/closed_loop_run.hpp"

namespace {

using adrc::tools::ControllerKind;
using adrc::tools::RunSpec;

RunSpec paper_order1(ControllerKind kind) {
  RunSpec s;
  s.design = {1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  s.sample_period_s = 0.01;
  s.plant = adrc::tools::make_plant({1, 1.0, 1.0, 1.0});
  s.r = 1.0;
  s.duration_s = 4.0;
  s.controller = kind;
  return s;
}

/// The tool's dead time (a command buffer and a split tick) against the plant
/// with the delay as states (adrc_sim::as_state_space) in adrc_sim::simulate_discrete.
TEST(SimScenario, DeadTimeMatchesTheDelayStatePlant) {
  for (double delay : {0.0, 0.01, 0.013, 0.0375}) {
    RunSpec s = paper_order1(ControllerKind::kAdrc);
    s.delay_s = delay;
    const auto tool = adrc::tools::run_closed_loop(s).trajectory;
    adrc::Adrc<double, 1> ctrl;
    ASSERT_EQ(ctrl.configure(s.design, adrc::Seconds{s.sample_period_s}), adrc::Status::kOk);
    struct Adaptor {
      adrc::Adrc<double, 1>* c;
      double step(double r, double y) { return c->step(r, y); }
    } a{&ctrl};
    const auto plant = adrc_sim::as_state_space(adrc_sim::discretize_with_delay(s.plant, s.sample_period_s, delay));
    const auto ref = adrc_sim::simulate_discrete(a, plant, s.sample_period_s, tool.y.size(), s.r);
    double gap = 0.0;
    for (std::size_t k = 0; k < tool.y.size(); ++k) gap = std::fmax(gap, std::fabs(tool.y[k] - ref.y[k]));
    EXPECT_LT(gap, 1e-12) << delay;
    // Nothing reaches y before the dead time has passed.
    for (std::size_t k = 0; tool.t[k] <= delay; ++k) EXPECT_EQ(tool.y[k], 0.0) << delay << " " << k;
  }
}

TEST(SimScenario, NoiseHasTheGivenSpreadAndSeed) {
  RunSpec s = paper_order1(ControllerKind::kPidfExact);
  s.noise_sigma = 0.01;
  s.seed = 7;
  s.duration_s = 40.0;
  const auto a = adrc::tools::run_closed_loop(s);
  ASSERT_EQ(a.y_measured.size(), a.trajectory.y.size());
  double sum = 0.0, sq = 0.0;
  const double n = static_cast<double>(a.y_measured.size());
  for (std::size_t k = 0; k < a.y_measured.size(); ++k) {
    const double e = a.y_measured[k] - a.trajectory.y[k];
    sum += e;
    sq += e * e;
  }
  EXPECT_NEAR(std::sqrt(sq / n - (sum / n) * (sum / n)), 0.01, 0.0005);  // 4001 samples: 1.1 % spread
  EXPECT_NEAR(sum / n, 0.0, 0.0006);
  EXPECT_EQ(adrc::tools::run_closed_loop(s).y_measured, a.y_measured);  // same seed, same run
  s.seed = 8;
  EXPECT_NE(adrc::tools::run_closed_loop(s).y_measured, a.y_measured);
}

TEST(SimScenario, LoadStepIsRejected) {
  for (ControllerKind kind : {ControllerKind::kAdrc, ControllerKind::kPidf, ControllerKind::kPidfExact}) {
    RunSpec s = paper_order1(kind);
    s.duration_s = 8.0;
    s.load_step = std::make_pair(3.0, -0.5);
    const auto t = adrc::tools::run_closed_loop(s).trajectory;
    const std::size_t at = 300;  // t = 3 s
    EXPECT_NEAR(t.y[at], 1.0, 1e-3);          // settled before the load
    EXPECT_LT(t.y[at + 20], 1.0 - 5e-3);      // the load pulls y down
    EXPECT_NEAR(t.y.back(), 1.0, 1e-4);       // integral action: back to r
    EXPECT_NEAR(t.u.back(), 1.0 + 0.5, 1e-3); // u = r / K - V
  }
}

TEST(SimScenario, RateLimitBindsAndHolds) {
  for (ControllerKind kind : {ControllerKind::kAdrc, ControllerKind::kPidf, ControllerKind::kPidfExact}) {
    RunSpec s = paper_order1(kind);
    s.rate_per_s = 2.0;
    const auto t = adrc::tools::run_closed_loop(s).trajectory;
    double largest = std::fabs(t.u[0]) / s.sample_period_s;  // from u = 0 before the first tick
    for (std::size_t k = 1; k < t.u.size(); ++k) largest = std::fmax(largest, std::fabs(t.u[k] - t.u[k - 1]) / s.sample_period_s);
    EXPECT_LE(largest, 2.0 * (1.0 + 1e-9));
    EXPECT_GE(largest, 2.0 * (1.0 - 1e-9));  // it binds: the unlimited step asks for more
    EXPECT_NEAR(t.y.back(), 1.0, 1e-2);
  }
}

TEST(SimScenario, ManualUntilAppliesTheCommandThenControls) {
  for (ControllerKind kind : {ControllerKind::kAdrc, ControllerKind::kPidf, ControllerKind::kPidfExact}) {
    RunSpec s = paper_order1(kind);
    s.duration_s = 6.0;
    s.manual_until = std::make_pair(2.0, 0.4);
    const auto t = adrc::tools::run_closed_loop(s).trajectory;
    for (std::size_t k = 0; k < 200; ++k) ASSERT_EQ(t.u[k], 0.4) << k;  // manual: the command given
    EXPECT_NEAR(t.y[199], 0.4 * (1.0 - std::exp(-1.99)), 1e-9);      // the plant's open-loop response
    EXPECT_NE(t.u[201], 0.4);                                          // automatic from t = 2 s
    EXPECT_NEAR(t.y.back(), 1.0, 1e-3);
  }
}

}  // namespace
