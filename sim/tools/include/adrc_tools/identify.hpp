// adrc_tools/identify.hpp: what `adrc identify` does with a step or bump
// test from the bench (CSV t,u,y, evenly sampled): fits FOPDT, SOPDT (two
// time constants) or IPDT models (adrc_tools/process_model.hpp) with an
// optional linear baseline drift by output-error least squares, chooses
// among them by BIC (`auto`), gives 95 % confidence intervals from the fit's
// covariance, checks that the record can carry the model, and suggests a
// design (adrc_tools/suggest.hpp) only when it can. Host-only.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc_tools/loop_check.hpp"
#include "adrc_tools/process_model.hpp"
#include "adrc_tools/suggest.hpp"

namespace adrc::tools {

/// A test record: evenly spaced samples.
struct StepTest {
  std::vector<double> t, u, y;
};

/// A fitted parameter and its 95 % confidence interval [low, high]: value
/// +- 1.96 standard deviations from the covariance of the fit for K, T1,
/// T2, L and the drift; for b0 (K / T1, K / (T1 T2)) the range of the ratio
/// over that box (time constants kept > 0).
struct Estimate {
  double value = 0.0;
  double low = 0.0, high = 0.0;
  [[nodiscard]] static Estimate symmetric(double value, double half_width) {
    return {value, value - half_width, value + half_width};
  }
  [[nodiscard]] double half_width() const { return 0.5 * (high - low); }
  [[nodiscard]] bool crosses_zero() const { return !(low > 0.0 || high < 0.0); }
};

/// One fitted candidate of the model choice.
struct ModelScore {
  ModelKind kind = ModelKind::kFopdt;
  bool drift = false;
  double bic = 0.0;     ///< n ln(SSE / n) + p ln(n), p the number of parameters
  double rms = 0.0;     ///< rms(y - model), units of y
};

/// What to fit and what to aim for.
struct IdentifyOptions {
  std::optional<ModelKind> model;  ///< none: auto (the lowest BIC)
  DesignTargets targets;
  bool compare_simc = false;
};

/// The SIMC comparison on the identified model: the SIMC PI/PID with
/// tau_c = L (at least one sample), the SIMC at the suggestion's Ms, and the
/// suggested ADRC, each with its figures (unit reference step; load step
/// load_step_size() at the plant input).
struct SimcComparison {
  SimcDesign simc, simc_equal_ms;
  LoopFigures simc_figures, simc_equal_ms_figures, adrc_figures;
  /// A SIMC PID only: simc_equal_ms with the derivative on the measurement (same feedback, same Ms, no derivative kick).
  std::optional<LoopFigures> simc_equal_ms_on_measurement_figures;
};

/// The minimum fraction of the variance of y the fit must explain.
inline constexpr double kMinExplained = 0.8;
/// The largest part of the step response still to come at the end of the
/// record (self-regulating models) for the record to count as settled.
inline constexpr double kMaxUnsettled = 0.05;

struct Identified {
  ProcessModel model;             ///< the chosen model (values of the estimates)
  Estimate gain, t1, t2, delay;   ///< t2 for SOPDT only
  Estimate b0;                    ///< of the order-1 design: K / T1 (IPDT: K)
  Estimate b0_order2;             ///< SOPDT: K / (T1 T2)
  bool drift_removed = false;
  Estimate drift_per_s;           ///< units of y per second (0 when not removed)
  double y0 = 0.0, u0 = 0.0;
  double sample_period_s = 0.0;
  double fit_rms = 0.0;           ///< rms(y - model), units of y
  double explained = 0.0;         ///< 1 - SSE / sum (y - mean y)^2
  double record_after_step_s = 0.0;
  double record_needed_s = 0.0;   ///< L + 4 (T1 + T2) (IPDT: 3 L, at least 20 samples)
  double unsettled = 0.0;         ///< self-regulating: |step response still to come| / |step| at the end
  std::vector<ModelScore> scores; ///< every candidate fitted, best first
  std::vector<std::string> warnings;
  std::vector<std::string> refusals;  ///< why no design is suggested (empty: usable)
  [[nodiscard]] bool usable() const { return refusals.empty(); }
  Suggestion suggestion;          ///< found only when usable
  CheckResult check;              ///< adrc check of the suggestion on the model
  std::optional<SimcComparison> comparison;
  // For the plot: the data, the fitted response and the residuals by sample.
  StepTest data;
  std::vector<double> fitted;
};

/// Reads the CSV (header with the columns t, u, y in any order; other columns
/// ignored). Throws UsageError naming --csv for a missing file or column, a
/// non-finite value (with its line), fewer than 20 rows, uneven or
/// non-increasing times.
[[nodiscard]] StepTest read_step_test(const std::string& path);

/// Fits, checks and (when usable) suggests. Throws UsageError naming --csv
/// when u never changes (no step or bump) or the record after the change is
/// shorter than 10 samples.
[[nodiscard]] Identified identify(const StepTest& test, const IdentifyOptions& options = {});
[[nodiscard]] Identified identify_csv(const std::string& path, const IdentifyOptions& options = {});

/// The confidence region's corners: every combination of K, T1, (T2), L at
/// the ends of their intervals (time constants kept > 0, L >= 0).
[[nodiscard]] std::vector<ProcessModel> corners_of(const Identified& identified);

/// JSON: model, formula, criterion, candidates, K/T1/T2/delay_s/b0 {value,
/// ci95}, drift_per_s, fit_rms, explained, record, warnings, usable,
/// refusals, suggested, check, compare; the text says the same.
[[nodiscard]] nlohmann::ordered_json identify_json(const Identified& identified);
[[nodiscard]] std::string identify_text(const Identified& identified);

}  // namespace adrc::tools
