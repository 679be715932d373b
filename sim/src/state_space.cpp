// Linear state-space systems and their frequency response.
#include "adrc_sim/state_space.hpp"

#include <cmath>
#include <stdexcept>

namespace adrc_sim {
namespace {

// Parlett-Reinsch balancing by powers of two (as LAPACK's dgebal without
// permutations): sys.a becomes D^-1 A D with row and column norms of similar
// size, b becomes D^-1 B, c becomes C D. The transfer function is unchanged
// (the scaling is exact) but (s I - A) is far better conditioned for ADRC,
// whose observer gains span wo .. wo^3.
void balance(StateSpace& sys) {
  const Eigen::Index n = sys.states();
  bool done = false;
  for (int sweep = 0; sweep < 100 && !done; ++sweep) {
    done = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0;
      double r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(sys.a(j, i));
        r += std::abs(sys.a(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      while (c < r / 2.0) { f *= 2.0; c *= 4.0; }
      while (c > r * 2.0) { f /= 2.0; c /= 4.0; }
      if ((c + r) / f < 0.95 * s) {
        done = false;
        sys.a.row(i) /= f;
        sys.a.col(i) *= f;
        sys.b.row(i) /= f;
        sys.c.col(i) *= f;
      }
    }
  }
}

}  // namespace

void check_dimensions(const StateSpace& sys) {
  const Eigen::Index n = sys.a.rows();
  if (sys.a.cols() != n || sys.b.rows() != n || sys.c.cols() != n || sys.d.rows() != sys.c.rows() ||
      sys.d.cols() != sys.b.cols()) {
    throw std::invalid_argument("StateSpace: inconsistent matrix sizes");
  }
  if (!std::isfinite(sys.sample_period_s) || sys.sample_period_s < 0.0) {
    throw std::invalid_argument("StateSpace: sample period must be finite and >= 0");
  }
}

Eigen::MatrixXcd frequency_response(const StateSpace& sys, double w_rad_s) {
  check_dimensions(sys);
  const Complex j(0.0, 1.0);
  const Complex point = sys.is_discrete() ? std::exp(j * (w_rad_s * sys.sample_period_s)) : j * w_rad_s;
  const Eigen::Index n = sys.states();
  Eigen::MatrixXcd g = sys.d.cast<Complex>();
  if (n == 0) return g;
  StateSpace balanced = sys;
  balance(balanced);
  const Eigen::MatrixXcd m = point * Eigen::MatrixXcd::Identity(n, n) - balanced.a.cast<Complex>();
  const Eigen::MatrixXcd x = m.fullPivLu().solve(balanced.b.cast<Complex>());
  g += balanced.c.cast<Complex>() * x;
  return g;
}

Complex siso_response(const StateSpace& sys, double w_rad_s) {
  if (sys.inputs() != 1 || sys.outputs() != 1) throw std::invalid_argument("siso_response: not SISO");
  return frequency_response(sys, w_rad_s)(0, 0);
}

ControllerResponse controller_response(const StateSpace& controller, double w_rad_s) {
  if (controller.inputs() != 2 || controller.outputs() != 1) {
    throw std::invalid_argument("controller_response: need inputs [r, y] and output u");
  }
  const Eigen::MatrixXcd g = frequency_response(controller, w_rad_s);
  return {g(0, 0), g(0, 1)};
}

std::vector<double> logspace(double first, double last, int n) {
  if (!(first > 0.0) || !(last > 0.0) || n < 2) throw std::invalid_argument("logspace: need first, last > 0, n >= 2");
  std::vector<double> w(static_cast<std::size_t>(n));
  const double a = std::log10(first);
  const double step = (std::log10(last) - a) / (n - 1);
  for (int i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = std::pow(10.0, a + step * i);
  w.back() = last;
  return w;
}

StateSpace transfer_function(std::vector<double> num, std::vector<double> den) {
  if (den.empty() || den.front() == 0.0 || num.size() > den.size() || num.empty()) {
    throw std::invalid_argument("transfer_function: need den[0] != 0 and deg num <= deg den");
  }
  const double lead = den.front();
  for (double& v : den) v /= lead;
  for (double& v : num) v /= lead;
  num.insert(num.begin(), den.size() - num.size(), 0.0);
  const auto n = static_cast<Eigen::Index>(den.size()) - 1;
  StateSpace sys;
  sys.a = Eigen::MatrixXd::Zero(n, n);
  sys.b = Eigen::MatrixXd::Zero(n, 1);
  sys.c = Eigen::MatrixXd::Zero(1, n);
  sys.d = Eigen::MatrixXd::Constant(1, 1, num.front());
  for (Eigen::Index i = 0; i + 1 < n; ++i) sys.a(i, i + 1) = 1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    // State i (0-based) carries the coefficient of s^i.
    const auto coeff = static_cast<std::size_t>(n - i);
    sys.a(n - 1, i) = -den[coeff];
    sys.c(0, i) = num[coeff] - den[coeff] * num.front();
  }
  if (n > 0) sys.b(n - 1, 0) = 1.0;
  return sys;
}

Complex polyval(const std::vector<double>& p, Complex x) {
  Complex v = 0.0;
  for (double c : p) v = v * x + c;
  return v;
}

StateSpace error_feedback(const StateSpace& siso) {
  check_dimensions(siso);
  if (siso.inputs() != 1 || siso.outputs() != 1) throw std::invalid_argument("error_feedback: not SISO");
  StateSpace c = siso;
  c.b.resize(siso.states(), 2);
  c.b << siso.b, -siso.b;
  c.d.resize(1, 2);
  c.d << siso.d, -siso.d;
  return c;
}

StateSpace close_applied_input(const StateSpace& open) {
  check_dimensions(open);
  if (open.inputs() != 3 || open.outputs() != 1 || open.d(0, 2) != 0.0) {
    throw std::invalid_argument("close_applied_input: need inputs [r, y, u_applied], no feedthrough of u_applied");
  }
  StateSpace closed;
  closed.sample_period_s = open.sample_period_s;
  const Eigen::MatrixXd b3 = open.b.col(2);
  closed.a = open.a + b3 * open.c;
  closed.b = open.b.leftCols(2) + b3 * open.d.leftCols(2);
  closed.c = open.c;
  closed.d = open.d.leftCols(2);
  return closed;
}

}  // namespace adrc_sim
