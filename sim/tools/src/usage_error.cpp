// Status codes of the core turned into one-line messages for the command line.
#include "adrc_tools/usage_error.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace adrc::tools {

std::string format_number(double value) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

std::string format_significant(double value, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  return buf;
}

UsageError design_error(Status status, const AdrcDesign& design, Family family) {
  switch (status) {
    case Status::kInvalidOrder: return {"--order", "not a supported order; allowed: 1 or 2"};
    case Status::kInvalidSettlingTime:
      return {"--tsettle", "the squared loop bandwidth wc^2 overflows; allowed: a finite number > 0 s with a finite wc^2"};
    case Status::kInvalidObserverFactor:
      return {"--g", "the observer bandwidth cubed (g wc)^3 overflows; allowed: a finite number > 0 with a finite (g wc)^3"};
    case Status::kInvalidB0: return {"--b0", "1/b0 is not finite; allowed: a finite non-zero number with a finite 1/b0"};
    case Status::kInvalidSamplePeriod: return {"--h", "not a sample period; allowed: a finite number > 0 s"};
    case Status::kSamplePeriodTooLarge:
      return {"--h", std::string("too large for this design") + (family == Family::kPidf ? " with pidf" : "") +
                         "; allowed: h <= " + format_number(max_sample_period_s(design, family)) +
                         " s (wc*h <= " + format_number(max_wc_h(design.order, design.observer_factor, family)) +
                         ": gain margin >= 2 and phase margin >= 30 deg on the model plant, and wo*h <= " +
                         format_number(kMaxWoH) + ")"};
    default: return {"--order", std::string(to_string(status)) + "; allowed: a design adrc::validate accepts"};
  }
}

UsageError q15_error(Status status, const char* what, double y_full_scale, double u_full_scale) {
  const std::string scales = " (Y = " + format_number(y_full_scale) + ", U = " + format_number(u_full_scale) + ")";
  const std::string prefix = std::string("the Q15 ") + what + " cannot represent this design" + scales + ": ";
  switch (status) {
    case Status::kLimitBeyondFullScale:
      return {"--u-scale", prefix + "a finite --umin/--umax lies outside +-U; allowed: U >= max(|umin|, |umax|)"};
    case Status::kRateLimitTooSmall:
      return {"--rate", prefix + "the rate limit is below 1 unit of the command format per tick; allowed: a larger rate or a smaller U"};
    case Status::kInvalidLimits:
      return {"--umin/--umax", prefix + "the limits are equal after rounding to Q15; allowed: umin < umax by more than U/32768"};
    case Status::kQ15CoefficientOverflow:
      return {"--y-scale/--u-scale", prefix + "a coefficient reaches 32767; allowed: scales with another ratio Y/U"};
    case Status::kQ15CoefficientUnderflow:
      return {"--y-scale/--u-scale", prefix + "a coefficient falls below the resolution of its state; allowed: scales with another ratio Y/U"};
    case Status::kQ15StateOverflow:
      return {"--y-scale/--u-scale", prefix + "a state would need more headroom than its 32-bit format has; allowed: scales with a smaller Y/U"};
    case Status::kQ15SampleRateTooHigh:
      return {"--h", prefix + "wo h is below the Q15 floor of 1e-3, where Q15 cannot hold 2 LSB of y; allowed: h >= 1e-3 / wo, or the float controllers"};
    default: return {"--y-scale/--u-scale", prefix + to_string(status) + "; allowed: other scales"};
  }
}

}  // namespace adrc::tools
