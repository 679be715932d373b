// The relay experiment of adrc/relay_tuner.hpp over random plants
// (adrc_tools/relay_experiment.hpp): FOPDT, SOPDT with distinct lags and
// IPDT, L / T from 0.05 to 2, gains of both signs, measurement noise 0.5 to
// 2 % of the step. Each experiment finishes within 10 ultimate periods or
// aborts with a cause; every tuned loop is stable on the true plant (with its
// dead time, sampled), Ms <= 2 in >= 95 %; the float and Q15 tuners give the
// design of the double one within their resolution. Prints the figures
// (docs/tuning.md, "Tuning on the target").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "adrc/relay_tuner.hpp"
#include "adrc_tools/assistant_eval.hpp"
#include "adrc_tools/relay_experiment.hpp"

namespace {

using adrc::RelayStatus;
using adrc::tools::Arithmetic;
using adrc::tools::RelayRun;
using adrc::tools::RelayRunSpec;
using adrc::tools::TunedLoop;

double measured_ultimate_period(const RelayRun& run) { return run.result.measurement.pu_s; }

// The experiment after the quiet phase, in ultimate periods.
double periods_used(const RelayRunSpec& spec, const RelayRun& run) {
  const double quiet = spec.config.quiet_ticks * spec.config.sample_period_s;
  return (run.duration_s - quiet) / measured_ultimate_period(run);
}

TEST(RelayTunerRandomPlants, FinishWithinTenPeriodsStableOnTruePlantMsAtMostTwo) {
  int done = 0, aborted = 0, within_ten = 0, stable = 0, ms_ok = 0, total = 0, wrong = 0;
  std::vector<double> ms_all, settle_ratio;
  double worst_periods = 0.0;
  const int per_noise = 60;
  for (double noise : {0.005, 0.01, 0.02}) {
    for (int i = 0; i < per_noise; ++i) {
      const RelayRunSpec spec = adrc::tools::random_relay_spec(11 + static_cast<std::uint64_t>(noise * 1000.0), i, noise);
      const RelayRun run = adrc::tools::run_relay(spec);
      ++total;
      if (run.status != RelayStatus::kDone) {
        ++aborted;
        // An abort names its cause: never "running" or a refused configuration.
        EXPECT_NE(run.status, RelayStatus::kRunning);
        EXPECT_NE(run.status, RelayStatus::kInvalidConfig);
        std::printf("aborted: %s plant %s K %.3g T1 %.3g T2 %.3g L %.3g noise %.3g\n", adrc::to_string(run.status),
                    adrc::tools::name_of(spec.plant.kind), spec.plant.gain, spec.plant.t1_s, spec.plant.t2_s,
                    spec.plant.delay_s, noise);
        continue;
      }
      ++done;
      const double periods = periods_used(spec, run);
      worst_periods = std::max(worst_periods, periods);
      if (periods <= 10.0) ++within_ten;
      // The gain's sign is found.
      EXPECT_EQ(run.result.measurement.gain_sign, spec.plant.gain > 0 ? 1 : -1);
      const TunedLoop loop = adrc::tools::tuned_loop_on(run.result.design, spec.plant);
      EXPECT_TRUE(loop.valid);
      if (loop.stable) ++stable; else ++wrong;
      if (loop.stable && loop.ms <= 2.0) ++ms_ok;
      ms_all.push_back(loop.stable ? loop.ms : 1e9);
      if (std::isfinite(loop.settling_time_s)) settle_ratio.push_back(loop.settling_time_s / run.result.design.settling_time_s);
      if (!loop.stable || loop.ms > 2.0) {
        std::printf("Ms %.3g: plant %s K %.3g T1 %.3g T2 %.3g L %.3g noise %.3g -> model %s K %.3g T %.3g L %.3g, "
                    "Tset %.3g b0 %.3g\n",
                    loop.ms, adrc::tools::name_of(spec.plant.kind), spec.plant.gain, spec.plant.t1_s,
                    spec.plant.t2_s, spec.plant.delay_s, noise, adrc::to_string(run.result.model.kind),
                    run.result.model.gain, run.result.model.time_constant_s, run.result.model.delay_s,
                    run.result.design.settling_time_s, run.result.design.b0);
      }
    }
  }
  std::sort(ms_all.begin(), ms_all.end());
  std::sort(settle_ratio.begin(), settle_ratio.end());
  if (!settle_ratio.empty()) {
    std::printf("RELAY_SETTLING settling time / Tset on the true plant: median %.3g worst %.3g (%zu settled)\n",
                settle_ratio[settle_ratio.size() / 2], settle_ratio.back(), settle_ratio.size());
  }
  auto pct = [&](double q) { return ms_all.empty() ? 0.0 : ms_all[static_cast<std::size_t>(q * static_cast<double>(ms_all.size() - 1))]; };
  std::printf("RELAY_FIGURES plants %d done %d (%.1f %%) aborted %d within 10 Pu %d (worst %.2f Pu) stable %d "
              "Ms<=2 %d (%.1f %% of done) Ms median %.3g p90 %.3g p95 %.3g max %.3g\n",
              total, done, 100.0 * done / total, aborted, within_ten, worst_periods, stable, ms_ok,
              100.0 * ms_ok / std::max(done, 1), pct(0.5), pct(0.9), pct(0.95), pct(1.0));
  // Finished within 10 Pu in >= 95 %, aborted with a cause in the rest.
  EXPECT_GE(within_ten, 0.95 * total);
  EXPECT_EQ(done + aborted, total);
  // Never a wrong design silently: every design is stable on the true plant.
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(ms_ok, 0.95 * done);
}

// The delay-aware design (RelayConfig::delay_compensation: d the whole
// samples of the fitted L, the delay-aware rule) on the random plants with
// L / T >= 0.5 (IPDT: L >= 0.5 s) at 1 % noise: every tuned loop stable on
// the true plant, Ms <= 2 in >= 95 %; prints its Ms and settling time on
// the true plant against the plain tuner's on the same experiment (the same
// plant and noise: the same fit, another design).
TEST(RelayTunerRandomPlants, DelayAwareDesignsAreStableOnLongDeadTimes) {
  int done = 0, stable = 0, ms_ok = 0, total = 0, faster = 0, compared = 0;
  std::vector<double> speedup, ms_plain, ms_aware;
  for (int i = 0; total < 24 && i < 400; ++i) {
    RelayRunSpec spec = adrc::tools::random_relay_spec(31, i, 0.01);
    const double lag = spec.plant.kind == adrc::tools::ModelKind::kIpdt ? 1.0 : spec.plant.lag_s();
    if (spec.plant.delay_s < 0.5 * lag) continue;
    // A quarter of the spec's sample rate: d of 10 to 35 samples (the
    // margins of a delay-aware loop cost the cube of its d + 2 states).
    spec.config.sample_period_s *= 4.0;
    spec.config.timeout_ticks /= 4;
    ++total;
    const RelayRun plain = adrc::tools::run_relay(spec);
    spec.config.delay_compensation = true;
    const RelayRun aware = adrc::tools::run_relay(spec);
    ASSERT_EQ(plain.status, aware.status) << "the experiment does not depend on the design rule";
    if (aware.status != RelayStatus::kDone) continue;
    ++done;
    const auto& d = aware.result.design;
    EXPECT_GT(d.delay_samples, 0);
    EXPECT_EQ(d.delay_samples, static_cast<int>(aware.result.model.delay_s / d.sample_period_s));
    EXPECT_LT(d.settling_time_s, plain.result.design.settling_time_s);
    const TunedLoop loop = adrc::tools::tuned_loop_on(d, spec.plant);
    const TunedLoop loop_plain = adrc::tools::tuned_loop_on(plain.result.design, spec.plant);
    if (loop.stable) ++stable;
    if (loop.stable && loop.ms <= 2.0) ++ms_ok;
    ms_aware.push_back(loop.stable ? loop.ms : 1e9);
    ms_plain.push_back(loop_plain.stable ? loop_plain.ms : 1e9);
    if (loop.stable && loop_plain.stable && std::isfinite(loop.settling_time_s) &&
        std::isfinite(loop_plain.settling_time_s)) {
      ++compared;
      const double gain = 1.0 - loop.settling_time_s / loop_plain.settling_time_s;
      speedup.push_back(gain);
      if (gain > 0.0) ++faster;
    }
    if (!loop.stable || loop.ms > 2.0) {
      std::printf("delay-aware Ms %.3g: plant %s K %.3g T1 %.3g T2 %.3g L %.3g -> L %.3g d %d Tset %.3g\n", loop.ms,
                  adrc::tools::name_of(spec.plant.kind), spec.plant.gain, spec.plant.t1_s, spec.plant.t2_s,
                  spec.plant.delay_s, aware.result.model.delay_s, d.delay_samples, d.settling_time_s);
    }
  }
  std::sort(speedup.begin(), speedup.end());
  std::sort(ms_plain.begin(), ms_plain.end());
  std::sort(ms_aware.begin(), ms_aware.end());
  const auto median = [](const std::vector<double>& v) { return v.empty() ? 0.0 : v[v.size() / 2]; };
  std::printf("RELAY_DELAY_AWARE plants %d (L/T >= 0.5) done %d stable %d Ms<=2 %d; Ms median %.3g max %.3g (plain "
              "tuner: median %.3g max %.3g); 2 %% settling on the true plant against the plain tuner's, where both "
              "settle in the window: shorter on %d of %d, by median %.0f %% (range %.0f .. %.0f %%)\n",
              total, done, stable, ms_ok, median(ms_aware), ms_aware.empty() ? 0.0 : ms_aware.back(), median(ms_plain),
              ms_plain.empty() ? 0.0 : ms_plain.back(), faster, compared, 100.0 * median(speedup),
              speedup.empty() ? 0.0 : 100.0 * speedup.front(), speedup.empty() ? 0.0 : 100.0 * speedup.back());
  EXPECT_GE(total, 20);
  EXPECT_EQ(stable, done) << "never a wrong design silently";
  EXPECT_GE(ms_ok, 0.95 * done);
}

// The order-2 design (SOPDT fit, equal lags) on plants with two lags.
TEST(RelayTunerRandomPlants, OrderTwoOnTwoLagPlantsIsStable) {
  int done = 0, stable = 0, ms_ok = 0, total = 0;
  double worst_ms = 0.0;
  for (int i = 0; i < 30; ++i) {
    RelayRunSpec spec = adrc::tools::random_relay_spec(23, 3 * i + 1, 0.01);  // SOPDT
    spec.config.order = 2;
    const RelayRun run = adrc::tools::run_relay(spec);
    ++total;
    if (run.status != RelayStatus::kDone) continue;
    ++done;
    const TunedLoop loop = adrc::tools::tuned_loop_on(run.result.design, spec.plant);
    EXPECT_TRUE(loop.stable) << "plant T1 " << spec.plant.t1_s << " T2 " << spec.plant.t2_s << " L "
                             << spec.plant.delay_s;
    if (loop.stable) ++stable;
    if (loop.stable && loop.ms <= 2.0) ++ms_ok;
    worst_ms = std::max(worst_ms, loop.ms);
  }
  std::printf("RELAY_ORDER2 plants %d done %d stable %d Ms<=2 %d worst Ms %.3g\n", total, done, stable, ms_ok,
              worst_ms);
  EXPECT_GE(done, 0.9 * total);
  EXPECT_GE(ms_ok, 0.95 * done);
}

// Float and Q15 against double on the same plants and noise: the same design
// within the arithmetic's resolution.
TEST(RelayTunerRandomPlants, FloatAndQ15GiveTheDoubleDesign) {
  double worst_float = 0.0, worst_q15 = 0.0;
  int compared = 0;
  for (int i = 0; i < 30; ++i) {
    RelayRunSpec spec = adrc::tools::random_relay_spec(5, i, 0.005);
    const RelayRun d = adrc::tools::run_relay(spec);
    if (d.status != RelayStatus::kDone) continue;
    spec.arithmetic = Arithmetic::kFloat;
    const RelayRun f = adrc::tools::run_relay(spec);
    spec.arithmetic = Arithmetic::kQ15;
    const RelayRun q = adrc::tools::run_relay(spec);
    ASSERT_EQ(f.status, RelayStatus::kDone);
    ASSERT_EQ(q.status, RelayStatus::kDone);
    ++compared;
    auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
    const auto& dd = d.result.design;
    const double ef = std::max(rel(f.result.design.settling_time_s, dd.settling_time_s), rel(f.result.design.b0, dd.b0));
    const double eq = std::max(rel(q.result.design.settling_time_s, dd.settling_time_s), rel(q.result.design.b0, dd.b0));
    worst_float = std::max(worst_float, ef);
    worst_q15 = std::max(worst_q15, eq);
    // Float: the same switching ticks, the sums to float's 24 bits (1e-4 after
    // the fit's square root and arc tangent near kappa = 1).
    EXPECT_LT(ef, 1e-3) << "plant " << i;
    // Q15: y and the levels rounded to 1 LSB of the full scales, which moves a
    // switch by a tick now and then: Pu by 1 / (3 Pu) ticks, a by 1 LSB.
    const double ticks = d.result.measurement.pu_s / spec.config.sample_period_s;
    const double lsb_y = (std::isfinite(spec.config.y_max) ? 2.0 * std::fabs(spec.config.y_max) : 2.0) / 32768.0;
    const double tol = 4.0 * (1.0 / ticks + lsb_y / d.result.measurement.amplitude) + 0.02;
    EXPECT_LT(eq, tol) << "plant " << i;
  }
  std::printf("RELAY_ARITH compared %d worst relative difference of Tset, b0: float %.3g Q15 %.3g\n", compared,
              worst_float, worst_q15);
  EXPECT_GE(compared, 25);
}

// The core's copy of the dead-time rule is the assistant's table.
TEST(RelayTuner, DeadTimeRuleIsTheAssistantsTable) {
  for (int order = 1; order <= 2; ++order) {
    for (int c = 0; c < adrc::kDeadTimeRuleColumns; ++c) {
      EXPECT_EQ(double(adrc::kDeadTimeRatio[order - 1][c]), adrc::tools::kDeadTimeRatio[0][order - 1][c]);
      EXPECT_EQ(double(adrc::kDeadTimeRuleG[c]), adrc::tools::kDeadTimeRuleG[c]);
      const double g = adrc::tools::kDeadTimeRuleG[c];
      EXPECT_NEAR(static_cast<double>(adrc::dead_time_ratio(order, static_cast<float>(g))),
                  adrc::tools::dead_time_rule_min_tset_s(adrc::tools::ControllerKind::kAdrc, order, g, 1.0, 0.0),
                  1e-9);
      // The delay-aware rows (float in the core: 7.9 rounds).
      EXPECT_NEAR(double(adrc::kDeadTimeRatioCompensated[order - 1][c]),
                  adrc::tools::kDeadTimeRatioCompensated[order - 1][c], 1e-6);
      EXPECT_NEAR(static_cast<double>(adrc::dead_time_ratio(order, static_cast<float>(g), true)),
                  adrc::tools::dead_time_rule_min_tset_s(adrc::tools::ControllerKind::kAdrc, order, g, 1.0, 0.0, true),
                  1e-6);
    }
    EXPECT_NEAR(static_cast<double>(adrc::dead_time_ratio(order, 4.0f)),
                adrc::tools::dead_time_rule_min_tset_s(adrc::tools::ControllerKind::kAdrc, order, 4.0, 1.0, 0.0), 1e-9);
  }
}

// The relay identifies known plants without noise: FOPDT K, T, L and IPDT K, L
// within the describing function's error (a few per cent to 20 %).
TEST(RelayTuner, IdentifiesKnownPlantsWithinTheDescribingFunctionsError) {
  RelayRunSpec spec;
  spec.plant = {adrc::tools::ModelKind::kFopdt, 2.0, 1.0, 0.0, 0.3};
  spec.config.sample_period_s = 0.005;
  spec.config.amplitude_up = 1.0;
  spec.config.amplitude_down = 0.6;
  spec.config.hysteresis = 0.01;
  spec.config.timeout_ticks = 20000;
  RelayRun run = adrc::tools::run_relay(spec);
  ASSERT_EQ(run.status, RelayStatus::kDone);
  EXPECT_EQ(run.result.model.kind, adrc::RelayModel::kFopdt);
  EXPECT_NEAR(run.result.model.gain, 2.0, 0.1);
  EXPECT_NEAR(run.result.model.time_constant_s, 1.0, 0.25);
  EXPECT_NEAR(run.result.model.delay_s, 0.3, 0.06);
  spec.plant = {adrc::tools::ModelKind::kIpdt, -0.5, 0.0, 0.0, 0.4};
  run = adrc::tools::run_relay(spec);
  ASSERT_EQ(run.status, RelayStatus::kDone);
  EXPECT_EQ(run.result.model.kind, adrc::RelayModel::kIpdt);
  EXPECT_EQ(run.result.measurement.gain_sign, -1);
  EXPECT_NEAR(run.result.model.gain, -0.5, 0.1);
  EXPECT_NEAR(run.result.model.delay_s, 0.4, 0.06);
}

}  // namespace
