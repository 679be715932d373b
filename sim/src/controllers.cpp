// The controllers, each from its definition (never from the PIDF formulas
// for ADRC, never from ADRC for the PIDF).
#include "adrc_sim/controllers.hpp"

#include <cmath>
#include <stdexcept>

#include "adrc_sim/discretize.hpp"

namespace adrc_sim {
namespace {

void require_valid(const adrc::AdrcDesign& design) {
  if (adrc::validate(design) != adrc::Status::kOk) throw std::invalid_argument("ADRC design rejected by adrc::validate");
}

}  // namespace

AdrcParts adrc_parts(const adrc::AdrcDesign& design) {
  require_valid(design);
  const adrc::AdrcGains gains = adrc::adrc_gains(design);
  const Eigen::Index n = design.order;
  const Eigen::Index size = n + 1;  // [y, (y',) f]
  AdrcParts p;
  p.k_p = gains.k_p;
  p.b0 = design.b0;
  p.a = Eigen::MatrixXd::Zero(size, size);
  for (Eigen::Index i = 0; i + 1 < size; ++i) p.a(i, i + 1) = 1.0;
  p.b = Eigen::VectorXd::Zero(size);
  p.b(n - 1) = design.b0;
  p.c = Eigen::RowVectorXd::Zero(size);
  p.c(0) = 1.0;
  p.l.resize(size);
  for (Eigen::Index i = 0; i < size; ++i) p.l(i) = gains.observer_gains[static_cast<std::size_t>(i)];
  p.k.resize(size);
  if (n == 1) {
    p.k << gains.k_p, 1.0;
  } else {
    p.k << gains.k_p, gains.k_d, 1.0;
  }
  return p;
}

StateSpace adrc_continuous_observer_form(const adrc::AdrcDesign& design) {
  const AdrcParts p = adrc_parts(design);
  const Eigen::Index size = p.a.rows();
  StateSpace s;
  s.a = p.a - p.l * p.c;
  s.b = Eigen::MatrixXd::Zero(size, 3);
  s.b.col(1) = p.l;
  s.b.col(2) = p.b;
  s.c = -p.k / p.b0;
  s.d = Eigen::MatrixXd::Zero(1, 3);
  s.d(0, 0) = p.k_p / p.b0;
  return s;
}

StateSpace adrc_continuous(const adrc::AdrcDesign& design) {
  return close_applied_input(adrc_continuous_observer_form(design));
}

StateSpace adrc_discrete_observer_form(const adrc::AdrcDesign& design, double sample_period_s, int delay_samples) {
  // The model exists beyond the margin bound of adrc::validate(design, h)
  // (margins are computed past it), but not beyond the observer's wo h bound.
  require_valid(design);
  if (!std::isfinite(sample_period_s) || !(sample_period_s > 0.0) ||
      adrc::adrc_gains(design).wo_rad_s * sample_period_s > adrc::kMaxWoH) {
    throw std::invalid_argument("ADRC sample period not finite and > 0, or wo h > adrc::kMaxWoH");
  }
  if (delay_samples < 0 || delay_samples > 100000) throw std::invalid_argument("ADRC delay compensation not in 0 .. 1e5");
  const AdrcParts p = adrc_parts(design);
  const adrc::DiscreteObserver obs = adrc::discrete_observer(design, sample_period_s);
  const Eigen::Index size = p.a.rows();
  Eigen::VectorXd l(size);
  for (Eigen::Index i = 0; i < size; ++i) l(i) = obs.observer_gains[static_cast<std::size_t>(i)];
  // Exact ZOH of the model's integrator chain (with the disturbance state).
  const ZohMatrices z = zoh_matrices(p.a, p.b, sample_period_s);
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(size, size) - l * p.c;  // I - L C
  StateSpace s;
  s.sample_period_s = sample_period_s;
  s.a = z.phi * m;
  s.b = Eigen::MatrixXd::Zero(size, 3);
  s.b.col(1) = z.phi * l;
  s.b.col(2) = z.gam;
  s.c = -p.k * m / p.b0;
  s.d = Eigen::MatrixXd::Zero(1, 3);
  s.d(0, 0) = p.k_p / p.b0;
  s.d(0, 1) = -(p.k * l)(0) / p.b0;
  if (delay_samples == 0) return s;
  // The delay line [u(k-1), .., u(k-d)]: u_applied enters its first state,
  // its last drives the prediction instead of u_applied.
  const Eigen::Index d = delay_samples;
  StateSpace t;
  t.sample_period_s = sample_period_s;
  t.a = Eigen::MatrixXd::Zero(size + d, size + d);
  t.a.topLeftCorner(size, size) = s.a;
  t.a.block(0, size + d - 1, size, 1) = z.gam;
  for (Eigen::Index j = 1; j < d; ++j) t.a(size + j, size + j - 1) = 1.0;
  t.b = Eigen::MatrixXd::Zero(size + d, 3);
  t.b.topLeftCorner(size, 2) = s.b.leftCols(2);
  t.b(size, 2) = 1.0;
  t.c = Eigen::MatrixXd::Zero(1, size + d);
  t.c.leftCols(size) = s.c;
  t.d = s.d;
  return t;
}

StateSpace adrc_discrete(const adrc::AdrcDesign& design, double sample_period_s, int delay_samples) {
  return close_applied_input(adrc_discrete_observer_form(design, sample_period_s, delay_samples));
}

StateSpace pidf(const adrc::PidfGains& g, int order) {
  if (order != 1 && order != 2) throw std::invalid_argument("pidf: order must be 1 or 2");
  if (!(g.tf_s > 0.0)) throw std::invalid_argument("pidf: Tf must be > 0");
  StateSpace s;
  if (order == 1) {
    // x = [xi, xf]: xi' = r - xf, xf' = (y - xf)/Tf; u = kp b r - kp xf + ki xi - kd xf'.
    s.a.resize(2, 2);
    s.a << 0.0, -1.0,
           0.0, -1.0 / g.tf_s;
    s.b.resize(2, 2);
    s.b << 1.0, 0.0,
           0.0, 1.0 / g.tf_s;
    s.c.resize(1, 2);
    s.c << g.ki, -g.kp + g.kd / g.tf_s;
    s.d.resize(1, 2);
    s.d << g.kp * g.b, -g.kd / g.tf_s;
  } else {
    // x = [xi, yf, yf']: xi' = r - yf, yf'' = (y - yf - 2 d Tf yf') / Tf^2;
    // u = kp b r - kp yf + ki xi - kd yf'.
    const double t2 = g.tf_s * g.tf_s;
    s.a.resize(3, 3);
    s.a << 0.0, -1.0, 0.0,
           0.0, 0.0, 1.0,
           0.0, -1.0 / t2, -2.0 * g.d / g.tf_s;
    s.b.resize(3, 2);
    s.b << 1.0, 0.0,
           0.0, 0.0,
           0.0, 1.0 / t2;
    s.c.resize(1, 3);
    s.c << g.ki, -g.kp, -g.kd;
    s.d.resize(1, 2);
    s.d << g.kp * g.b, 0.0;
  }
  return s;
}

StateSpace pidf_equivalent(const adrc::AdrcDesign& design) {
  require_valid(design);
  return pidf(adrc::pidf_equivalent(design), design.order);
}

StateSpace pidf_exact_reference(const adrc::AdrcDesign& design) {
  require_valid(design);
  if (design.order != 1) throw std::invalid_argument("pidf_exact_reference: order 1 only");
  const adrc::PidfGains g = adrc::pidf_equivalent(design);
  const adrc::ReferencePathGains rp = adrc::exact_reference_path(design);
  const double tf = g.tf_s;
  // x = [xi, yf, rf]: xi' = rf - yf, yf' = (y - yf)/Tf, rf' = (r - rf)/Tf;
  // u = ki xi - kp yf + kpr rf + kdr rf'.
  StateSpace s;
  s.a.resize(3, 3);
  s.a << 0.0, -1.0, 1.0,
         0.0, -1.0 / tf, 0.0,
         0.0, 0.0, -1.0 / tf;
  s.b.resize(3, 2);
  s.b << 0.0, 0.0,
         0.0, 1.0 / tf,
         1.0 / tf, 0.0;
  s.c.resize(1, 3);
  s.c << g.ki, -g.kp, rp.kpr - rp.kdr / tf;
  s.d.resize(1, 2);
  s.d << rp.kdr / tf, 0.0;
  return s;
}

StateSpace suggested_pi() { return error_feedback(transfer_function({3.85, 3.85}, {1.0, 0.0})); }

StateSpace suggested_pid() {
  return error_feedback(transfer_function({0.6, 1.2, 0.6}, {0.2, 1.0, 0.0}));
}

}  // namespace adrc_sim
