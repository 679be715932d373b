// The design assistant's measurements (docs/tuning.md, "What the assistant
// guarantees"): adrc_tools/assistant_eval.hpp holds every definition; the
// tests in tests/tools/design_assistant_test.cpp run reduced versions.
//   design_assistant corpus DIR     writes the step-test corpus with its true plants (tests/tools/step_tests)
//   design_assistant compare N      N random FOPDT / SOPDT / IPDT plants (seed 1): the suggestion against SIMC
//   design_assistant deadtime       derives the dead-time rule's table, then checks it on the full grid
//   design_assistant delay-aware    the delay-aware ADRC against the plain one at equal Ms, per L / T band
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "adrc_sim/plants.hpp"
#include "adrc_tools/assistant_eval.hpp"
#include "adrc_tools/identify.hpp"
#include "adrc_tools/loop_check.hpp"

namespace {

using namespace adrc::tools;

/// The corpus: each file made for one behaviour, with its true plant.
struct CorpusCase {
  const char* name;
  const char* expect;  ///< "usable" or the refusal's key phrase
  StepTestSpec spec;
  const char* model;   ///< --model for the expectation ("auto" or a kind)
};

std::vector<CorpusCase> corpus() {
  std::vector<CorpusCase> out;
  auto spec = [](ModelKind kind, double k, double t1, double t2, double l, double h, double after) {
    StepTestSpec s;
    s.plant = {kind, k, t1, t2, l};
    s.sample_period_s = h;
    s.t_step_s = 0.5;
    s.after_step_s = after;
    s.noise_sigma = 0.003 * std::fabs(k * s.du);
    return s;
  };
  out.push_back({"sopdt_two_lags", "usable", spec(ModelKind::kSopdt, 1.0, 2.0, 0.5, 0.3, 0.02, 25.0), "auto"});
  out.push_back({"fopdt_bench", "usable", spec(ModelKind::kFopdt, 2.0, 0.8, 0.0, 0.12, 0.01, 5.0), "auto"});
  out.push_back({"fopdt_delay_dominant", "usable", spec(ModelKind::kFopdt, -1.5, 1.0, 0.0, 2.0, 0.02, 12.0), "auto"});
  {
    StepTestSpec s = spec(ModelKind::kIpdt, 0.5, 0.0, 0.0, 0.5, 0.01, 6.0);
    s.noise_sigma = 0.003 * 0.5 * 0.5 * 5.5;
    out.push_back({"ipdt_integrating", "usable", s, "auto"});
    out.push_back({"ipdt_as_fopdt", "shorter than", s, "fopdt"});
  }
  {
    StepTestSpec s = spec(ModelKind::kFopdt, 1.5, 1.0, 0.0, 0.2, 0.01, 8.0);
    s.drift_per_s = 0.05;
    out.push_back({"fopdt_drift", "usable", s, "auto"});
  }
  {
    StepTestSpec s = spec(ModelKind::kSopdt, 1.0, 1.0, 0.3, 0.2, 0.01, 8.0);
    s.bump_end_s = 4.0;
    out.push_back({"sopdt_bump", "usable", s, "auto"});
  }
  out.push_back({"short_record", "shorter than", spec(ModelKind::kFopdt, 1.0, 5.0, 0.0, 0.2, 0.02, 1.5), "auto"});
  out.push_back({"not_settled", "has not settled", spec(ModelKind::kFopdt, 1.0, 2.0, 0.0, 0.2, 0.02, 4.6), "fopdt"});
  {
    // y unrelated to u: noise only.
    StepTestSpec s = spec(ModelKind::kFopdt, 1e-9, 1.0, 0.0, 0.1, 0.02, 10.0);
    s.noise_sigma = 0.05;
    out.push_back({"unrelated", "explains", s, "auto"});
  }
  {
    // A strong baseline drift and a response lost in the noise: the fit
    // explains y (by the drift), the input gain is unknown.
    StepTestSpec s = spec(ModelKind::kFopdt, 0.004, 1.0, 0.0, 0.1, 0.02, 10.0);
    s.drift_per_s = 0.2;
    s.noise_sigma = 0.05;
    out.push_back({"gain_unknown", "contains 0", s, "fopdt"});
  }
  return out;
}

int write_corpus(const std::string& dir) {
  std::FILE* manifest = std::fopen((dir + "/plants.csv").c_str(), "w");
  if (manifest == nullptr) return 1;
  std::fprintf(manifest, "file,model_option,expect,kind,K,T1,T2,L,h,after_step_s,noise_sigma,drift_per_s,bump_end_s\n");
  for (const CorpusCase& c : corpus()) {
    const StepTestSpec& s = c.spec;
    write_step_test(synthesize(s), dir + "/" + c.name + ".csv");
    std::fprintf(manifest, "%s.csv,%s,%s,%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", c.name, c.model,
                 c.expect, name_of(s.plant.kind), s.plant.gain, s.plant.t1_s, s.plant.t2_s, s.plant.delay_s,
                 s.sample_period_s, s.after_step_s, s.noise_sigma, s.drift_per_s, s.bump_end_s);
  }
  std::fclose(manifest);
  return 0;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5))];
}

