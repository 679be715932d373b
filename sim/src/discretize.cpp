// Exact ZOH discretisation by the matrix exponential.
#include "adrc_sim/discretize.hpp"

#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

namespace adrc_sim {

Eigen::MatrixXd expm(const Eigen::MatrixXd& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("expm: matrix not square");
  if (m.rows() == 0) return m;
  return m.exp();
}

ZohMatrices zoh_matrices(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double t_s) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = a * t_s;
  aug.topRightCorner(n, m) = b * t_s;
  const Eigen::MatrixXd e = expm(aug);
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

StateSpace zoh(const StateSpace& continuous, double sample_period_s) {
  check_dimensions(continuous);
  if (continuous.is_discrete()) throw std::invalid_argument("zoh: system is already discrete");
  if (!std::isfinite(sample_period_s) || sample_period_s <= 0.0) {
    throw std::invalid_argument("zoh: sample period must be finite and > 0");
  }
  const ZohMatrices z = zoh_matrices(continuous.a, continuous.b, sample_period_s);
  StateSpace d;
  d.a = z.phi;
  d.b = z.gam;
  d.c = continuous.c;
  d.d = continuous.d;
  d.sample_period_s = sample_period_s;
  return d;
}

}  // namespace adrc_sim
