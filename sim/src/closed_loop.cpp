// Controller-plant interconnection and the gang of seven.
#include "adrc_sim/closed_loop.hpp"

#include <stdexcept>

namespace adrc_sim {

StateSpace close_loop(const StateSpace& controller, const StateSpace& plant) {
  check_dimensions(controller);
  check_dimensions(plant);
  if (controller.inputs() != 2 || controller.outputs() != 1) {
    throw std::invalid_argument("close_loop: controller needs inputs [r, y] and output u");
  }
  if (plant.inputs() != 1 || plant.outputs() != 1) throw std::invalid_argument("close_loop: plant not SISO");
  if (controller.sample_period_s != plant.sample_period_s) {
    throw std::invalid_argument("close_loop: controller and plant in different time domains");
  }
  const double dy = controller.d(0, 1);
  const double dp = plant.d(0, 0);
  const double loop = 1.0 - dy * dp;
  if (loop == 0.0) throw std::invalid_argument("close_loop: singular algebraic loop");
  const double q = 1.0 / loop;
  const Eigen::Index nc = controller.states();
  const Eigen::Index np = plant.states();
  // u = Uc xc + Up xp + Ur r and y = Yc xc + Yp xp + Yr r.
  const Eigen::MatrixXd uc = q * controller.c;
  const Eigen::MatrixXd up = (q * dy) * plant.c;
  const double ur = q * controller.d(0, 0);
  const Eigen::MatrixXd yc = dp * uc;
  const Eigen::MatrixXd yp = plant.c + dp * up;
  const double yr = dp * ur;
  const Eigen::MatrixXd br = controller.b.col(0);
  const Eigen::MatrixXd by = controller.b.col(1);
  StateSpace cl;
  cl.sample_period_s = plant.sample_period_s;
  cl.a.resize(nc + np, nc + np);
  cl.a.topLeftCorner(nc, nc) = controller.a + by * yc;
  cl.a.topRightCorner(nc, np) = by * yp;
  cl.a.bottomLeftCorner(np, nc) = plant.b * uc;
  cl.a.bottomRightCorner(np, np) = plant.a + plant.b * up;
  cl.b.resize(nc + np, 1);
  cl.b.topRows(nc) = br + by * yr;
  cl.b.bottomRows(np) = plant.b * ur;
  cl.c.resize(2, nc + np);
  cl.c.topRows(1) << yc, yp;
  cl.c.bottomRows(1) << uc, up;
  cl.d.resize(2, 1);
  cl.d << yr, ur;
  return cl;
}

GangOfSeven gang_of_seven(const StateSpace& plant, const StateSpace& controller, const std::vector<double>& w_rad_s) {
  GangOfSeven g;
  g.w_rad_s = w_rad_s;
  for (double w : w_rad_s) {
    const Complex p = siso_response(plant, w);
    const ControllerResponse cc = controller_response(controller, w);
    const Complex c = -cc.cy;
    const Complex s = 1.0 / (1.0 + p * c);
    const Complex f = cc.cr / c;
    g.s.push_back(s);
    g.ps.push_back(p * s);
    g.cs.push_back(c * s);
    g.t.push_back(p * c * s);
    g.sf.push_back(s * f);
    g.csf.push_back(cc.cr * s);
    g.tf.push_back(p * cc.cr * s);
  }
  return g;
}

}  // namespace adrc_sim
