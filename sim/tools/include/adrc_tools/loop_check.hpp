// adrc_tools/loop_check.hpp: what `adrc check` reports: the margins of a
// design at sample period h on a plant model with dead time and computation
// latency (adrc_sim::loop_margins on the discrete controller as shipped and
// the exact ZOH of the plant), with warnings. Host-only.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/tuning.hpp"
#include "adrc_sim/margins.hpp"
#include "adrc_tools/closed_loop_run.hpp"

namespace adrc::tools {

struct CheckRequest {
  AdrcDesign design;
  double sample_period_s = 1e-3;
  PlantSpec plant;
  double delay_s = 0.0;  ///< dead time of the plant, s
  int latency = 0;       ///< samples of computation delay, 0 or 1
  ControllerKind controller = ControllerKind::kAdrc;  ///< kAdrc, kPidf or kPidfExact
  int delay_compensation = 0;  ///< kAdrc only: the delay-aware observer's d, samples (0: the plain ADRC)
};

struct CheckResult {
  adrc_sim::LoopMargins margins;
  double max_sample_period_s = 0.0;  ///< adrc::max_sample_period_s for the family and latency
  std::vector<std::string> warnings;
};

/// The family of adrc::validate for a controller kind.
[[nodiscard]] Family family_of(ControllerKind kind);

/// The discrete controller [r, y] -> u of the kind (no limit active); for
/// kAdrc with delay compensation d (samples) the delay-aware ADRC.
[[nodiscard]] adrc_sim::StateSpace discrete_controller(ControllerKind kind, const AdrcDesign& design,
                                                       double sample_period_s, int delay_compensation = 0);

/// Throws UsageError for an invalid design, h, delay or latency, and for
/// wo h > kMaxWoH (beyond it the observer is not the design's). An h beyond
/// the margin bound is a warning, not an error.
[[nodiscard]] CheckResult check_loop(const CheckRequest& request);

/// One JSON object: the request, gain_margin (null when infinite),
/// gain_margin_low (null when none), phase_margin_deg, crossover_rad_s,
/// delay_margin_s (null when infinite), ms, mt, noise_gain, stable, max_h,
/// warnings.
[[nodiscard]] nlohmann::ordered_json check_json(const CheckRequest& request, const CheckResult& result);
[[nodiscard]] std::string check_text(const CheckRequest& request, const CheckResult& result);

}  // namespace adrc::tools
