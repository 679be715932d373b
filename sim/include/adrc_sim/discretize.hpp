// adrc_sim/discretize.hpp: exact zero-order-hold discretisation through the
// matrix exponential (Eigen's unsupported MatrixFunctions, Pade with scaling
// and squaring). Host-only reference code.
#pragma once

#include <Eigen/Dense>

#include "adrc_sim/state_space.hpp"

namespace adrc_sim {

/// e^M for a square matrix M.
[[nodiscard]] Eigen::MatrixXd expm(const Eigen::MatrixXd& m);

/// Phi = e^(A t) and Gam = int_0^t e^(A s) ds B from one exponential of the
/// augmented matrix [[A, B], [0, 0]] t = [[Phi, Gam], [0, I]].
struct ZohMatrices {
  Eigen::MatrixXd phi;
  Eigen::MatrixXd gam;
};
[[nodiscard]] ZohMatrices zoh_matrices(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double t_s);

/// Exact ZOH equivalent of a continuous system for sample period h > 0:
/// x(k+1) = Phi x(k) + Gam v(k), same C and D. Throws std::invalid_argument if
/// sys is already discrete or h is not finite and > 0.
[[nodiscard]] StateSpace zoh(const StateSpace& continuous, double sample_period_s);

}  // namespace adrc_sim
