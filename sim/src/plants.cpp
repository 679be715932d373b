// The plants of the experiments.
#include "adrc_sim/plants.hpp"

#include <stdexcept>

namespace adrc_sim {

StateSpace first_order_plant(double gain, double time_constant_s) {
  if (!(time_constant_s > 0.0)) throw std::invalid_argument("first_order_plant: T must be > 0");
  StateSpace p;
  p.a = Eigen::MatrixXd::Constant(1, 1, -1.0 / time_constant_s);
  p.b = Eigen::MatrixXd::Constant(1, 1, gain / time_constant_s);
  p.c = Eigen::MatrixXd::Constant(1, 1, 1.0);
  p.d = Eigen::MatrixXd::Zero(1, 1);
  return p;
}

StateSpace second_order_plant(double gain, double time_constant_s, double damping) {
  if (!(time_constant_s > 0.0)) throw std::invalid_argument("second_order_plant: T must be > 0");
  const double t2 = time_constant_s * time_constant_s;
  StateSpace p;
  p.a.resize(2, 2);
  p.a << 0.0, 1.0, -1.0 / t2, -2.0 * damping / time_constant_s;
  p.b.resize(2, 1);
  p.b << 0.0, gain / t2;
  p.c.resize(1, 2);
  p.c << 1.0, 0.0;
  p.d = Eigen::MatrixXd::Zero(1, 1);
  return p;
}

StateSpace integrator_chain(int order, double b0) {
  if (order != 1 && order != 2) throw std::invalid_argument("integrator_chain: order must be 1 or 2");
  const Eigen::Index n = order;
  StateSpace p;
  p.a = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) p.a(i, i + 1) = 1.0;
  p.b = Eigen::MatrixXd::Zero(n, 1);
  p.b(n - 1, 0) = b0;
  p.c = Eigen::MatrixXd::Zero(1, n);
  p.c(0, 0) = 1.0;
  p.d = Eigen::MatrixXd::Zero(1, 1);
  return p;
}

}  // namespace adrc_sim
