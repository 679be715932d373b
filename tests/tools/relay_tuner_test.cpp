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
#include <complex>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "adrc/relay_tuner.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/state_space.hpp"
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
  std::vector<double> ms_all, settle_ratio, u_peak;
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
      if (loop.stable) u_peak.push_back(loop.u_peak_ratio);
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
  std::sort(u_peak.begin(), u_peak.end());
  if (!u_peak.empty()) {
    std::printf("RELAY_U_PEAK command peak / steady command on the unit step: median %.3g p95 %.3g max %.3g; "
                "<= 5 in %zu of %zu\n",
                u_peak[u_peak.size() / 2], u_peak[static_cast<std::size_t>(0.95 * static_cast<double>(u_peak.size() - 1))],
                u_peak.back(), static_cast<std::size_t>(std::upper_bound(u_peak.begin(), u_peak.end(), 5.0) - u_peak.begin()),
                u_peak.size());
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
  // adrc identify's command target (--u-peak 5) holds too.
  EXPECT_LE(u_peak.empty() ? 0.0 : u_peak.back(), 5.0);
}

// The delay-aware design (RelayConfig::delay_compensation: d the whole
// samples of the fitted L, refined to the same Ms bound as the plain one) on
// the random plants with L / T >= 0.5 (IPDT: L >= 0.5 s) at 1 % noise: every
// tuned loop stable on the true plant, Ms <= 2 in >= 95 %; the 2 % settling
// time on the true plant against the plain tuner's on the same experiment
// (the same plant and noise: the same fit, another design), both simulated
// for three times the plain loop's window, per family and L / T band, and
// at equal Ms on the true plant (the delay-aware Tset scaled to the plain
// loop's Ms): at least 25 % faster in median at the tuners' designs, 30 %
// (the target) at equal Ms, in every family and band.
// The design's Tset scaled to the fastest at which its loop on the true plant
// is stable with Ms <= ms_max (`at_rule`: the loop at the design's own Tset):
// 5 geometric bisections of the scale in [0.4, 1] when the design's loop is
// within the bound, else in [1, 2.5] (the scale to 3 %, on the side that
// keeps the bound). The delay-aware design at the plain one's Ms.
TunedLoop at_true_ms(adrc::RelayDesign<double> design, const TunedLoop& at_rule,
                     const adrc::tools::ProcessModel& truth, double ms_max, double window_s) {
  const double rule = design.settling_time_s;
  const bool within = at_rule.stable && at_rule.ms <= ms_max;
  double lo = within ? 0.4 : 1.0, hi = within ? 1.0 : 2.5;
  TunedLoop best = within ? at_rule : TunedLoop{};
  for (int i = 0; i < 5; ++i) {
    const double mid = std::sqrt(lo * hi);
    design.settling_time_s = rule * mid;
    const TunedLoop loop = adrc::tools::tuned_loop_on(design, truth, window_s);
    if (loop.stable && loop.ms <= ms_max) {
      hi = mid;
      best = loop;
    } else {
      lo = mid;
    }
  }
  if (!best.stable) {  // not within the bound below 2.5 times the rule's Tset: no gain
    best.settling_time_s = std::numeric_limits<double>::infinity();
  }
  return best;
}

