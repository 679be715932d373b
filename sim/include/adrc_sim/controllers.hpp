// adrc_sim/controllers.hpp: the controllers as two-input state-space systems
// [r, y] -> u (u = Cr r + Cy y), each built from its own definition:
// ADRC from the extended state observer and its control law, the PIDF from its
// PI/PID law with the measurement filter, the paper's comparison controllers
// from their transfer functions. Host-only reference code, double precision.
#pragma once

#include "adrc/tuning.hpp"
#include "adrc_sim/state_space.hpp"

namespace adrc_sim {

/// The pieces of linear ADRC of order n = 1 or 2 (docs/theory.md, section 1):
/// ESO matrices A (shift, (n+1) x (n+1)), B = b0 e_n, C = e_1, the continuous
/// gain L (from adrc::adrc_gains), and the control law
/// u = (KP r - K xh) / b0 with K = [KP, 1] (order 1) or [KP, KD, 1] (order 2).
struct AdrcParts {
  Eigen::MatrixXd a;   ///< shift matrix, ones on the superdiagonal
  Eigen::VectorXd b;   ///< b0 e_n
  Eigen::RowVectorXd c;///< e_1^T
  Eigen::VectorXd l;   ///< observer gain
  Eigen::RowVectorXd k;///< state feedback of the control law (before / b0)
  double k_p = 0.0;
  double b0 = 1.0;
};
[[nodiscard]] AdrcParts adrc_parts(const adrc::AdrcDesign& design);

/// Continuous ADRC, observer form with inputs [r, y, u_applied]:
/// xh' = (A - L C) xh + B u_applied + L y, u = (KP r - K xh) / b0.
[[nodiscard]] StateSpace adrc_continuous_observer_form(const adrc::AdrcDesign& design);

/// Continuous ADRC [r, y] -> u: the observer form closed by u_applied = u.
[[nodiscard]] StateSpace adrc_continuous(const adrc::AdrcDesign& design);

/// Herbst's discrete ADRC (current observer, docs/theory.md section 5) for
/// sample period h, observer form with inputs [r, y, u_applied]. The state is
/// the prediction xp(k) = Phi xh(k-1) + Gam u_applied(k-1); per tick
/// xh(k) = (I - L C) xp(k) + L y(k), u(k) = (KP r(k) - K xh(k)) / b0,
/// xp(k+1) = Phi xh(k) + Gam u_applied(k). Phi, Gam: exact ZOH of the
/// integrator chain; L from adrc::discrete_observer.
///
/// With delay compensation d > 0 (the delay-aware ADRC) the prediction is
/// driven by the command of d ticks before: xp(k+1) = Phi xh(k) +
/// Gam u_applied(k-d), the d past commands held in d more states
/// [u(k-1), .., u(k-d)] after the observer's.
[[nodiscard]] StateSpace adrc_discrete_observer_form(const adrc::AdrcDesign& design, double sample_period_s,
                                                     int delay_samples = 0);

/// Discrete ADRC [r, y] -> u (no limit active): the observer form closed.
[[nodiscard]] StateSpace adrc_discrete(const adrc::AdrcDesign& design, double sample_period_s, int delay_samples = 0);

/// The PIDF u = kp (b r - yf) + ki int(r - yf) - kd yf' with
/// yf = y / (Tf s + 1) (order 1; d unused) or
/// yf = y / (Tf^2 s^2 + 2 d Tf s + 1) (order 2). States [int(r - yf), yf(, yf')].
/// Throws std::invalid_argument for another order or Tf <= 0.
[[nodiscard]] StateSpace pidf(const adrc::PidfGains& gains, int order);

/// pidf(adrc::pidf_equivalent(design), design.order).
[[nodiscard]] StateSpace pidf_equivalent(const adrc::AdrcDesign& design);

/// Order 1 only: the PI with the exact reference path of ADRC,
/// Cr = (kpr + ki/s + kdr s) / (Tf s + 1), Cy = -(kp + ki/s) / (Tf s + 1),
/// with kpr, kdr from adrc::exact_reference_path. States [int(rf - yf), yf, rf].
[[nodiscard]] StateSpace pidf_exact_reference(const adrc::AdrcDesign& design);

/// The paper's comparison controllers, acting on e = r - y (F = 1):
/// suggested PI C(s) = 3.85 (1 + 1/s); suggested PID
/// C(s) = 0.6 (1 + s)^2 / (s (1 + 0.2 s)).
[[nodiscard]] StateSpace suggested_pi();
[[nodiscard]] StateSpace suggested_pid();

}  // namespace adrc_sim
