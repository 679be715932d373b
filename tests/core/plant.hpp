// tests/core/plant.hpp: the paper's plants K/(T s + 1) and
// K/(T^2 s^2 + 2 D T s + 1), discretised exactly by ZOH, for closed-loop
// unit tests that need no reference-model library.
#pragma once

#include "adrc/discretization.hpp"

namespace adrc::test {

/// Plant of order 1 or 2 with output y; advance(u) holds u for one period.
struct Plant {
  Plant(int order, double gain, double time_constant_s, double damping, double h_s)
      : order_(order), gain_(gain) {
    if (order == 1) {
      const auto f = discretize_first_order(time_constant_s, h_s);
      ad_[0][0] = f.a;
      bd_[0] = f.b;
    } else {
      const auto f = discretize_second_order(time_constant_s, damping, h_s);
      ad_ = f.ad;
      bd_ = f.bd;
    }
  }
  [[nodiscard]] double y() const { return gain_ * x_[0]; }
  double advance(double u) {
    const double x0 = ad_[0][0] * x_[0] + ad_[0][1] * x_[1] + bd_[0] * u;
    const double x1 = ad_[1][0] * x_[0] + ad_[1][1] * x_[1] + bd_[1] * u;
    x_ = {x0, order_ == 1 ? 0.0 : x1};
    return y();
  }

 private:
  int order_;
  double gain_;
  std::array<std::array<double, 2>, 2> ad_{};
  std::array<double, 2> bd_{};
  std::array<double, 2> x_{};
};

}  // namespace adrc::test