TEST(RelayTunerRandomPlants, DelayAwareDesignsAreStableOnLongDeadTimes) {
  int done = 0, stable = 0, ms_ok = 0, total = 0;
  std::vector<double> ms_plain, ms_aware;
  double worst_u_peak = 0.0;
  // [family][band]: L / T in [0.5, 1) and [1, 2]; at the tuners' designs and
  // at equal Ms on the true plant.
  std::vector<double> gains[3][2], gains_equal_ms[3][2];
  for (int i = 0; total < 30 && i < 400; ++i) {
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
    EXPECT_TRUE(aware.refinement.found && plain.refinement.found);
    EXPECT_LT(d.settling_time_s, plain.result.design.settling_time_s);
    const double window = 3.0 * adrc::tools::run_duration_s(spec.plant, plain.result.design.settling_time_s);
    const TunedLoop loop = adrc::tools::tuned_loop_on(d, spec.plant, window);
    const TunedLoop loop_plain = adrc::tools::tuned_loop_on(plain.result.design, spec.plant, window);
    if (loop.stable) ++stable;
    if (loop.stable && loop.ms <= 2.0) ++ms_ok;
    ms_aware.push_back(loop.stable ? loop.ms : 1e9);
    if (loop.stable) worst_u_peak = std::max(worst_u_peak, loop.u_peak_ratio);
    ms_plain.push_back(loop_plain.stable ? loop_plain.ms : 1e9);
    const int family = static_cast<int>(spec.plant.kind);
    const int band = spec.plant.delay_s / lag < 1.0 ? 0 : 1;
    // A loop that does not settle in the window counts as no gain.
    const double gain = std::isfinite(loop.settling_time_s) && std::isfinite(loop_plain.settling_time_s)
                            ? 1.0 - loop.settling_time_s / loop_plain.settling_time_s
                            : 0.0;
    gains[family][band].push_back(gain);
    if (loop_plain.stable && std::isfinite(loop_plain.settling_time_s)) {
      const TunedLoop equal = at_true_ms(d, loop, spec.plant, loop_plain.ms, window);
      gains_equal_ms[family][band].push_back(std::isfinite(equal.settling_time_s)
                                                 ? 1.0 - equal.settling_time_s / loop_plain.settling_time_s
                                                 : 0.0);
    }
    if (!loop.stable || loop.ms > 2.0) {
      std::printf("delay-aware Ms %.3g: plant %s K %.3g T1 %.3g T2 %.3g L %.3g -> L %.3g d %d Tset %.3g\n", loop.ms,
                  adrc::tools::name_of(spec.plant.kind), spec.plant.gain, spec.plant.t1_s, spec.plant.t2_s,
                  spec.plant.delay_s, aware.result.model.delay_s, d.delay_samples, d.settling_time_s);
    }
  }
  std::sort(ms_plain.begin(), ms_plain.end());
  std::sort(ms_aware.begin(), ms_aware.end());
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  std::printf("RELAY_DELAY_AWARE plants %d (L/T >= 0.5) done %d stable %d Ms<=2 %d; Ms median %.3g max %.3g (plain "
              "tuner: median %.3g max %.3g)\n",
              total, done, stable, ms_ok, median(ms_aware), ms_aware.empty() ? 0.0 : ms_aware.back(), median(ms_plain),
              ms_plain.empty() ? 0.0 : ms_plain.back());
  for (int family = 0; family < 3; ++family) {
    for (int band = 0; band < 2; ++band) {
      const auto& g = gains[family][band];
      const auto& e = gains_equal_ms[family][band];
      if (g.empty()) continue;
      const char* name = adrc::tools::name_of(static_cast<adrc::tools::ModelKind>(family));
      std::printf("RELAY_DELAY_AWARE_FASTER %s L/T %s: %zu plants, settles faster by median %.0f %% (min %.0f, max "
                  "%.0f %%); at the plain loop's Ms on the true plant by median %.0f %% (min %.0f %%)\n",
                  name, band == 0 ? "0.5-1" : "1-2", g.size(), 100.0 * median(g),
                  100.0 * *std::min_element(g.begin(), g.end()), 100.0 * *std::max_element(g.begin(), g.end()),
                  e.empty() ? 0.0 : 100.0 * median(e), e.empty() ? 0.0 : 100.0 * *std::min_element(e.begin(), e.end()));
      EXPECT_GE(median(g), 0.25) << name << ": the tuners' designs, each refined to Ms 1.6 on its fitted model";
      EXPECT_GE(median(e), 0.3) << name << ": at equal Ms on the true plant, at least 30 % faster in median";
    }
  }
  std::printf("RELAY_DELAY_AWARE worst command peak %.3g x the steady command\n", worst_u_peak);
  EXPECT_GE(total, 24);
  EXPECT_EQ(stable, done) << "never a wrong design silently";
  EXPECT_GE(ms_ok, 0.95 * done);
  EXPECT_LE(worst_u_peak, 5.0) << "adrc identify's command target (--u-peak 5)";
}