int compare(int count) {
  std::printf("kind,K,T1,T2,L,L_over_T,usable,stable,ms,ts_adrc,ts_predicted,ts_simc,ratio,load_iae_ratio,"
              "u_peak_adrc,u_peak_simc,ts_simc_dom,ratio_dom,u_peak_simc_dom\n");
  std::vector<double> ratios[3], ratios_dom[3], peaks_adrc[3], peaks_simc[3], peaks_dom[3], simc_slowdown[3],
      peaks_simc_where_slow[3], ms_all;
  int usable = 0, stable = 0, ms_ok = 0, within[3] = {0, 0, 0}, within_dom[3] = {0, 0, 0}, n_kind[3] = {0, 0, 0};
  double worst_prediction = 0.0;
  for (int i = 0; i < count; ++i) {
    const StepTestSpec s = random_step_test(1, i);
    const Identified id = identify(synthesize(s));
    const TrueComparison c = compare_on_true_plant(id, s.plant);
    const ProcessModel& p = s.plant;
    const int k = static_cast<int>(p.kind);
    ++n_kind[k];
    const double lt = p.kind == ModelKind::kIpdt ? p.delay_s : p.delay_s / p.t1_s;
    std::printf("%s,%.4g,%.4g,%.4g,%.4g,%.3g,%d,%d,%.4g,%.4g,%.4g,%.4g,%.3g,%.3g,%.3g,%.3g,%.4g,%.3g,%.3g\n",
                name_of(p.kind), p.gain, p.t1_s, p.t2_s, p.delay_s, lt, c.usable, c.stable, c.ms, c.settling_time_s,
                c.predicted_settling_time_s, c.simc_settling_time_s, c.settling_ratio(), c.load_iae / c.simc_load_iae,
                c.u_peak_ratio, c.simc_u_peak_ratio, c.simc_dom_settling_time_s, c.settling_ratio_dom(),
                c.simc_dom_u_peak_ratio);
    if (!c.usable) continue;
    ++usable;
    stable += c.stable ? 1 : 0;
    ms_ok += c.ms <= 2.0 ? 1 : 0;
    ms_all.push_back(c.ms);
    ratios[k].push_back(c.settling_ratio());
    within[k] += c.settling_ratio() <= 1.5 ? 1 : 0;
    ratios_dom[k].push_back(c.settling_ratio_dom());
    within_dom[k] += c.settling_ratio_dom() <= 1.5 ? 1 : 0;
    peaks_adrc[k].push_back(c.u_peak_ratio);
    peaks_simc[k].push_back(c.simc_u_peak_ratio);
    peaks_dom[k].push_back(c.simc_dom_u_peak_ratio);
    simc_slowdown[k].push_back(c.simc_dom_settling_time_s / c.simc_settling_time_s);
    if (c.settling_ratio() > 1.5) peaks_simc_where_slow[k].push_back(c.simc_u_peak_ratio);
    worst_prediction = std::max(worst_prediction, std::fabs(c.settling_time_s / c.predicted_settling_time_s - 1.0));
  }
  std::printf("\n| plants | usable | stable on the true plant | Ms <= 2 | largest Ms | settling time against identify's (worst) |\n| --- | --- | --- | --- | --- | --- |\n");
  std::printf("| %d | %d | %d | %d | %.3g | %.3g %% |\n", count, usable, stable, ms_ok, quantile(ms_all, 1.0),
              100.0 * worst_prediction);
  std::printf("\n| model | plants | settling ratio to SIMC at equal Ms: median | 90 %% | worst | ratio <= 1.5 |\n| --- | --- | --- | --- | --- | --- |\n");
  for (int k = 0; k < 3; ++k) {
    std::printf("| %s | %d | %.3g | %.3g | %.3g | %d |\n", name_of(static_cast<ModelKind>(k)), n_kind[k],
                quantile(ratios[k], 0.5), quantile(ratios[k], 0.9), quantile(ratios[k], 1.0), within[k]);
  }
  std::printf("\n| model | command peak / steady: ADRC median (max) | SIMC median (max) | SIMC where the ratio > 1.5: smallest "
              "| SIMC, derivative on y: median (max) | its settling over SIMC's: median (max) "
              "| settling ratio to it: median | worst | ratio <= 1.5 |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (int k = 0; k < 3; ++k) {
    char smallest_where_slow[16] = "-";  // no plant with a ratio above 1.5
    if (!peaks_simc_where_slow[k].empty()) {
      std::snprintf(smallest_where_slow, sizeof smallest_where_slow, "%.3g", quantile(peaks_simc_where_slow[k], 0.0));
    }
    std::printf("| %s | %.3g (%.3g) | %.3g (%.3g) | %s | %.3g (%.3g) | %.3g (%.3g) | %.3g | %.3g | %d |\n",
                name_of(static_cast<ModelKind>(k)), quantile(peaks_adrc[k], 0.5), quantile(peaks_adrc[k], 1.0),
                quantile(peaks_simc[k], 0.5), quantile(peaks_simc[k], 1.0), smallest_where_slow,
                quantile(peaks_dom[k], 0.5), quantile(peaks_dom[k], 1.0), quantile(simc_slowdown[k], 0.5),
                quantile(simc_slowdown[k], 1.0), quantile(ratios_dom[k], 0.5), quantile(ratios_dom[k], 1.0),
                within_dom[k]);
  }
  return 0;
}

