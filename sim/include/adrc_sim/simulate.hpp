// adrc_sim/simulate.hpp: time simulation with the tick semantics of
// tests/golden/README.md, and the exact sampled response of a continuous loop.
//
// Discrete loop, tick k at t = k h (all states zero at k = 0):
//   1. y(k) = plant output at t;
//   2. u(k) = controller.step(r(k), y(k)), clamped to [umin, umax];
//   3. the controller is told the clamped u (its observer sees it next tick),
//      if it has the hook `void applied(double u)`;
//   4. the clamped u is held over [t, t + h): exact ZOH step of the plant.
// The recorded u is the clamped one.
//
// A controller is any type with `double step(double r, double y)`; the hook
// `applied` is optional. The runtime controllers (e.g. adrc::Adrc<double, 1>,
// whose step() returns the already limited command) fit as they are.
// Host-only reference code.
#pragma once

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "adrc_sim/discretize.hpp"
#include "adrc_sim/state_space.hpp"

namespace adrc_sim {

/// Output limits applied by the simulation loop; infinite means no limit.
struct Limits {
  double umin = -std::numeric_limits<double>::infinity();
  double umax = std::numeric_limits<double>::infinity();
};

/// One row per tick or sample time.
struct Trajectory {
  std::vector<double> t, r, y, u;
};

/// A discrete state-space controller stepped tick by tick. Inputs [r, y] or
/// [r, y, u_applied]; with the third input the state update uses the applied
/// (clamped) command reported through applied(), else the computed one.
/// The output must not depend on u_applied (D's third column zero).
class LinearController {
 public:
  explicit LinearController(StateSpace discrete_controller);

  /// u(k) from r(k), y(k); first advances the state by the previous tick.
  double step(double r, double y);
  /// The command actually applied at the tick just computed.
  void applied(double u_applied) { u_applied_ = u_applied; }
  /// Back to the zero state.
  void reset();

 private:
  StateSpace sys_;
  Eigen::VectorXd x_;
  Eigen::VectorXd v_;  // inputs of the last tick
  double u_applied_ = 0.0;
  bool pending_ = false;
};

namespace internal {
template <class T, class = void>
struct HasAppliedHook : std::false_type {};
template <class T>
struct HasAppliedHook<T, std::void_t<decltype(std::declval<T&>().applied(0.0))>> : std::true_type {};

// Discrete plant for sample period h: a continuous plant is discretised
// exactly (ZOH); a discrete one must have the same h.
StateSpace discrete_plant(const StateSpace& plant, double sample_period_s);
}  // namespace internal

/// Simulates ticks k = 0 .. reference.size() - 1 of controller and plant
/// (continuous, discretised exactly by ZOH; or discrete with the same h).
/// The plant must be strictly proper (D = 0): y(k) is known before u(k).
template <class Controller>
Trajectory simulate_discrete(Controller& controller, const StateSpace& plant, double sample_period_s,
                             const std::vector<double>& reference, Limits limits = {}) {
  const StateSpace p = internal::discrete_plant(plant, sample_period_s);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.states());
  Trajectory out;
  const std::size_t n = reference.size();
  out.t.reserve(n);
  out.r.reserve(n);
  out.y.reserve(n);
  out.u.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = reference[k];
    const double y = (p.c * x)(0);
    double u = controller.step(r, y);
    if (u > limits.umax) u = limits.umax;
    if (u < limits.umin) u = limits.umin;
    if constexpr (internal::HasAppliedHook<Controller>::value) controller.applied(u);
    out.t.push_back(static_cast<double>(k) * sample_period_s);
    out.r.push_back(r);
    out.y.push_back(y);
    out.u.push_back(u);
    x = p.a * x + p.b.col(0) * u;
  }
  return out;
}

/// The same with a constant reference r over `ticks` ticks.
template <class Controller>
Trajectory simulate_discrete(Controller& controller, const StateSpace& plant, double sample_period_s,
                             std::size_t ticks, double r, Limits limits = {}) {
  return simulate_discrete(controller, plant, sample_period_s, std::vector<double>(ticks, r), limits);
}

/// Step response of a continuous closed loop r -> [y; u] (see close_loop),
/// zero initial state, r constant from t = 0, sampled exactly at the given
/// times t >= 0: x(t) = int_0^t e^(A s) ds B r from the exponential of the
/// augmented matrix. Returns t, r, y (output 0) and u (output 1).
[[nodiscard]] Trajectory simulate_continuous_step(const StateSpace& closed_loop, const std::vector<double>& times_s,
                                                  double r);

}  // namespace adrc_sim