// The order-2 design (SOPDT fit, equal lags) on plants with two lags.
TEST(RelayTunerRandomPlants, OrderTwoOnTwoLagPlantsIsStable) {
  int done = 0, stable = 0, ms_ok = 0, total = 0;
  double worst_ms = 0.0, worst_u_peak = 0.0;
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
    if (loop.stable) worst_u_peak = std::max(worst_u_peak, loop.u_peak_ratio);
    if (loop.stable) ++stable;
    if (loop.stable && loop.ms <= 2.0) ++ms_ok;
    worst_ms = std::max(worst_ms, loop.ms);
  }
  std::printf("RELAY_ORDER2 plants %d done %d stable %d Ms<=2 %d worst Ms %.3g worst command peak %.3g x the steady "
              "command\n",
              total, done, stable, ms_ok, worst_ms, worst_u_peak);
  EXPECT_GE(done, 0.9 * total);
  EXPECT_GE(ms_ok, 0.95 * done);
  EXPECT_LE(worst_u_peak, 5.0) << "adrc identify's command target (--u-peak 5)";
}

// Float and Q15 against double on the same plants and noise: the same design
// within the arithmetic's resolution.
TEST(RelayTunerRandomPlants, FloatAndQ15GiveTheDoubleDesign) {
  double worst_float = 0.0, worst_q15 = 0.0;
  int compared = 0;
  int compensated = 0;
  for (int i = 0; i < 30; ++i) {
    RelayRunSpec spec = adrc::tools::random_relay_spec(5, i, 0.005);
    // Half the plants with the delay-aware design (FOPDT and SOPDT fits at
    // g 5, the IPDT ones at the rule's g 20), at a quarter of the rate (d of
    // a few tens of samples).
    spec.config.delay_compensation = i % 3 == 1 || i % 6 == 2;
    if (spec.config.delay_compensation) {
      spec.config.sample_period_s *= 4.0;
      spec.config.timeout_ticks /= 4;
    }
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
    if (dd.delay_samples > 0) ++compensated;
    // The same g and d (d of the float and Q15 L, whose fraction of a sample
    // may round the other way at a boundary: within one sample).
    EXPECT_EQ(f.result.design.observer_factor, dd.observer_factor) << "plant " << i;
    EXPECT_EQ(q.result.design.observer_factor, dd.observer_factor) << "plant " << i;
    EXPECT_LE(std::abs(f.result.design.delay_samples - dd.delay_samples), 1) << "plant " << i;
    EXPECT_LE(std::abs(q.result.design.delay_samples - dd.delay_samples), 1) << "plant " << i;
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
  std::printf("RELAY_ARITH compared %d (%d delay-aware) worst relative difference of Tset, b0: float %.3g Q15 %.3g\n",
              compared, compensated, worst_float, worst_q15);
  EXPECT_GE(compared, 25);
  EXPECT_GE(compensated, 6);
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

// ---- refine(): its loop response against the reference models ----------

struct RandomLoop {
  adrc::AdrcDesign design;
  double h;
  int d;
};
RandomLoop random_loop(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  const int order = unit(rng) < 0.5 ? 1 : 2;
  const double g = log_uniform(1.0, 20.0);
  const double h = log_uniform(1e-6, 1e-2);
  // wc h from 1e-4 to 0.9 of the runtime's bound at this g.
  const double wc = log_uniform(1e-4, 0.9) * adrc::max_wc_h(order, g) / h;
  const double b0 = log_uniform(0.1, 100.0) * (unit(rng) < 0.5 ? -1.0 : 1.0);
  const int d = unit(rng) < 0.3 ? 0 : static_cast<int>(log_uniform(1.0, 64.0));
  return {{order, adrc::Seconds{(order == 1 ? 4.0 : 6.0) / wc}, adrc::ObserverFactor{g}, adrc::InputGain{b0}}, h, d};
}
template <typename T>
adrc::internal::DiscreteAdrcLoop<T> loop_of(const RandomLoop& l) {
  adrc::RelayDesign<T> d;
  d.order = l.design.order;
  d.settling_time_s = T(l.design.settling_time_s);
  d.observer_factor = T(l.design.observer_factor);
  d.b0 = T(l.design.b0);
  d.sample_period_s = T(l.h);
  d.delay_samples = l.d;
  return adrc::internal::relay_loop(d);
}

// The controller's feedback response that refine() evaluates is the
// discrete ADRC's own (adrc_sim::adrc_discrete, built from the observer and
// the law), plain and delay-aware, over random designs from 1e-4 to 0.9 of
// the sample-period bound, h from 1 us to 10 ms, b0 of both signs, at
// frequencies from 1e-3 wc to the Nyquist frequency: double within 1e-8,
// float within 1e-3 of |Cy|.
TEST(RelayRefine, ControllerResponseIsTheDiscreteAdrcs) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_double = 0.0, worst_float = 0.0;
  for (int i = 0; i < 200; ++i) {
    const RandomLoop l = random_loop(rng);
    const adrc_sim::StateSpace ctrl = adrc_sim::adrc_discrete(l.design, l.h, l.d);
    const double wc = (l.design.order == 1 ? 4.0 : 6.0) / l.design.settling_time_s;
    for (int k = 0; k < 8; ++k) {
      const double w = 1e-3 * wc * std::pow(3.14159265358979 / (l.h * 1e-3 * wc), unit(rng));
      const std::complex<double> ref = adrc_sim::controller_response(ctrl, w).cy;
      const auto cd = adrc::internal::adrc_feedback_response(loop_of<double>(l), w);
      const auto cf = adrc::internal::adrc_feedback_response(loop_of<float>(l), float(w));
      const double ed = std::abs(std::complex<double>(cd.re, cd.im) - ref) / std::abs(ref);
      const double ef = std::abs(std::complex<double>(double(cf.re), double(cf.im)) - ref) / std::abs(ref);
      worst_double = std::max(worst_double, ed);
      worst_float = std::max(worst_float, ef);
      EXPECT_LT(ed, 1e-8) << "draw " << i << " w " << w;
      EXPECT_LT(ef, 1e-3) << "draw " << i << " w " << w;
    }
  }
  std::printf("REFINE_CY worst relative error: double %.3g float %.3g\n", worst_double, worst_float);
}

adrc::tools::ProcessModel fitted_model(const adrc::RelayModelFit<double>& m);

// The sampled plant refine() evaluates is the exact ZOH model of the sim
// (adrc_sim::discretize_with_delay: the fractional dead time included) for
// FOPDT and IPDT, in double within 1e-9 and float within 1e-3 up to the
// Nyquist frequency; for SOPDT (the hold taken as a half-sample delay and
// its sinc) within 1 % for w h <= 0.3 and 4 % for w h <= 1. Random K of
// both signs, T / h from 0.5 to 1000, L / h from 0 to 50.
TEST(RelayRefine, PlantResponseIsTheSampledPlants) {
  std::mt19937 rng(91);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  double worst_exact = 0.0, worst_float = 0.0, worst_sopdt_03 = 0.0, worst_sopdt_1 = 0.0;
  for (int i = 0; i < 150; ++i) {
    const int kind = i % 3;
    const double h = log_uniform(1e-6, 1e-2);
    adrc::RelayModelFit<double> m;
    m.kind = kind == 0 ? adrc::RelayModel::kFopdt : kind == 1 ? adrc::RelayModel::kSopdt : adrc::RelayModel::kIpdt;
    m.gain = log_uniform(0.1, 10.0) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    m.time_constant_s = kind == 2 ? 0.0 : log_uniform(0.5, 1000.0) * h;
    m.delay_s = unit(rng) < 0.2 ? 0.0 : log_uniform(0.01, 50.0) * h;
    adrc::RelayModelFit<float> mf{m.kind, float(m.gain), float(m.time_constant_s), float(m.delay_s), 0.0f};
    const auto pd = adrc::internal::sampled_process(m, h);
    const auto pf = adrc::internal::sampled_process(mf, float(h));
    const adrc::tools::ProcessModel truth = fitted_model(m);
    const adrc_sim::DelayedPlant sampled =
        adrc_sim::discretize_with_delay(adrc::tools::continuous_plant(truth), h, truth.delay_s);
    for (int k = 0; k < 12; ++k) {
      const double wh = 1e-3 * std::pow(3.1 / 1e-3, unit(rng));
      const double w = wh / h;
      const std::complex<double> ref = adrc_sim::response(sampled, w);
      const auto d = adrc::internal::process_response(pd, w, adrc::internal::unit_circle_point(w, h));
      const auto f = adrc::internal::process_response(pf, float(w), adrc::internal::unit_circle_point(float(w), float(h)));
      const double ed = std::abs(std::complex<double>(d.re, d.im) - ref) / std::abs(ref);
      const double ef = std::abs(std::complex<double>(double(f.re), double(f.im)) - ref) / std::abs(ref);
      if (kind == 1) {
        if (wh <= 0.3) worst_sopdt_03 = std::max(worst_sopdt_03, ed);
        if (wh <= 1.0) worst_sopdt_1 = std::max(worst_sopdt_1, ed);
        EXPECT_LT(ed, wh <= 0.3 ? 0.01 : wh <= 1.0 ? 0.04 : 1e9) << "draw " << i << " w h " << wh;
      } else {
        worst_exact = std::max(worst_exact, ed);
        worst_float = std::max(worst_float, ef);
        EXPECT_LT(ed, 1e-9) << "draw " << i << " w h " << wh;
        EXPECT_LT(ef, 1e-3) << "draw " << i << " w h " << wh;
      }
    }
  }
  std::printf("REFINE_PLANT FOPDT/IPDT exact: double %.3g float %.3g; SOPDT: %.3g (w h <= 0.3), %.3g (w h <= 1)\n",
              worst_exact, worst_float, worst_sopdt_03, worst_sopdt_1);
}

adrc::tools::ProcessModel fitted_model(const adrc::RelayModelFit<double>& m) {
  adrc::tools::ProcessModel p;
  p.kind = m.kind == adrc::RelayModel::kSopdt ? adrc::tools::ModelKind::kSopdt
           : m.kind == adrc::RelayModel::kIpdt ? adrc::tools::ModelKind::kIpdt
                                               : adrc::tools::ModelKind::kFopdt;
  p.gain = m.gain;
  p.t1_s = m.time_constant_s;
  p.t2_s = m.kind == adrc::RelayModel::kSopdt ? m.time_constant_s : 0.0;
  p.delay_s = m.delay_s;
  return p;
}

// The refined design keeps its promise on the fitted model, by the exact
// margins of the sampled loop (adrc_sim::loop_margins: the exact ZOH of the
// model with its dead time, and the closed loop's eigenvalues): stable, Ms within 1.5 % of 1.6, gain margin >= 1.95, phase margin
// >= 29 deg; and it is the fastest such Tset to within the search's step:
// 10 % faster, Ms on the model is above 1.55 or a margin fails. Random
// plants of the relay sweep (FOPDT, SOPDT, IPDT, both signs, L / T 0.05 to
// 2, 1 % noise), plain and delay-aware.
TEST(RelayRefine, KeepsItsPromiseOnTheFittedModel) {
  int checked = 0, fastest = 0;
  double worst_ms = 0.0, worst_gm = 1e9, worst_pm = 1e9;
  for (int i = 0; i < 36; ++i) {
    RelayRunSpec spec = adrc::tools::random_relay_spec(17, i, 0.01);
    spec.config.delay_compensation = i % 2 == 1;
    if (spec.config.delay_compensation) {
      spec.config.sample_period_s *= 4.0;  // d of a few tens of samples (the exact margins cost its cube)
      spec.config.timeout_ticks /= 4;
    }
    const RelayRun run = adrc::tools::run_relay(spec);
    if (run.status != RelayStatus::kDone) continue;
    ASSERT_TRUE(run.refinement.found) << "plant " << i;
    const adrc::tools::ProcessModel model = fitted_model(run.result.model);
    const TunedLoop on_model = adrc::tools::tuned_loop_on(run.result.design, model);
    ++checked;
    EXPECT_TRUE(on_model.valid && on_model.stable) << "plant " << i;
    EXPECT_LE(on_model.ms, 1.6 * 1.015) << "plant " << i;
    EXPECT_GE(on_model.gain_margin, 1.95) << "plant " << i;
    EXPECT_GE(on_model.phase_margin_deg, 29.0) << "plant " << i;
    worst_ms = std::max(worst_ms, on_model.ms);
    worst_gm = std::min(worst_gm, on_model.gain_margin);
    worst_pm = std::min(worst_pm, on_model.phase_margin_deg);
    adrc::RelayDesign<double> faster = run.result.design;
    faster.settling_time_s /= 1.1;
    const TunedLoop f = adrc::tools::tuned_loop_on(faster, model);
    if (!f.valid || !f.stable || f.ms > 1.55 || f.gain_margin < 2.0 || f.phase_margin_deg < 30.0) ++fastest;
  }
  std::printf("REFINE_ON_MODEL designs %d: worst Ms %.4g GM %.3g PM %.3g deg; 10 %% faster fails: %d\n", checked,
              worst_ms, worst_gm, worst_pm, fastest);
  EXPECT_GE(checked, 30);
  EXPECT_EQ(fastest, checked);
}