int deadtime(bool argc_rule_only, bool aware_only = false) {
  const char* family_names[2] = {"Adrc, PidfExact", "Pidf"};
  const ControllerKind kinds[2] = {ControllerKind::kAdrc, ControllerKind::kPidf};
  std::printf("Derived Tset / (L + h) (safety 1.1), then the table's value:\n");
  for (int f = 0; f < 2 && !aware_only; ++f) {
    for (int order = 1; order <= 2; ++order) {
      std::printf("%s order %d:", family_names[f], order);
      for (int c = 0; c < kDeadTimeRuleColumns; ++c) {
        std::printf(" g=%g %.3g (%.2g)", kDeadTimeRuleG[c], derive_dead_time_ratio(kinds[f], order, kDeadTimeRuleG[c]),
                    kDeadTimeRatio[f][order - 1][c]);
      }
      std::printf("\n");
    }
  }
  std::printf("Delay-aware ADRC (d = L / h):\n");
  for (int order = 1; order <= 2; ++order) {
    std::printf("DelayAwareAdrc order %d:", order);
    for (int c = 0; c < kDeadTimeRuleColumns; ++c) {
      std::printf(" g=%g %.5g (%.2g)", kDeadTimeRuleG[c],
                  derive_dead_time_ratio(ControllerKind::kAdrc, order, kDeadTimeRuleG[c], 1.1, true),
                  kDeadTimeRatioCompensated[order - 1][c]);
    }
    std::printf("\n");
  }
  if (argc_rule_only) return 0;
  const DeadTimeGrid grid = check_dead_time_grid({1e-3, 0.02, 0.1, 1.0, 10.0}, {1, 1.5, 2, 2.5, 3, 4, 5, 7, 10, 15, 20},
                                                 {1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0});
  std::printf("\n| designs checked | h beyond the bound (skipped) | failures | worst PM | worst GM |\n| --- | --- | --- | --- | --- |\n");
  std::printf("| %d | %d | %zu | %.3g deg | %.3g |\n", grid.checked, grid.beyond_sample_bound, grid.failures.size(),
              grid.worst_phase_margin_deg, grid.worst_gain_margin);
  for (const auto& f : grid.failures) std::printf("failure: %s\n", f.c_str());
  const DeadTimeGrid aware = check_dead_time_grid({1e-3, 0.02, 0.1, 1.0, 10.0}, {1, 1.5, 2, 2.5, 3, 4, 5, 7, 10, 15, 20},
                                                  {1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0}, true);
  std::printf("\nDelay-aware ADRC:\n| designs checked | h beyond the bound (skipped) | failures | worst PM | worst GM |\n"
              "| --- | --- | --- | --- | --- |\n");
  std::printf("| %d | %d | %zu | %.3g deg | %.3g |\n", aware.checked, aware.beyond_sample_bound, aware.failures.size(),
              aware.worst_phase_margin_deg, aware.worst_gain_margin);
  for (const auto& f : aware.failures) std::printf("failure: %s\n", f.c_str());
  return grid.failures.empty() && aware.failures.empty() ? 0 : 1;
}

