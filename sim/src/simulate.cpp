// Tick-by-tick simulation and the exact sampled continuous step response.
#include "adrc_sim/simulate.hpp"

#include <cmath>

namespace adrc_sim {

LinearController::LinearController(StateSpace discrete_controller) : sys_(std::move(discrete_controller)) {
  check_dimensions(sys_);
  if (!sys_.is_discrete()) throw std::invalid_argument("LinearController: needs a discrete system");
  if (sys_.outputs() != 1 || (sys_.inputs() != 2 && sys_.inputs() != 3)) {
    throw std::invalid_argument("LinearController: needs inputs [r, y] or [r, y, u_applied] and output u");
  }
  if (sys_.inputs() == 3 && sys_.d(0, 2) != 0.0) {
    throw std::invalid_argument("LinearController: u must not depend on u_applied");
  }
  reset();
}

void LinearController::reset() {
  x_ = Eigen::VectorXd::Zero(sys_.states());
  v_ = Eigen::VectorXd::Zero(sys_.inputs());
  u_applied_ = 0.0;
  pending_ = false;
}

double LinearController::step(double r, double y) {
  if (pending_) {
    if (sys_.inputs() == 3) v_(2) = u_applied_;
    x_ = sys_.a * x_ + sys_.b * v_;
  }
  v_.setZero();
  v_(0) = r;
  v_(1) = y;
  const double u = (sys_.c * x_ + sys_.d * v_)(0);
  u_applied_ = u;  // unless applied() reports otherwise
  pending_ = true;
  return u;
}

namespace internal {

StateSpace discrete_plant(const StateSpace& plant, double sample_period_s) {
  check_dimensions(plant);
  if (plant.inputs() != 1 || plant.outputs() != 1) throw std::invalid_argument("simulate: plant not SISO");
  if (plant.d(0, 0) != 0.0) throw std::invalid_argument("simulate: plant must be strictly proper");
  if (!plant.is_discrete()) return zoh(plant, sample_period_s);
  if (plant.sample_period_s != sample_period_s) throw std::invalid_argument("simulate: plant sample period differs");
  return plant;
}

}  // namespace internal

Trajectory simulate_continuous_step(const StateSpace& closed_loop, const std::vector<double>& times_s, double r) {
  check_dimensions(closed_loop);
  if (closed_loop.is_discrete() || closed_loop.inputs() != 1 || closed_loop.outputs() < 2) {
    throw std::invalid_argument("simulate_continuous_step: need a continuous loop r -> [y; u]");
  }
  Trajectory out;
  for (double t : times_s) {
    if (!(t >= 0.0) || !std::isfinite(t)) throw std::invalid_argument("simulate_continuous_step: times must be >= 0");
    const ZohMatrices z = zoh_matrices(closed_loop.a, closed_loop.b, t);
    const Eigen::VectorXd x = z.gam.col(0) * r;
    const Eigen::VectorXd w = closed_loop.c * x + closed_loop.d.col(0) * r;
    out.t.push_back(t);
    out.r.push_back(r);
    out.y.push_back(w(0));
    out.u.push_back(w(1));
  }
  return out;
}

}  // namespace adrc_sim
