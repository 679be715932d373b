// adrc_tools/identify.hpp: what `adrc identify` does: fits K / (T s + 1)^n
// e^(-s L) (n = 1 or 2) to a step or bump test from the bench (CSV t,u,y,
// evenly sampled), derives b0 = K / T^n and suggests a design with its
// margins on the identified model (adrc check). Host-only.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc_tools/loop_check.hpp"

namespace adrc::tools {

/// A test record: evenly spaced samples.
struct StepTest {
  std::vector<double> t, u, y;
};

struct Identified {
  int order = 1;
  double gain = 0.0;             ///< K, units of y per unit of u
  double time_constant_s = 0.0;  ///< T
  double delay_s = 0.0;          ///< L
  double b0 = 0.0;               ///< K / T^order
  double y0 = 0.0;               ///< output level before the test
  double u0 = 0.0;               ///< input level before the test (the first sample)
  double fit_rms = 0.0;          ///< rms of y - model, units of y
  double sample_period_s = 0.0;  ///< of the data
  /// The suggested design and the margins of adrc check on the identified
  /// model (dead time included) at the suggested sample period.
  CheckRequest suggested;
  CheckResult check;
};

/// Reads the CSV (header with the columns t, u, y in any order; other columns
/// ignored). Throws UsageError naming --csv for a missing file or column, a
/// non-finite value (with its line), fewer than 20 rows, uneven or
/// non-increasing times.
[[nodiscard]] StepTest read_step_test(const std::string& path);

/// Fits the model of the order (1 or 2) by output-error least squares (K and
/// y0 linear; T and L by a grid and a pattern search) and suggests a design.
/// Throws UsageError naming --csv when u never changes (no step or bump) or
/// the record after the change is shorter than 10 samples.
[[nodiscard]] Identified identify(const StepTest& test, int order);
[[nodiscard]] Identified identify_csv(const std::string& path, int order);

/// JSON: order, K, T, delay_s, b0, y0, u0, fit_rms, h, suggested {tsettle,
/// g, h}, check {gain_margin, ..., warnings}; the text says the same.
[[nodiscard]] nlohmann::ordered_json identify_json(const Identified& model);
[[nodiscard]] std::string identify_text(const Identified& model);

}  // namespace adrc::tools
