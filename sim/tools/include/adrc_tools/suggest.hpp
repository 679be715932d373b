// adrc_tools/suggest.hpp: the design `adrc identify` suggests for a process
// model with dead time: the ADRC (order, Tset, g, b0, h) whose loop on the
// model settles fastest (2 % band) subject to a robustness target, with the
// settling time it has there. Host-only.
//
// Tset is the design parameter of bandwidth tuning (wc = 4 / Tset or
// 6 / Tset: the settling time of the nominal loop on the integrator model);
// on a plant with dead time the loop settles later than Tset, so the search
// measures the settling time on the model (the figure it reports) instead of
// assuming Tset.
//
// The search: for each order the model supports (1; 2 for SOPDT), each g in
// {1, 1.5, 2, 3, 5, 10} and each b0 = beta b0_model, beta from 0.5 to 16 in
// steps of sqrt(2) (b0_model = K / T1, K for IPDT; order 2: K / (T1 T2)),
// bisection in log Tset for the fastest Tset whose loop on the model
// (sampled at h, dead time included) meets every target: Ms <= ms_max, gain
// margin >= 2 (the lower one <= 0.5), phase margin >= 30 deg, command peak on
// a unit step <= u_peak_max times the steady command (IPDT: times 1 / |K
// Tset|); then, over 16 steps of 6 % from there, the Tset of the shortest
// settling time. The candidates, fastest first (within 3 %, the one whose
// Tset is closest to its settling time), are then checked in full (the
// eigenvalues of the loop, the exact margins) on the model and on every
// corner of the confidence region given; the first that passes is the
// suggestion.
#pragma once

#include <string>
#include <vector>

#include "adrc_tools/loop_check.hpp"
#include "adrc_tools/process_model.hpp"

namespace adrc::tools {

struct DesignTargets {
  double ms_max = 1.6;
  double gain_margin_min = 2.0;
  double phase_margin_min_deg = 30.0;
  double u_peak_max = 5.0;        ///< command peak / steady command on a unit step
};

struct Suggestion {
  bool found = false;
  std::string reason;               ///< why none was found
  CheckRequest request;             ///< the design, h, the model as plant, its dead time
  LoopFigures on_model;             ///< figures of the loop on the model
  int corners_checked = 0;          ///< confidence-region corners the design is stable on
  int candidates_tried = 0;
};

/// The search described above; `corners` may be empty. h_data the sample
/// period of the test: the suggestion's h is the largest of h_data / 2^k
/// within half the bound of adrc::validate.
[[nodiscard]] Suggestion suggest_design(const ProcessModel& model, double h_data,
                                        const std::vector<ProcessModel>& corners, const DesignTargets& targets = {});

/// The discrete ADRC [r, y] -> u of a request.
[[nodiscard]] adrc_sim::StateSpace controller_of(const CheckRequest& request);

/// A run long enough for a loop of settling time about `settling_time_s` on the model.
[[nodiscard]] double run_duration_s(const ProcessModel& model, double settling_time_s);

}  // namespace adrc::tools
