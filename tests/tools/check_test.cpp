// `adrc check` against closed-loop simulation with the runtime controllers:
// on random designs, plants, dead times, latencies and families, the loop
// with the plant gain at 0.97 x the reported gain margin settles and at
// 1.03 x it diverges; likewise with the dead time increased by 0.97 x and
// 1.03 x the reported delay margin. The simulation is adrc sim's
// (adrc::tools::run_closed_loop: the shipped controllers, the exact ZOH
// plant, the dead time split into whole samples and a fraction).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "adrc/adrc.hpp"
#include "adrc_tools/closed_loop_run.hpp"
#include "adrc_tools/loop_check.hpp"

namespace {

using adrc::tools::CheckRequest;
using adrc::tools::ControllerKind;

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

/// Growth of the loop's oscillation: the largest |y(k) - y(k-1)| over the last
/// quarter of the run against the quarter before (> 1: diverging).
double growth(const CheckRequest& q, double gain_factor, double extra_delay_s, double critical_rad_s) {
  adrc::tools::RunSpec s;
  s.design = q.design;
  s.sample_period_s = q.sample_period_s;
  adrc::tools::PlantSpec p = q.plant;
  p.gain *= gain_factor;
  s.plant = adrc::tools::make_plant(p);
  s.r = 1.0;
  s.delay_s = q.delay_s + q.latency * q.sample_period_s + extra_delay_s;
  s.controller = q.controller;
  s.delay_compensation = q.delay_compensation;
  // 120 periods of the critical oscillation, at least 4000 ticks.
  const double period = 2.0 * 3.14159265358979 / critical_rad_s;
  const double ticks = std::clamp(120.0 * period / q.sample_period_s, 4000.0, 400000.0);
  s.duration_s = ticks * q.sample_period_s;
  const auto y = adrc::tools::run_closed_loop(s).trajectory.y;
  const std::size_t n = y.size();
  for (double v : y) {
    if (!std::isfinite(v)) return std::numeric_limits<double>::infinity();  // diverged (the run overflowed)
  }
  auto amplitude = [&](std::size_t from, std::size_t to) {
    double a = 0.0;
    for (std::size_t k = from; k < to; ++k) a = std::fmax(a, std::fabs(y[k] - y[k - 1]));
    return a;
  };
  const double late = amplitude(3 * n / 4, n), before = amplitude(n / 2, 3 * n / 4);
  if (!std::isfinite(late)) return std::numeric_limits<double>::infinity();
  if (late < 1e-12 && before < 1e-12) return 0.0;  // settled to rounding
  return late / before;
}

/// What the margin-against-simulation tests count.
struct MarginChecks {
  int designs = 0, gain_checked = 0, delay_checked = 0;
};

/// The margins of one request against its closed loop: a stable loop's
/// gain margin x0.97 settles and x1.03 diverges, and likewise its delay
/// margin (where each is finite). Unstable loops are not counted.
void check_margins_by_simulation(const CheckRequest& q, MarginChecks& n) {
  const auto r = adrc::tools::check_loop(q);
  const auto& m = r.margins;
  if (!m.stable) return;
  ++n.designs;
  const std::string what = adrc::tools::check_json(q, r).dump();
  if (std::isfinite(m.gain_margin) && m.gain_margin < 1e3) {
    EXPECT_LT(growth(q, 0.97 * m.gain_margin, 0.0, m.gain_margin_rad_s), 1.0) << what;
    EXPECT_GT(growth(q, 1.03 * m.gain_margin, 0.0, m.gain_margin_rad_s), 1.0) << what;
    ++n.gain_checked;
  }
  if (std::isfinite(m.delay_margin_s)) {
    EXPECT_LT(growth(q, 1.0, 0.97 * m.delay_margin_s, m.crossover_rad_s), 1.0) << what;
    EXPECT_GT(growth(q, 1.0, 1.03 * m.delay_margin_s, m.crossover_rad_s), 1.0) << what;
    ++n.delay_checked;
  }
}

TEST(AdrcCheck, MarginsAgreeWithClosedLoopSimulation) {
  std::mt19937_64 rng(4);
  MarginChecks n;
  for (int i = 0; i < 60 && n.designs < 24; ++i) {
    CheckRequest q;
    const int order = std::uniform_int_distribution<int>(1, 2)(rng);
    const double tp = log_uniform(rng, 0.1, 10.0);  // plant time constant
    const double kp = log_uniform(rng, 0.3, 3.0) * (std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? -1.0 : 1.0);
    q.plant = {order, kp, tp, order == 2 ? log_uniform(rng, 0.5, 2.0) : 1.0};
    const double b0 = kp / std::pow(tp, order) * log_uniform(rng, 0.7, 1.4);
    q.design = {order, adrc::Seconds{tp * order * log_uniform(rng, 0.5, 4.0)},
                adrc::ObserverFactor{log_uniform(rng, 3.0, 20.0)}, adrc::InputGain{b0}};
    const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
    q.controller = kind == 0 ? ControllerKind::kAdrc : kind == 1 ? ControllerKind::kPidf : ControllerKind::kPidfExact;
    q.latency = std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? 1 : 0;
    const adrc::Latency lat = q.latency == 1 ? adrc::Latency::kOneSample : adrc::Latency::kNone;
    q.sample_period_s =
        adrc::max_sample_period_s(q.design, adrc::tools::family_of(q.controller), lat) * log_uniform(rng, 0.02, 1.0);
    q.delay_s = std::uniform_int_distribution<int>(0, 1)(rng) == 0 ? 0.0 : q.design.settling_time_s * log_uniform(rng, 1e-3, 2e-2);
    check_margins_by_simulation(q, n);
  }
  EXPECT_GE(n.designs, 20);
  EXPECT_GE(n.gain_checked, 20);
  EXPECT_GE(n.delay_checked, 20);
}

// The delay-aware ADRC (--delay-compensation): its margins against the
// closed loop of the runtime DelayAwareAdrc on plants with dead times of
// 0.2 to 2 time constants, d the whole samples of the dead time plus the
// latency, or one sample off.
TEST(AdrcCheck, DelayAwareMarginsAgreeWithClosedLoopSimulation) {
  std::mt19937_64 rng(32);
  MarginChecks n;
  for (int i = 0; i < 60 && n.designs < 16; ++i) {
    CheckRequest q;
    const int order = std::uniform_int_distribution<int>(1, 2)(rng);
    const double tp = log_uniform(rng, 0.1, 10.0);
    const double kp = log_uniform(rng, 0.3, 3.0) * (std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? -1.0 : 1.0);
    q.plant = {order, kp, tp, order == 2 ? log_uniform(rng, 0.5, 2.0) : 1.0};
    q.delay_s = tp * log_uniform(rng, 0.2, 2.0);
    const double b0 = kp / std::pow(tp, order) * log_uniform(rng, 0.7, 1.4);
    q.design = {order, adrc::Seconds{q.delay_s * (order == 1 ? 6.0 : 15.0) * log_uniform(rng, 1.0, 3.0)},
                adrc::ObserverFactor{log_uniform(rng, 2.0, 10.0)}, adrc::InputGain{b0}};
    q.controller = ControllerKind::kAdrc;
    q.latency = std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? 1 : 0;
    q.sample_period_s = q.delay_s / log_uniform(rng, 3.0, 40.0);
    q.delay_compensation = adrc::delay_samples_for(adrc::Seconds{q.delay_s}, adrc::Seconds{q.sample_period_s}, q.latency) +
                           std::uniform_int_distribution<int>(-1, 1)(rng);
    check_margins_by_simulation(q, n);
  }
  EXPECT_GE(n.designs, 14);
  EXPECT_GE(n.gain_checked, 12);
  EXPECT_GE(n.delay_checked, 12);
}

// The margins of the paper's designs at periods beyond the bound (docs/theory.md,
// section 5), as adrc check reports them.
TEST(AdrcCheck, ReportsMarginsBeyondTheBound) {
  CheckRequest q;
  q.design = {2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  q.plant = {2, 1.0, 1.0, 1.0};
  q.sample_period_s = 0.5;
  const auto r = adrc::tools::check_loop(q);
  EXPECT_TRUE(r.margins.stable);
  EXPECT_NEAR(r.margins.gain_margin, 1.11, 0.01);
  EXPECT_NEAR(r.margins.ms, 9.9, 0.1);
  EXPECT_FALSE(r.warnings.empty());
  q.sample_period_s = 0.53;
  EXPECT_FALSE(adrc::tools::check_loop(q).margins.stable);  // diverges (y = -7.3e5 at 300 s)
  CheckRequest o1;
  o1.design = {1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  o1.plant = {1, 1.0, 1.0, 1.0};
  o1.sample_period_s = 0.25;
  const auto r1 = adrc::tools::check_loop(o1);
  EXPECT_NEAR(r1.margins.gain_margin, 1.34, 0.01);
  EXPECT_NEAR(r1.margins.phase_margin_deg, 30.0, 0.5);
  EXPECT_NEAR(r1.margins.ms, 3.9, 0.1);
  o1.sample_period_s = 0.1;
  o1.latency = 1;
  EXPECT_FALSE(adrc::tools::check_loop(o1).margins.stable);
  o1.sample_period_s = 0.001;
  o1.latency = 0;
  EXPECT_NEAR(adrc::tools::check_loop(o1).margins.delay_margin_s, 0.054, 0.001);
  EXPECT_TRUE(adrc::tools::check_loop(o1).warnings.empty());
}

}  // namespace
