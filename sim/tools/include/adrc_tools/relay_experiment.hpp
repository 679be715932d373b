// adrc_tools/relay_experiment.hpp: the relay experiment of adrc/relay_tuner.hpp
// on a simulated plant (the exact ZOH of a process model with dead time,
// Gaussian measurement noise), in double, float or Q15, and the tuned loop
// on the true plant: its margins (adrc_sim::loop_margins) and step figures.
// What `adrc sim --autotune relay` and tests/tools/relay_tuner_test.cpp run.
// Host-only: allocates, throws UsageError.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/relay_tuner.hpp"
#include "adrc_tools/closed_loop_run.hpp"
#include "adrc_tools/process_model.hpp"

namespace adrc::tools {

struct RelayRunSpec {
  ProcessModel plant;             ///< the true plant, at rest at u = config.bias, y = y_offset
  RelayConfig<double> config;     ///< the experiment and design rule (float and Q15 runs: rounded to float)
  Arithmetic arithmetic = Arithmetic::kDouble;
  double y_offset = 0.0;          ///< y at rest
  double noise_sigma = 0.0;       ///< Gaussian noise on the measured y (std::mt19937_64, seed)
  std::uint64_t seed = 1;
  double y_full_scale = 0.0, u_full_scale = 0.0;  ///< Q15 full scales (0: 2 max(|y_min|, |y_max|) and 2 |u| range)
  /// After kDone: the tuned loop, handed over by apply() to adrc::Adrc
  /// (double; float for float and Q15 runs), for this long, with the
  /// reference y0 + tuned_step.
  double tuned_duration_s = 0.0;
  double tuned_step = 0.0;
  /// > 0: after kDone, the tuner's refine(refine_ms_max) (the Ms-bounded
  /// design on the fitted model) before the hand-over; 0: the rule's design.
  double refine_ms_max = 1.6;
};

struct RelayRun {
  RelayStatus status = RelayStatus::kRunning;
  RelayResult<double> result;     ///< the tuner's result in double (float and Q15 results converted)
  double duration_s = 0.0;        ///< the experiment, quiet phase included, to kDone or the abort
  std::vector<double> y, u;       ///< measured y and the command, per tick (the tuned loop's after the experiment's)
  std::vector<double> r;          ///< the reference (NaN during the experiment)
  std::size_t handover_tick = 0;  ///< the first tick of the tuned loop (y.size() if none)
  RelayRefinement<double> refinement;  ///< refine()'s report (RelayRunSpec::refine_ms_max > 0)
};

/// Runs the tuner tick by tick on the plant until it stops (or the time-out
/// plus the quiet phase, plus one tick).
[[nodiscard]] RelayRun run_relay(const RelayRunSpec& spec);

/// The design as the core's AdrcDesign (double).
[[nodiscard]] AdrcDesign adrc_design_of(const RelayDesign<double>& design);

/// The tuned loop on the true plant: margins of the discrete ADRC on the
/// exact sampled plant with its dead time, and a unit step.
struct TunedLoop {
  bool valid = false;       ///< the design passes adrc::validate(design, h)
  bool stable = false;
  double ms = 0.0, gain_margin = 0.0, phase_margin_deg = 0.0;
  double overshoot_pct = 0.0, settling_time_s = 0.0;
  /// The command's peak on the unit step over the steady command (IPDT:
  /// over 1 / |K Tset|), LoopFigures::u_peak_ratio.
  double u_peak_ratio = 0.0;
};
/// `duration_s` > 0: the step simulated for that long (the settling time is
/// found within it); 0: 3 (Tset + L + lags), suggest.hpp's run_duration_s.
[[nodiscard]] TunedLoop tuned_loop_on(const RelayDesign<double>& design, const ProcessModel& truth,
                                      double duration_s = 0.0);

/// The experiment, the model, the design and the tuned loop as one JSON object.
[[nodiscard]] nlohmann::ordered_json relay_json(const RelayRun& run, const TunedLoop& loop);

/// A random plant of the property tests: FOPDT, SOPDT with distinct lags
/// (T2 / T1 from 0.1 to 0.7) or IPDT by `index % 3`, L / T1 (IPDT: L / 1 s)
/// log-uniform in [0.05, 2], |K| from 0.3 to 3 with either sign, T1 from 0.2
/// to 5 s; the spec samples at (L + T1 + T2) / 200 (IPDT (L + 1 s) / 200), a
/// relay of d_up = 1, d_down = 0.6 (asymmetric), noise `noise_fraction` of
/// the step |K| d_up (IPDT: of |K| d_up (L + 1 s)), hysteresis 3 sigma plus
/// 1e-3 of that step, a time-out of 60 (L + T1 + T2) (IPDT 60 (L + 1 s)).
[[nodiscard]] RelayRunSpec random_relay_spec(std::uint64_t seed, int index, double noise_fraction);

}  // namespace adrc::tools
