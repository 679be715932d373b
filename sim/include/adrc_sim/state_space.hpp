// adrc_sim/state_space.hpp: linear time-invariant systems in state space,
// continuous (x' = A x + B v) or discrete (x(k+1) = A x(k) + B v(k)), with
// output w = C x + D v, and their frequency response.
//
// Controllers are two-input systems, v = [r; y], w = u, so that
// u = Cr r + Cy y (the sign convention of docs/theory.md: the feedback path is
// C = -Cy). Plants are single-input single-output systems, v = u, w = y.
//
// Host-only reference code: double precision, Eigen dynamic matrices,
// allocates, not for the targets.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace adrc_sim {

using Complex = std::complex<double>;

/// A linear state-space system. sample_period_s == 0 means continuous time;
/// sample_period_s > 0 means discrete time with that sample period.
struct StateSpace {
  Eigen::MatrixXd a;  ///< n x n
  Eigen::MatrixXd b;  ///< n x m
  Eigen::MatrixXd c;  ///< p x n
  Eigen::MatrixXd d;  ///< p x m
  double sample_period_s = 0.0;

  [[nodiscard]] bool is_discrete() const { return sample_period_s > 0.0; }
  [[nodiscard]] Eigen::Index states() const { return a.rows(); }
  [[nodiscard]] Eigen::Index inputs() const { return b.cols(); }
  [[nodiscard]] Eigen::Index outputs() const { return c.rows(); }
};

/// Throws std::invalid_argument unless the matrix sizes agree and the sample
/// period is finite and >= 0.
void check_dimensions(const StateSpace& sys);

/// The eigenvalues of a square matrix (Eigen::EigenSolver, compiled once in
/// src/eigenvalues.cpp: instantiating it takes each translation unit ~20 s).
[[nodiscard]] Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a);

/// G(jw) = C (jw I - A)^-1 B + D for continuous systems; for discrete systems
/// G evaluated at z = exp(j w h). w in rad/s, any w > 0 (w = 0 is fine unless
/// the system has a pole there). Returns the p x m complex matrix. Computed on
/// a balanced copy (diagonal scaling by powers of two) with a full-pivoting LU.
[[nodiscard]] Eigen::MatrixXcd frequency_response(const StateSpace& sys, double w_rad_s);

/// The single entry of a SISO frequency response.
[[nodiscard]] Complex siso_response(const StateSpace& sys, double w_rad_s);

/// Both channels of a two-input controller u = Cr r + Cy y.
struct ControllerResponse {
  Complex cr;  ///< from the reference r to u
  Complex cy;  ///< from the measurement y to u
};
[[nodiscard]] ControllerResponse controller_response(const StateSpace& controller, double w_rad_s);

/// n log-spaced values from first to last (both > 0), both ends included.
[[nodiscard]] std::vector<double> logspace(double first, double last, int n);

/// Continuous SISO system num(s)/den(s) in controllable canonical form;
/// coefficients highest power first, deg num <= deg den, den[0] != 0.
[[nodiscard]] StateSpace transfer_function(std::vector<double> num, std::vector<double> den);

/// Value of the polynomial with coefficients p (highest power first) at x.
[[nodiscard]] Complex polyval(const std::vector<double>& p, Complex x);

/// A SISO system e -> u turned into a two-input controller acting on the
/// control error e = r - y (so that Cr = C, Cy = -C and the prefilter F = 1).
[[nodiscard]] StateSpace error_feedback(const StateSpace& siso);

/// A controller with inputs [r, y, u_applied] whose output u does not depend on
/// u_applied (D's third column zero) closed by u_applied = u: the two-input
/// controller [r, y] -> u seen when no limit is active.
[[nodiscard]] StateSpace close_applied_input(const StateSpace& open);

}  // namespace adrc_sim
