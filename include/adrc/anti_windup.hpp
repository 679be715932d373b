// adrc/anti_windup.hpp: what a PIDF's integrator does while the command is
// limited, and the tracking times of the back-calculation mode.
//
// The ADRC needs no option: its observer sees the applied command, which
// makes it track with a time of its own. Read off its exact discrete PID
// (PidfExact: the limits' correction of the feed v enters the integrator
// with the gain gi per tick, gi -> h / Tt): Tt = 2 / wo for order 1 and
// (3 + 6 / g) / wo for order 2, to four digits at wo h = 0.04 and 0.004
// (docs/controllers.md, "Anti-windup"; anti_windup_test checks it). A PIDF
// tracking with that time saturates like the ADRC.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <cstdint>

#include "adrc/internal/constexpr_math.hpp"
#include "adrc/tuning.hpp"

namespace adrc {

/// What the integrator does when the command is limited.
enum class AntiWindup : std::uint8_t {
  kTracking,  ///< back-calculation: per tick the integrator takes h / Tt of what the limits removed
  kClamping,  ///< conditional integration: no integration step that would push the command further into the limit
  kNone,      ///< no protection (for comparisons only)
};

/// The ADRC's own tracking time, seconds: 2 / wo (order 1), (3 + 6 / g) / wo
/// (order 2). For a design that validate() accepts.
[[nodiscard]] constexpr double adrc_tracking_time_s(const AdrcDesign& design) {
  const double wo = adrc_gains(design).wo_rad_s;
  return design.order == 1 ? 2.0 / wo : (3.0 + 6.0 / design.observer_factor) / wo;
}

/// The default tracking time of raw PIDF gains (no ADRC design to take it
/// from), seconds: sqrt(Ti Td) for a PID, Ti for a PI (Ti = kp / ki, Td =
/// kd / kp; the range Td <= Tt <= Ti of Astrom and Hagglund). 0 when ki is 0
/// (no integrator: nothing to wind up).
[[nodiscard]] constexpr double default_tracking_time_s(const PidfGains& gains, int order) {
  if (gains.ki == 0.0 || gains.kp == 0.0) return 0.0;
  const double ti = gains.kp / gains.ki;
  if (order == 2 && gains.kd != 0.0) return internal::csqrt(ti * (gains.kd / gains.kp));
  return ti;
}

}  // namespace adrc
