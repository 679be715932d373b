// adrc_sim/margins.hpp: stability margins of a sampled loop: a
// discrete two-input controller [r, y] -> u (u = Cr r + Cy y) and a
// continuous SISO plant with dead time, sampled exactly (zero-order hold,
// the dead time split into whole samples and a fraction of a sample, the
// "modified z-transform"). Host-only reference code, double precision.
//
// The loop gain is L(z) = -Cy(z) P(z), evaluated at z = exp(j w h) for
// 0 < w <= pi / h. Definitions (docs/tuning.md, "What adrc check reports"):
// - gain margin: the smallest factor k > 1 on L at which a closed-loop pole
//   reaches the unit circle (L(z) = -1/k, a crossing of the negative real
//   axis); the lower gain margin, for loops that a smaller gain destabilises
//   (order 2 on a double integrator), the largest such k < 1;
// - phase margin: 180 deg + arg L at the gain crossovers |L| = 1, the smallest;
// - delay margin: the dead time that can be added to the plant's before a
//   closed-loop pole reaches the unit circle, computed exactly for the
//   sampled loop (whole samples are z^-1, the fraction of a sample changes
//   the ZOH plant);
// - Ms = max |1 / (1 + L)|, Mt = max |L / (1 + L)|, noise gain = max |Cy|.
#pragma once

#include <vector>

#include "adrc/tuning.hpp"
#include "adrc_sim/simulate.hpp"
#include "adrc_sim/state_space.hpp"

namespace adrc_sim {

/// A continuous plant x' = A x + B v, y = C x (D = 0) with dead time
/// tau = m h + theta h (0 <= theta < 1), sampled with a ZOH:
/// `fraction` is the discrete system of the fractional delay theta h, states
/// [x; v(k-1)]: x(k+1) = Phi x + e^(A (1 - theta) h) Gam(theta h) v(k-1) +
/// Gam((1 - theta) h) v(k); the whole samples are z^-m in front of it.
struct DelayedPlant {
  StateSpace fraction;
  int whole_samples = 0;
  double sample_period_s = 0.0;
};
/// Throws std::invalid_argument for a non-SISO or non-strictly-proper plant,
/// h not finite and > 0, or a delay not finite and >= 0.
[[nodiscard]] DelayedPlant discretize_with_delay(const StateSpace& continuous_plant, double sample_period_s,
                                                 double delay_s);
/// The same as one discrete system (m delay states added in front).
[[nodiscard]] StateSpace as_state_space(const DelayedPlant& plant);
/// P(exp(j w h)).
[[nodiscard]] Complex response(const DelayedPlant& plant, double w_rad_s);

struct LoopMargins {
  bool stable = false;            ///< all closed-loop poles inside the unit circle
  double gain_margin = 0.0;       ///< > 1; +inf when no gain increase destabilises
  double gain_margin_low = 0.0;   ///< < 1; 0 when no gain decrease destabilises
  double gain_margin_rad_s = 0.0; ///< the frequency of gain_margin (0 if infinite)
  double phase_margin_deg = 0.0;  ///< +inf without a gain crossover
  double crossover_rad_s = 0.0;   ///< the crossover of phase_margin_deg (0 if none)
  double delay_margin_s = 0.0;    ///< +inf without a gain crossover
  double ms = 0.0;
  double mt = 0.0;
  double noise_gain = 0.0;        ///< max |Cy| at w >= the design's wc, units of u per unit of y
};

/// The margins of the loop. `controller` discrete with inputs [r, y] and
/// sample period h; `plant` continuous with dead time `delay_s`; `wc_rad_s`
/// the design's loop bandwidth (4 / Tset or 6 / Tset): the scan runs from
/// 1e-3 wc to pi / h, and the noise gain is the peak of |Cy| at w >= wc
/// (below, |Cy| is the integrator's, not the noise's). An unstable loop has
/// stable false and the gain and phase margins the same scan finds (the
/// factor to the nearest critical crossing, the phase at the crossovers:
/// they no longer guarantee anything); its delay margin is left 0.
/// `with_delay_margin` false skips the delay margin (left 0), the costly
/// part (about 40 scans); `with_stability` false skips the eigenvalues
/// (stable left false: the caller decides stability otherwise).
[[nodiscard]] LoopMargins loop_margins(const StateSpace& controller, const StateSpace& plant, double delay_s,
                                       double wc_rad_s, bool with_delay_margin = true, bool with_stability = true);

/// Stability of the loop with the plant's gain multiplied by `gain`, from
/// the eigenvalues of the closed loop (spectral radius < 1).
[[nodiscard]] bool closed_loop_stable(const StateSpace& controller, const StateSpace& plant, double delay_s,
                                      double gain = 1.0);

/// The runtime adrc::Pidf<T, N>'s linear controller (no limit active) as
/// built by pidf.hpp: ZOH measurement filter in the current form,
/// trapezoidal integrator of e = r - yf, u = kp (b - 1) r + kp e + I - kd yf'.
/// States [xf (yf, or yf and yf'), I, e(k-1)], inputs [r, y].
[[nodiscard]] StateSpace pidf_discrete(const adrc::AdrcDesign& design, double sample_period_s);

}  // namespace adrc_sim
