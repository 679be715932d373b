// adrc_tools/usage_error.hpp: the one error the host tools report. It names
// the option at fault and what that option allows; the command line prints it
// as a single line and exits non-zero. Host-only (exceptions, std::string).
#pragma once

#include <stdexcept>
#include <string>

#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace adrc::tools {

class UsageError : public std::runtime_error {
 public:
  /// `option` as the user typed it ("--h", "--y-scale/--u-scale").
  UsageError(const std::string& option, const std::string& message)
      : std::runtime_error(option + ": " + message), option_(option) {}
  [[nodiscard]] const std::string& option() const { return option_; }

 private:
  std::string option_;
};

/// The UsageError for a status that adrc::validate(design, h, family)
/// returned: names the option (--order, --tsettle, --g, --b0, --h) and, for
/// a too large h, the largest h the design allows for that family
/// (adrc::max_sample_period_s).
[[nodiscard]] UsageError design_error(Status status, const AdrcDesign& design, Family family = Family::kAdrc);

/// The UsageError for a status of design_q15_adrc / design_q15_pidf, naming
/// --y-scale/--u-scale (or --umin/--umax for limits) and the scales tried.
/// `what` is "ADRC" or "PIDF".
[[nodiscard]] UsageError q15_error(Status status, const char* what, double y_full_scale, double u_full_scale);

/// Shortest decimal text that reads back as the same double ("0.001", "22.857142857142858").
[[nodiscard]] std::string format_number(double value);

/// A derived quantity for text: `digits` significant digits (%.*g), so that a
/// computed 0.24833333333333332 prints as 0.2483 (digits 4).
[[nodiscard]] std::string format_significant(double value, int digits);

}  // namespace adrc::tools
