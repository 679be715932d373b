// adrc_tools/design_report.hpp: what `adrc tune` prints for a design: the
// ADRC gains, the PIDF equivalent, the discrete observer for a sample period,
// the Q15 coefficients for full scales, as text, as one JSON object, or as a
// constexpr C++ configuration to paste into firmware. Everything is computed
// by the core (adrc/tuning.hpp, adrc/q15_design.hpp); nothing is re-derived.
// Host-only.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "adrc/limits.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"

namespace adrc::tools {

struct TuneRequest {
  AdrcDesign design;
  std::optional<double> sample_period_s;  ///< discrete observer, Q15 and C++ need it
  std::optional<Q15Scaling> scaling;      ///< Q15 coefficients (needs sample_period_s)
  OutputLimits<double> limits;            ///< used by the Q15 designs and the C++ output
};

/// Throws UsageError when the core rejects the design, the sample period, the
/// limits or (for either controller) the Q15 scaling.
void check(const TuneRequest& request);

/// One JSON object: order, tsettle, g, b0, KP, KD, wc, wo, L, pidf{kp, ki, kd,
/// Tf, d, b} (kd 0 and d null for order 1), max_h, exact_reference (order 1);
/// with h: discrete{h, beta, L}; with scales: q15{y_scale, u_scale, adrc{...}, pidf{...}}.
[[nodiscard]] nlohmann::ordered_json tune_json(const TuneRequest& request);

/// The same as readable text, one quantity per line.
[[nodiscard]] std::string tune_text(const TuneRequest& request);

/// A constexpr configuration (adrc::AdrcDesign, sample period, PIDF gains,
/// limits, Q15 designs) with static_asserts; `command_line` is quoted in its
/// first comment.
[[nodiscard]] std::string tune_cpp(const TuneRequest& request, const std::string& command_line);

/// The two files of `adrc tune --emit c --name NAME`: NAME.h (C: one
/// function per set, NAME_adrc1f_set(out) ...) and NAME.cpp (C++17: each set
/// a constexpr of the core's design function, copied into the C set by
/// adrc::c::store_set). The float ADRC and PIDF sets, and with scales the
/// Q15 ADRC and PIDF sets. Throws UsageError without a sample period, for a
/// name that is not a C identifier, or when a set is refused.
struct CSources {
  std::string header, source;
};
[[nodiscard]] CSources tune_c(const TuneRequest& request, const std::string& command_line, const std::string& name);

}  // namespace adrc::tools
