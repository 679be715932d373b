// adrc_tools/process_model.hpp: the process models of `adrc identify` and of
// the design assistant's evaluations, with dead time L:
//   FOPDT  K e^(-s L) / (T1 s + 1)
//   SOPDT  K e^(-s L) / ((T1 s + 1) (T2 s + 1)), T1 >= T2 > 0 (two time constants)
//   IPDT   K e^(-s L) / s                        (integrating; K in units of y per unit of u per s)
// their exact sampled response to a held input, their state space, and
// their closed loops with a discrete two-input controller [r, y] -> u:
// margins (adrc_sim::loop_margins), a step response, the command peak and
// the load-disturbance IAE. Host-only.
#pragma once

#include <string>
#include <vector>

#include "adrc_sim/margins.hpp"
#include "adrc_sim/simulate.hpp"
#include "adrc_sim/state_space.hpp"
#include "adrc_tools/closed_loop_run.hpp"

namespace adrc::tools {

enum class ModelKind { kFopdt, kSopdt, kIpdt };

/// "fopdt", "sopdt", "ipdt".
[[nodiscard]] const char* name_of(ModelKind kind);

struct ProcessModel {
  ModelKind kind = ModelKind::kFopdt;
  double gain = 1.0;   ///< K: units of y per unit of u (IPDT: per unit of u and second)
  double t1_s = 1.0;   ///< the larger time constant (FOPDT, SOPDT)
  double t2_s = 0.0;   ///< the smaller one (SOPDT; 0 otherwise)
  double delay_s = 0.0;
  [[nodiscard]] bool self_regulating() const { return kind != ModelKind::kIpdt; }
  /// The sum of the time constants (0 for IPDT).
  [[nodiscard]] double lag_s() const { return kind == ModelKind::kFopdt ? t1_s : kind == ModelKind::kSopdt ? t1_s + t2_s : 0.0; }
};

/// The model as the plant of `adrc check` / `adrc sim` (order 2:
/// T = sqrt(T1 T2), D = (T1 + T2) / (2 T)).
[[nodiscard]] PlantSpec plant_spec_of(const ProcessModel& model);
/// Continuous state space u -> y without the dead time.
[[nodiscard]] adrc_sim::StateSpace continuous_plant(const ProcessModel& model);

/// Unit-gain response g(k) at t = k h of the model to w(k) held over
/// [kh, (k+1) h), the dead time included (whole samples and the fraction of
/// a sample, exact); zero initial state. K is not applied.
[[nodiscard]] std::vector<double> unit_response(const ProcessModel& model, const std::vector<double>& w, double h);

/// What a closed loop of a discrete controller [r, y] -> u and the model does.
struct LoopFigures {
  bool stable = false;           ///< eigenvalues of the sampled loop
  double ms = 0.0, gain_margin = 0.0, phase_margin_deg = 0.0;
  double overshoot_pct = 0.0;    ///< unit reference step
  double settling_time_s = 0.0;  ///< 2 % band; NaN if not settled within the run
  double u_peak = 0.0;           ///< max |u| on the unit reference step
  double u_steady = 0.0;         ///< |u| the step settles at: 1 / |K| (IPDT: see u_peak_ratio)
  double u_peak_ratio = 0.0;     ///< u_peak / u_reference (self-regulating: u_steady; IPDT: 1 / |K tset_s|)
  double load_iae = 0.0;         ///< IAE of y after a load step load_step_size() at the plant input (r = 0)
};

/// The load step of the comparisons: 1 / |K| (the input that moves y by one
/// unit at steady state) or, for IPDT, 1 / |K (L + h)| (by one unit within a dead time).
[[nodiscard]] double load_step_size(const ProcessModel& model, double h);

/// Step response of the loop (r = 1 from t = 0) and its load response, over
/// `duration_s`, tick semantics of closed_loop_run.hpp (the command held over
/// the tick, then the dead time). `load` false skips the load run.
struct LoopRun {
  adrc_sim::Trajectory step, load;
};
[[nodiscard]] LoopRun run_loop(const adrc_sim::StateSpace& controller, const ProcessModel& model, double duration_s,
                               bool load = true);

/// Margins (wc_rad_s: the design's bandwidth, where the scan is anchored)
/// and the time figures over `duration_s`; tset_s the design's settling
/// time (the IPDT's reference command). With `quick` the stability comes
/// from the runs (bounded, settled, the load response back within 5 %)
/// instead of the eigenvalues.
[[nodiscard]] LoopFigures loop_figures(const adrc_sim::StateSpace& controller, const ProcessModel& model,
                                       double wc_rad_s, double duration_s, double tset_s, bool quick = false);

/// A fast approximate margin scan for searches: the sampled model's
/// frequency response on a fixed grid (log-spaced from w_low to pi / h, plus
/// linear spacing for the dead time's phase), computed once; each controller
/// costs one small solve per point. Ms, the gain margins (sign changes of
/// Im L, linearly interpolated) and the phase margin (|L| = 1 crossings) agree
/// with adrc_sim::loop_margins to a few per cent; the search confirms its
/// choice with the exact figures.
class LoopScan {
 public:
  LoopScan(const ProcessModel& model, double sample_period_s, double w_low_rad_s);
  struct Margins {
    double ms = 0.0, gain_margin = 0.0, gain_margin_low = 0.0, phase_margin_deg = 0.0;
  };
  [[nodiscard]] Margins margins(const adrc_sim::StateSpace& controller) const;

 private:
  double h_;
  std::vector<double> w_;
  std::vector<adrc_sim::Complex> plant_;
};

/// Eigenvalue stability of the sampled loop.
[[nodiscard]] bool loop_stable(const adrc_sim::StateSpace& controller, const ProcessModel& model);

/// SIMC tuning (Skogestad 2003) from the model, tau_c the closed-loop time
/// constant: FOPDT PI Kc = T1 / (K (tau_c + L)), Ti = min(T1, 4 (tau_c + L));
/// SOPDT PID in series form with Td = T2 (when T2 > L/2... see simc_design),
/// else PI on T1 + T2/2 and L + T2/2 (the half rule); IPDT PI
/// Kc = 1 / (K (tau_c + L)), Ti = 4 (tau_c + L). Derivative filter Td / 10.
struct SimcDesign {
  double tau_c_s = 0.0;
  double kc = 0.0, ti_s = 0.0, td_s = 0.0;  ///< C(s) = Kc (1 + 1/(Ti s)) (Td s + 1) / (Td/10 s + 1), on e = r - y
  /// PID only: the derivative lead on the measurement alone, u = Kc (1 + 1/(Ti s)) (r - D(s) y) with
  /// D(s) = (Td s + 1) / (Td/10 s + 1). The feedback path (and so Ms and the load response) is the same
  /// as on e; the reference path is the PI, without the derivative kick on a reference step.
  bool derivative_on_measurement = false;
  [[nodiscard]] bool pid() const { return td_s > 0.0; }
};
[[nodiscard]] SimcDesign simc_design(const ProcessModel& model, double tau_c_s);
/// The SIMC controller as a discrete [r, y] -> u system (ZOH of the continuous controller).
[[nodiscard]] adrc_sim::StateSpace simc_discrete(const SimcDesign& design, double sample_period_s);
/// SIMC with tau_c chosen (bisection) for the loop's Ms on the model to equal ms_target.
[[nodiscard]] SimcDesign simc_at_ms(const ProcessModel& model, double sample_period_s, double ms_target);

}  // namespace adrc::tools
