// The sample-period bound with margins (docs/theory.md, section 5): the
// linear models the margins are computed on are the runtime controllers as
// shipped (tick by tick), and over random designs the bound of
// adrc::validate(design, h, family, latency) keeps a gain margin >= 2 (and a
// lower one <= 1/2) and a phase margin >= 30 deg on the model plant for every
// h up to it, and loses them just past it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/margins.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Family;
using adrc::Latency;

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

AdrcDesign random_design(std::mt19937_64& rng, int order, double g_lo, double g_hi) {
  const double sign = std::uniform_int_distribution<int>(0, 1)(rng) == 0 ? 1.0 : -1.0;
  return {order, adrc::Seconds{log_uniform(rng, 1e-2, 1e2)}, adrc::ObserverFactor{log_uniform(rng, g_lo, g_hi)},
          adrc::InputGain{sign * log_uniform(rng, 0.1, 10.0)}};
}

double wc_of(const AdrcDesign& d) { return (d.order == 1 ? 4.0 : 6.0) / d.settling_time_s; }

adrc_sim::StateSpace model_of(Family family, const AdrcDesign& d, double h) {
  return family == Family::kPidf ? adrc_sim::pidf_discrete(d, h) : adrc_sim::adrc_discrete(d, h);
}

/// The largest |u| difference between a runtime controller and a linear model, per largest |u|.
template <class Ctrl>
double model_gap(Ctrl& ctrl, const adrc_sim::StateSpace& model, std::mt19937_64& rng) {
  adrc_sim::LinearController lin(model);
  std::normal_distribution<double> n(0.0, 1.0);
  double gap = 0.0, scale = 0.0;
  double r = 0.0;
  for (int k = 0; k < 400; ++k) {
    if (k % 50 == 0) r = n(rng);
    const double y = n(rng);
    const double a = ctrl.step(r, y);
    const double b = lin.step(r, y);
    gap = std::fmax(gap, std::fabs(a - b));
    scale = std::fmax(scale, std::fabs(b));
  }
  return gap / scale;
}

