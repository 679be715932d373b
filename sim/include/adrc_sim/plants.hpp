// adrc_sim/plants.hpp: the plants of the paper's experiments as continuous
// state-space models u -> y (docs/theory.md, "Experiments"). Host-only.
#pragma once

#include "adrc_sim/state_space.hpp"

namespace adrc_sim {

/// P(s) = K / (T s + 1), T > 0 in seconds. State: y.
[[nodiscard]] StateSpace first_order_plant(double gain, double time_constant_s);

/// P(s) = K / (T^2 s^2 + 2 D T s + 1), T > 0 in seconds, damping D. States: [y, y'].
[[nodiscard]] StateSpace second_order_plant(double gain, double time_constant_s, double damping);

/// The integrator chain y^(n) = b0 u (n = 1 or 2), the model ADRC is tuned for.
[[nodiscard]] StateSpace integrator_chain(int order, double b0);

}  // namespace adrc_sim
