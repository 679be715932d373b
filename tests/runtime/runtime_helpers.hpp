// tests/runtime/runtime_helpers.hpp: the paper's experiments and adaptors
// that let adrc_sim::simulate_discrete drive the runtime controllers.
#pragma once

#include <cmath>
#include <vector>

#include "adrc/fixed_point.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"
#include "adrc_sim/plants.hpp"

namespace adrc::test {

/// One closed-loop experiment: design, plant, step, duration.
struct Experiment {
  AdrcDesign design;
  int plant_order = 1;
  double gain = 1.0;
  double time_constant_s = 1.0;
  double damping = 1.0;
  double duration_s = 2.0;
  double r = 1.0;
};

inline adrc_sim::StateSpace plant_of(const Experiment& e) {
  return e.plant_order == 1 ? adrc_sim::first_order_plant(e.gain, e.time_constant_s)
                            : adrc_sim::second_order_plant(e.gain, e.time_constant_s, e.damping);
}

/// The paper's K and T sweeps (docs/theory.md, experiments), the closed-loop
/// stable cases only: order 2 with T in {0.1, 0.2} is unstable. The nominal
/// plant (K = T = 1) appears once per order.
inline std::vector<Experiment> paper_sweeps() {
  std::vector<Experiment> out;
  const double o1[] = {0.1, 0.2, 0.5, 1, 2, 5, 10};
  const double o2[] = {0.1, 0.2, 0.5, 1, 2, 5};
  for (double v : o1) {
    out.push_back({AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 1, v, 1.0, 1.0,
                   2.0, 1.0});
    if (v != 1.0)
      out.push_back({AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 1, 1.0, v,
                     1.0, 2.0, 1.0});
  }
  for (double v : o2) {
    out.push_back({AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 2, v, 1.0, 1.0,
                   15.0, 1.0});
    if (v >= 0.5 && v != 1.0)
      out.push_back({AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 2, 1.0, v,
                     1.0, 15.0, 1.0});
  }
  return out;
}

/// Float controller seen by the double-precision simulation.
template <typename Ctrl>
struct FloatAdaptor {
  Ctrl* ctrl;
  double step(double r, double y) { return static_cast<double>(ctrl->step(static_cast<float>(r), static_cast<float>(y))); }
};

/// Q15 controller: y and r quantised with round to nearest, u converted back.
template <typename Ctrl>
struct Q15Adaptor {
  Ctrl* ctrl;
  Q15Scaling scaling;
  double step(double r, double y) {
    const Q15 rq = Q15::from_double(r / scaling.y_full_scale);
    const Q15 yq = Q15::from_double(y / scaling.y_full_scale);
    return ctrl->step(rq, yq).to_double() * scaling.u_full_scale;
  }
};

inline double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::fmax(m, std::fabs(x));
  return m;
}

inline double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) m = std::fmax(m, std::fabs(a[i] - b[i]));
  return m;
}

}  // namespace adrc::test