template <int N>
void check_models(std::mt19937_64& rng) {
  for (int i = 0; i < 6; ++i) {
    const AdrcDesign d = random_design(rng, N, 1.0, 30.0);
    const double h = adrc::max_sample_period_s(d, Family::kPidf) * log_uniform(rng, 1e-3, 1.0);
    adrc::Adrc<double, N> a;
    adrc::PidfExact<double, N> e;
    adrc::Pidf<double, N> p;
    ASSERT_EQ(a.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
    ASSERT_EQ(e.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
    ASSERT_EQ(p.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
    EXPECT_LT(model_gap(a, adrc_sim::adrc_discrete(d, h), rng), 1e-9) << "Adrc order " << N << " h " << h;
    EXPECT_LT(model_gap(e, adrc_sim::adrc_discrete(d, h), rng), 1e-9) << "PidfExact order " << N << " h " << h;
    EXPECT_LT(model_gap(p, adrc_sim::pidf_discrete(d, h), rng), 1e-9) << "Pidf order " << N << " h " << h;
  }
}

TEST(SamplePeriodMargins, LinearModelsAreTheRuntimeControllers) {
  std::mt19937_64 rng(20);
  check_models<1>(rng);
  check_models<2>(rng);
}

struct Verdict {
  bool ok;
  adrc_sim::LoopMargins m;
};

Verdict margins_on_model_plant(Family family, const AdrcDesign& d, double h, Latency latency) {
  const double delay = latency == Latency::kOneSample ? h : 0.0;
  const auto m = adrc_sim::loop_margins(model_of(family, d, h), adrc_sim::integrator_chain(d.order, d.b0), delay,
                                        wc_of(d), false);
  return {m.stable && m.gain_margin >= 2.0 && m.gain_margin_low <= 0.5 && m.phase_margin_deg >= 30.0, m};
}

TEST(SamplePeriodMargins, BoundKeepsTheMarginsAndLosesThemPastIt) {
  std::mt19937_64 rng(2020);
  int past_checked = 0;
  for (Family family : {Family::kAdrc, Family::kPidf}) {
    for (int order : {1, 2}) {
      for (Latency latency : {Latency::kNone, Latency::kOneSample}) {
        for (int i = 0; i < 6; ++i) {
          const AdrcDesign d = random_design(rng, order, 0.05, 300.0);
          const double h_max = adrc::max_sample_period_s(d, family, latency);
          const std::string what = std::string(family == Family::kPidf ? "pidf" : "adrc") + " order " +
                                   std::to_string(order) + (latency == Latency::kOneSample ? " latency 1" : "") +
                                   " g " + std::to_string(d.observer_factor) + " Tset " +
                                   std::to_string(d.settling_time_s) + " b0 " + std::to_string(d.b0);
          ASSERT_EQ(adrc::validate(d, adrc::Seconds{h_max}, family, latency), adrc::Status::kOk) << what;
          ASSERT_EQ(adrc::validate(d, adrc::Seconds{h_max * (1.0 + 1e-12)}, family, latency),
                    adrc::Status::kSamplePeriodTooLarge)
              << what;
          for (double f : {0.05, 0.3, 0.6, 0.85, 1.0}) {
            const Verdict v = margins_on_model_plant(family, d, f * h_max, latency);
            EXPECT_TRUE(v.ok) << what << " at " << f << " of the bound: GM " << v.m.gain_margin << ", GM low "
                              << v.m.gain_margin_low << ", PM " << v.m.phase_margin_deg;
          }
          // Past the bound the margins fail, unless the observer's wo h <= 10 or
          // the pole-placement cap is what binds there.
          const double wo = d.observer_factor * wc_of(d);
          const double cap = order == 1 ? adrc::kMaxWcH_Order1 : adrc::kMaxWcH_Order2;
          if (1.1 * h_max * wo < adrc::kMaxWoH && h_max * wc_of(d) < cap * (1.0 - 1e-9)) {
            EXPECT_FALSE(margins_on_model_plant(family, d, 1.1 * h_max, latency).ok) << what << " at 1.1 x the bound";
            ++past_checked;
          }
        }
      }
    }
  }
  EXPECT_GE(past_checked, 30);  // most bounds are the margins', not the observer's
}

// Periods whose loops are unstable or keep too little margin (order 2 at h = 0.5:
// gain margin 1.11; order 1 at h = 0.25: gain margin 1.34, phase margin 30) are refused.
TEST(SamplePeriodMargins, RejectsPeriodsWithoutMargins) {
  const AdrcDesign o2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  EXPECT_EQ(adrc::validate(o2, adrc::Seconds{0.5}), adrc::Status::kSamplePeriodTooLarge);  // gain margin 1.11
  EXPECT_EQ(adrc::validate(o2, adrc::Seconds{0.2}), adrc::Status::kOk);
  const AdrcDesign o1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  EXPECT_EQ(adrc::validate(o1, adrc::Seconds{0.25}), adrc::Status::kSamplePeriodTooLarge);  // gain margin 1.34, PM 30
  EXPECT_EQ(adrc::validate(o1, adrc::Seconds{0.1}, Latency::kOneSample),
            adrc::Status::kSamplePeriodTooLarge);  // diverges
  EXPECT_EQ(adrc::validate(o1, adrc::Seconds{0.09}, Family::kPidf),
            adrc::Status::kSamplePeriodTooLarge);  // Pidf diverges
  static_assert(adrc::validate(AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                               adrc::Seconds{0.01}, Latency::kOneSample) == adrc::Status::kOk);
  static_assert(adrc::max_wc_h(1, 10.0) > 0.2 && adrc::max_wc_h(1, 10.0) < 0.26);
}

}  // namespace
