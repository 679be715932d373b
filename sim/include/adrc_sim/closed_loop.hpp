// adrc_sim/closed_loop.hpp: the interconnection of a two-input controller
// [r, y] -> u with a SISO plant u -> y, and the gang of seven on a frequency
// grid. Host-only reference code.
#pragma once

#include <vector>

#include "adrc_sim/state_space.hpp"

namespace adrc_sim {

/// Closed loop r -> [y; u] with states [controller states; plant states].
/// Both systems continuous, or both discrete with the same sample period.
/// Throws std::invalid_argument on mismatched systems or an algebraic loop
/// with 1 - Dy Dp == 0.
[[nodiscard]] StateSpace close_loop(const StateSpace& controller, const StateSpace& plant);

/// The gang of seven at each frequency of w (formulas in docs/theory.md):
/// with C = -Cy and the prefilter F = Cr / C, S = 1/(1 + P C), PS, CS,
/// T = P C S, SF, CSF and TF. A controller acting on r - y has F = 1.
/// Plant and controller are each evaluated in their own time domain (a
/// discrete one at z = exp(j w h)).
struct GangOfSeven {
  std::vector<double> w_rad_s;
  std::vector<Complex> s, ps, cs, t, sf, csf, tf;
};
[[nodiscard]] GangOfSeven gang_of_seven(const StateSpace& plant, const StateSpace& controller,
                                        const std::vector<double>& w_rad_s);

}  // namespace adrc_sim
