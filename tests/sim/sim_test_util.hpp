// Helpers shared by the sim tests: relative errors and the design grid.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "adrc/tuning.hpp"

namespace adrc_sim_test {

/// |a - b| / |b| (|a - b| when b == 0).
inline double rel_err(std::complex<double> a, std::complex<double> b) {
  const double scale = std::abs(b);
  return scale == 0.0 ? std::abs(a - b) : std::abs(a - b) / scale;
}
inline double rel_err(double a, double b) {
  const double scale = std::abs(b);
  return scale == 0.0 ? std::abs(a - b) : std::abs(a - b) / scale;
}

/// Every combination of order {1, 2}, g {0.5, 2, 5, 10, 30},
/// settling time {0.1, 1, 10} s, b0 {0.5, 1, 4}.
inline std::vector<adrc::AdrcDesign> design_grid() {
  std::vector<adrc::AdrcDesign> designs;
  for (int order : {1, 2}) {
    for (double g : {0.5, 2.0, 5.0, 10.0, 30.0}) {
      for (double tset : {0.1, 1.0, 10.0}) {
        for (double b0 : {0.5, 1.0, 4.0})
          designs.push_back({order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{b0}});
      }
    }
  }
  return designs;
}

/// Records a measured worst error in the test's XML output and prints it.
inline std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

inline std::string describe(const adrc::AdrcDesign& d) {
  return "order " + std::to_string(d.order) + ", Tset " + std::to_string(d.settling_time_s) + ", g " +
         std::to_string(d.observer_factor) + ", b0 " + std::to_string(d.b0);
}

}  // namespace adrc_sim_test