/// The plants of the delay-aware comparison: FOPDT K / (T s + 1) and SOPDT
/// K / ((T s + 1)(0.4 T s + 1)) (orders 1 and 2 on it), K = T = 1 s, dead
/// time L = ratio T, sampled at h = L / 10.
struct SpeedCase {
  ModelKind kind;
  int order;
  double ratio;
};

ProcessModel speed_plant(const SpeedCase& c) {
  ProcessModel p;
  p.kind = c.kind;
  p.gain = 1.0;
  p.t1_s = 1.0;
  p.t2_s = c.kind == ModelKind::kSopdt ? 0.4 : 0.0;
  p.delay_s = c.ratio;
  return p;
}

int delay_aware(bool quick) {
  const std::vector<double> gs = quick ? std::vector<double>{1, 2, 5, 10} : std::vector<double>{1, 1.5, 2, 3, 5, 10};
  const std::vector<double> b0s = quick ? std::vector<double>{1, 2, 4, 8}
                                        : std::vector<double>{0.5, 0.71, 1, 1.41, 2, 2.83, 4, 5.66, 8, 11.3, 16};
  std::vector<SpeedCase> cases;
  for (double ratio : quick ? std::vector<double>{0.5, 1.0, 2.0} : std::vector<double>{0.5, 0.7, 1.0, 1.4, 2.0}) {
    cases.push_back({ModelKind::kFopdt, 1, ratio});
    cases.push_back({ModelKind::kSopdt, 1, ratio});
    cases.push_back({ModelKind::kSopdt, 2, ratio});
  }
  std::printf("| plant | order | L/T | Ms | plain: settling (g, b0 factor, Tset) | delay-aware: settling (g, b0 factor, "
              "Tset), d | faster by |\n| --- | --- | --- | --- | --- | --- | --- |\n");
  int below = 0;
  for (double ms : quick ? std::vector<double>{1.4} : std::vector<double>{1.4, 1.6}) {
    for (const SpeedCase& c : cases) {
      const ProcessModel p = speed_plant(c);
      const DelayAwareSpeed s = compare_delay_aware(p, c.order, p.delay_s / 10.0, ms, gs, b0s);
      std::printf("| %s | %d | %.2g | %.1f | %.3g s (%g, %g, %.3g) | %.3g s (%g, %g, %.3g), %d | %.0f %% |\n",
                  name_of(c.kind), c.order, c.ratio, ms, s.plain.settling_time_s, s.plain.g, s.plain.b0_factor,
                  s.plain.tset_s, s.aware.settling_time_s, s.aware.g, s.aware.b0_factor, s.aware.tset_s,
                  s.delay_samples, 100.0 * s.faster_by());
      if (!(s.faster_by() >= 0.3)) ++below;
    }
  }
  std::printf("\nplants where the delay-aware ADRC is less than 30 %% faster: %d\n", below);
  return below == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "corpus" && argc > 2) return write_corpus(argv[2]);
  if (mode == "compare") return compare(argc > 2 ? std::atoi(argv[2]) : 90);
  if (mode == "deadtime") {
    const std::string option = argc > 2 ? argv[2] : "";
    return deadtime(option == "--derive-only" || option == "--derive-delay-aware", option == "--derive-delay-aware");
  }
  if (mode == "delay-aware") return delay_aware(argc > 2 && std::string(argv[2]) == "--quick");
  std::fprintf(stderr, "usage: design_assistant corpus DIR | compare [N] | deadtime | delay-aware [--quick]\n");
  return 2;
}
