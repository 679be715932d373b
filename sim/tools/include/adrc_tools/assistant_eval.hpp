// adrc_tools/assistant_eval.hpp: how the design assistant is measured, in
// one place for the tests (tests/tools/design_assistant_test.cpp) and the
// full sweeps (sim/experiments/design_assistant.cpp, docs/tuning.md):
// synthetic step tests from known plants, the suggestion and SIMC compared
// on the true plant, and the dead-time rule of docs/tuning.md. Host-only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "adrc_tools/identify.hpp"
#include "adrc_tools/process_model.hpp"

namespace adrc::tools {

/// A step test from a known plant: u steps from u0 to u0 + du at t_step_s
/// (back to u0 at bump_end_s when > 0), sampled every h; y = y_offset +
/// the plant's exact sampled response + drift t + Gaussian noise.
struct StepTestSpec {
  ProcessModel plant;
  double sample_period_s = 0.01;
  double t_step_s = 0.2;
  double after_step_s = 5.0;     ///< record length after the step
  double u0 = 0.3, du = 0.5, y_offset = 1.0;
  double noise_sigma = 0.0;      ///< units of y
  double drift_per_s = 0.0;      ///< baseline drift, units of y per s
  double bump_end_s = 0.0;
  std::uint64_t seed = 1;
};
[[nodiscard]] StepTest synthesize(const StepTestSpec& spec);
/// CSV t,u,y with 10 significant digits.
void write_step_test(const StepTest& test, const std::string& path);

/// A random plant of the comparison: FOPDT, SOPDT (T2 / T1 from 0.1 to 0.7)
/// or IPDT by `index % 3`, L / T1 (IPDT: L / 1 s) log-uniform in [0.05, 2],
/// K from 0.3 to 3 with either sign, T1 from 0.2 to 5 s; the test sampled at
/// (L + T1) / 100, recorded L + 8 (T1 + T2) after the step (IPDT: 6 L + 2 s),
/// noise 0.3 % of the step response.
[[nodiscard]] StepTestSpec random_step_test(std::uint64_t seed, int index);

/// The suggestion and SIMC on the true plant.
struct TrueComparison {
  bool usable = false;           ///< identify suggested a design
  bool stable = false;           ///< the suggestion on the true plant (eigenvalues)
  double ms = 0.0;               ///< the suggestion's Ms on the true plant
  double settling_time_s = 0.0;  ///< the suggestion's, true plant
  double predicted_settling_time_s = 0.0;  ///< what identify said (on its model)
  double simc_tau_c_s = 0.0;     ///< SIMC from the identified model, tau_c for the same Ms on the true plant
  double simc_ms = 0.0;
  double simc_settling_time_s = 0.0;
  double load_iae = 0.0, simc_load_iae = 0.0;
  /// Command peaks on the unit reference step over the steady command (LoopFigures::u_peak_ratio).
  double u_peak_ratio = 0.0, simc_u_peak_ratio = 0.0;
  /// The same SIMC (same tau_c, so the same feedback and Ms) with the derivative on the measurement only
  /// (SimcDesign::derivative_on_measurement; a PI is unchanged by it).
  double simc_dom_ms = 0.0, simc_dom_settling_time_s = 0.0, simc_dom_u_peak_ratio = 0.0;
  [[nodiscard]] double settling_ratio() const { return settling_time_s / simc_settling_time_s; }
  [[nodiscard]] double settling_ratio_dom() const { return settling_time_s / simc_dom_settling_time_s; }
};
[[nodiscard]] TrueComparison compare_on_true_plant(const Identified& identified, const ProcessModel& truth);

/// The dead-time rule of docs/tuning.md: Tset >= ratio x (L + h), L the
/// dead time (transport, computation latency), h the sample period, with
/// ratio from the table kDeadTimeRatio by family (0: Adrc and PidfExact,
/// 1: Pidf), order and g (a g between two columns takes the larger of the two
/// columns' ratios; g outside [1, 20] is outside the rule). Derived by derive_dead_time_ratio(), rounded up to 2 digits.
inline constexpr double kDeadTimeRuleG[] = {1, 2, 3, 5, 10, 20};
inline constexpr int kDeadTimeRuleColumns = 6;
extern const double kDeadTimeRatio[2][2][kDeadTimeRuleColumns];
/// The rule of the delay-aware ADRC (adrc::DelayAwareAdrc with d the whole
/// samples of L plus the latency): Tset >= ratio x (L + h), by order and g.
extern const double kDeadTimeRatioCompensated[2][kDeadTimeRuleColumns];
/// The rule's smallest Tset; NaN for g outside [1, 20]. `delay_compensated`:
/// the delay-aware ADRC's row (kind kAdrc only).
[[nodiscard]] double dead_time_rule_min_tset_s(ControllerKind kind, int order, double g, double delay_s,
                                               double sample_period_s, bool delay_compensated = false);
/// The smallest Tset / (L + h) at which the loop on the design's model plant
/// (b0 exact) with dead time L keeps PM >= 30 deg and GM >= 2 by the margins
/// of adrc check, at h = L / 50 and at h = L / 2, times `safety`
/// (bisection to 0.5 %); `delay_compensated`: the delay-aware ADRC with
/// d = L / h.
[[nodiscard]] double derive_dead_time_ratio(ControllerKind kind, int order, double g, double safety = 1.1,
                                            bool delay_compensated = false);

/// Every design the rule allows on a grid, checked by the margins of adrc
/// check: families Adrc, PidfExact, Pidf; orders 1, 2; the given g, dead
/// times L, Tset = multiple x the rule's smallest, h = L / 50 and L / 2
/// (skipped beyond the bound of adrc::validate); on the design's model plant
/// (the integrator chain, b0 exact) and on K / (T s + 1)^n with
/// b0 = K / T^n, T = 0.3, 1 and 3 Tset.
struct DeadTimeGrid {
  int checked = 0, beyond_sample_bound = 0;
  double worst_phase_margin_deg = 0.0, worst_gain_margin = 0.0;
  std::vector<std::string> failures;  ///< PM < 30 deg, GM < 2 or unstable
};
/// `delay_compensated`: the delay-aware ADRC's row instead (d the whole
/// samples of L), on the same plants.
[[nodiscard]] DeadTimeGrid check_dead_time_grid(const std::vector<double>& delays_s,
                                                const std::vector<double>& observer_factors,
                                                const std::vector<double>& multiples, bool delay_compensated = false);

/// The delay-aware ADRC against the plain one at equal Ms on a plant with
/// dead time: for each controller (plain: d = 0; delay-aware: d the whole
/// samples of the dead time) and each (g, b0 = factor x b0_model; b0_model
/// K / T1, order 2 K / (T1 T2)) of the grid, the fastest Tset whose loop on
/// the plant is stable with Ms <= ms_target (bisection in log Tset to 0.5 %,
/// within the sample-period bound of adrc::validate), then the shortest 2 %
/// settling time of a unit reference step over 12 steps of 8 % above that
/// Tset (Ms <= ms_target on each); each controller's best (g, b0, Tset) is
/// its shortest settling time.
struct DelayAwareBest {
  bool found = false;
  double settling_time_s = 0.0, g = 0.0, b0_factor = 0.0, tset_s = 0.0, ms = 0.0, load_iae = 0.0;
};
struct DelayAwareSpeed {
  int delay_samples = 0;
  DelayAwareBest plain, aware;
  /// 1 - t_aware / t_plain: how much faster the delay-aware loop settles.
  [[nodiscard]] double faster_by() const { return 1.0 - aware.settling_time_s / plain.settling_time_s; }
};
[[nodiscard]] DelayAwareSpeed compare_delay_aware(const ProcessModel& plant, int order, double sample_period_s,
                                                  double ms_target, const std::vector<double>& observer_factors,
                                                  const std::vector<double>& b0_factors);

}  // namespace adrc::tools
