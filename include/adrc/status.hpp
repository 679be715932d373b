// adrc/status.hpp: the status codes returned by every validation and design
// function. Configuration can fail; step() cannot.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <cstdint>

namespace adrc {

/// Result of validating or designing a controller. Every rejected
/// configuration maps to exactly one code, one code per cause
/// (docs/reliability.md has the table). [[nodiscard]]: a call whose status
/// is ignored does not compile quietly (cast to void where that is meant).
enum class [[nodiscard]] Status : std::uint8_t {
  kOk = 0,
  kInvalidOrder,            ///< order other than 1 or 2
  kInvalidSettlingTime,     ///< settling time non-finite or <= 0
  kInvalidObserverFactor,   ///< observer multiplier g non-finite or <= 0
  kInvalidB0,               ///< b0 zero or non-finite
  kInvalidSamplePeriod,     ///< sample period non-finite or <= 0
  kSamplePeriodTooLarge,    ///< h beyond adrc::max_sample_period_s (the margin bound of docs/theory.md, section 5)
  kInvalidLimits,           ///< umin >= umax, or a NaN limit
  kInvalidRateLimit,        ///< rate limit NaN or <= 0 (use infinity for "off")
  kInvalidGain,             ///< a raw PIDF gain or reference-path gain non-finite, or b < 0
  kInvalidFilter,           ///< a raw PIDF filter constant Tf or damping d non-finite or <= 0
  kInvalidScale,            ///< a Q15 full-scale range non-finite or <= 0
  kQ15CoefficientUnderflow, ///< a Q15 coefficient too small to be represented accurately
  kQ15CoefficientOverflow,  ///< a Q15 coefficient too large for its format
  kQ15StateOverflow,        ///< a Q15 internal state could overflow for inputs within full scale
  kCoefficientOverflow,     ///< a coefficient of a float/double controller is not finite in its type
  kOrderMismatch,           ///< the design's order is not the controller's (Adrc<T, 2> given an order-1 design)
  kExactReferenceNeedsOrder1,  ///< ReferencePath::kExact asked of an order-2 Pidf
  kMixedGainSigns,          ///< PIDF gains kp, ki, kd not all of one sign (reverse-acting loops have all <= 0)
  kReferenceGainsRequired,  ///< raw-gain retune of a Pidf on the exact reference path: retune from the AdrcDesign
  kLimitBeyondFullScale,    ///< a finite output limit outside +-1 full scale of the Q15 command
  kRateLimitTooSmall,       ///< a Q15 rate limit below one LSB of the Q15 command per tick
  kInvalidTickPeriod,       ///< a tick-loop period below 2 counter counts (0 from a tick rate of 0)
  kInvalidCounterMask,      ///< a tick-loop counter mask not of the form 2^n - 1 with n >= 2
  kTickPeriodTooLong,       ///< a tick-loop period above half the counter's range
  kInvalidCounterFrequency, ///< a counter frequency of 0 Hz
  kTickPeriodMismatch,      ///< the tick period differs from the controllers' sample period
  kQ15SampleRateTooHigh,    ///< wo*h below the Q15 floor (1e-3): the formats cannot hold 2 LSB of y there
  kInvalidTrackingTime,     ///< an anti-windup tracking time NaN, negative, or shorter than the sample period
  kQ15NeedsExtendedPrecision,  ///< a Q15 set that needs the extended precision, given to a controller of Q15Precision::kStandard
  kInvalidAntiWindup,       ///< an anti-windup mode outside the enum AntiWindup
  kInvalidDelayCompensation,  ///< a dead-time compensation below 0 samples or above the controller's capacity
};

/// What a design function returns: its status and, when the status is kOk,
/// the coefficient set that apply() / configure() install (trivially
/// copyable: computed in main or at compile time, handed to the interrupt).
/// On an error the coefficients are unspecified and every controller refuses
/// the set with its status.
template <typename Coefficients>
struct Designed {
  Status status = Status::kOk;
  Coefficients coefficients{};
};

/// Short, stable name of a status (for logs and the command line).
[[nodiscard]] constexpr const char* to_string(Status status) {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kInvalidOrder: return "invalid order (must be 1 or 2)";
    case Status::kInvalidSettlingTime: return "invalid settling time (must be finite and > 0)";
    case Status::kInvalidObserverFactor: return "invalid observer factor g (must be finite and > 0)";
    case Status::kInvalidB0: return "invalid b0 (must be finite and non-zero)";
    case Status::kInvalidSamplePeriod: return "invalid sample period (must be finite and > 0)";
    case Status::kSamplePeriodTooLarge: return "sample period too large (need h <= adrc::max_sample_period_s: gain margin >= 2 and phase margin >= 30 deg on the model plant)";
    case Status::kInvalidLimits: return "invalid output limits (need umin < umax, no NaN)";
    case Status::kInvalidRateLimit: return "invalid rate limit (must be > 0; infinity turns it off)";
    case Status::kInvalidGain: return "invalid PIDF gain (kp, ki, kd, kpr, kdr must be finite; set-point weight b finite and >= 0)";
    case Status::kInvalidFilter: return "invalid PIDF filter (Tf and d must be finite and > 0)";
    case Status::kInvalidScale: return "invalid Q15 full scale (Y and U must be finite and > 0)";
    case Status::kQ15CoefficientUnderflow: return "Q15 coefficient underflows its format";
    case Status::kQ15CoefficientOverflow: return "Q15 coefficient overflows its format";
    case Status::kQ15StateOverflow: return "Q15 state could overflow within full scale";
    case Status::kCoefficientOverflow: return "a controller coefficient overflows its floating-point type";
    case Status::kOrderMismatch: return "the design's order does not match the controller's order";
    case Status::kExactReferenceNeedsOrder1: return "the exact reference path exists for order-1 PIDF only";
    case Status::kMixedGainSigns: return "PIDF gains kp, ki, kd must share one sign (all >= 0, or all <= 0 for a reverse-acting loop)";
    case Status::kReferenceGainsRequired: return "a PIDF on the exact reference path is re-tuned from its ADRC design, not from raw gains";
    case Status::kLimitBeyondFullScale: return "a finite output limit lies outside +-1 full scale of the Q15 command (raise U)";
    case Status::kRateLimitTooSmall: return "the rate limit is below one unit of the Q15 command format per tick (raise the rate, or lower U)";
    case Status::kInvalidTickPeriod: return "invalid tick period (must be at least 2 counter counts)";
    case Status::kInvalidCounterMask: return "invalid counter mask (must be 2^n - 1 with n >= 2)";
    case Status::kTickPeriodTooLong: return "tick period too long (two periods must fit in the counter's range)";
    case Status::kInvalidCounterFrequency: return "invalid counter frequency (must be > 0 Hz)";
    case Status::kTickPeriodMismatch: return "tick period differs from the controllers' sample period h";
    case Status::kInvalidTrackingTime: return "invalid anti-windup tracking time (must be finite and at least the sample period h; 0 for the default)";
    case Status::kQ15NeedsExtendedPrecision: return "this Q15 set needs the extended precision (a high sample rate): use the controller with Q15Precision::kExtended, or a longer sample period";
    case Status::kInvalidAntiWindup: return "invalid anti-windup mode (not a value of adrc::AntiWindup)";
    case Status::kInvalidDelayCompensation: return "invalid delay compensation (must be 0 .. the controller's delay capacity samples; 0 for the plain ADRC)";
    case Status::kQ15SampleRateTooHigh: return "wo*h below 1e-3 (h/Tf below 2e-3 for raw PIDF gains): Q15 cannot hold 2 LSB of y there (use float, or a longer sample period)";
  }
  return "unknown status";
}

}  // namespace adrc
