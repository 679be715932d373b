// Herbst's current observer: the error dynamics e(k) = (I - L C) Phi e(k-1)
// have all poles at beta = exp(-wo h), for many designs and sample periods.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

#include "adrc/tuning.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/discretize.hpp"
#include "sim_test_util.hpp"

namespace {

using adrc_sim_test::describe;
using adrc_sim_test::sci;

// Characteristic polynomial det(z I - M) = z^n + c[1] z^(n-1) + ... + c[n]
// (Faddeev-LeVerrier), returned as c[0] = 1, c[1], ..., c[n].
std::vector<double> characteristic_polynomial(const Eigen::MatrixXd& m) {
  const Eigen::Index n = m.rows();
  std::vector<double> c(static_cast<std::size_t>(n) + 1, 0.0);
  c[0] = 1.0;
  Eigen::MatrixXd mk = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    mk = m * mk + c[static_cast<std::size_t>(k - 1)] * Eigen::MatrixXd::Identity(n, n);
    c[static_cast<std::size_t>(k)] = -(m * mk).trace() / static_cast<double>(k);
  }
  return c;
}

// Coefficients of (z - beta)^n, highest power first.
std::vector<double> repeated_root(double beta, int n) {
  std::vector<double> p{1.0};
  for (int i = 0; i < n; ++i) {
    std::vector<double> q(p.size() + 1, 0.0);
    for (std::size_t j = 0; j < p.size(); ++j) {
      q[j] += p[j];
      q[j + 1] -= beta * p[j];
    }
    p = q;
  }
  return p;
}

struct ErrorDynamics {
  Eigen::MatrixXd m;  // (I - L C) Phi
  double beta = 0.0;
};

ErrorDynamics error_dynamics(const adrc::AdrcDesign& d, double h) {
  const adrc_sim::AdrcParts p = adrc_sim::adrc_parts(d);
  const adrc::DiscreteObserver obs = adrc::discrete_observer(d, h);
  const Eigen::Index size = p.a.rows();
  Eigen::VectorXd l(size);
  for (Eigen::Index i = 0; i < size; ++i) l(i) = obs.observer_gains[static_cast<std::size_t>(i)];
  const adrc_sim::ZohMatrices z = adrc_sim::zoh_matrices(p.a, p.b, h);
  return {(Eigen::MatrixXd::Identity(size, size) - l * p.c) * z.phi, obs.beta};
}

// Sample periods from the largest validate() accepts down by four decades.
std::vector<double> periods_for(const adrc::AdrcDesign& d) {
  const double h_max = adrc::max_sample_period_s(d);
  std::vector<double> hs;
  for (double f : {1.0, 0.5, 0.2, 0.1, 1e-2, 1e-3, 1e-4}) {
    const double h = f * h_max * (1.0 - 1e-15);
    if (adrc::validate(d, adrc::Seconds{h}) == adrc::Status::kOk) hs.push_back(h);
  }
  return hs;
}

TEST(SimDiscreteObserver, CharacteristicPolynomialIsRepeatedBeta) {
  double worst = 0.0;
  int checked = 0;
  for (const adrc::AdrcDesign& d : adrc_sim_test::design_grid()) {
    for (double h : periods_for(d)) {
      const ErrorDynamics e = error_dynamics(d, h);
      const std::vector<double> got = characteristic_polynomial(e.m);
      const std::vector<double> want = repeated_root(e.beta, d.order + 1);
      ASSERT_EQ(got.size(), want.size());
      // Coefficients are O(1) (binomials times powers of beta in (0, 1)).
      for (std::size_t i = 0; i < got.size(); ++i) {
        worst = std::max(worst, std::abs(got[i] - want[i]));
        EXPECT_NEAR(got[i], want[i], 1e-12) << describe(d) << ", h " << h << ", coefficient " << i;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
  RecordProperty("worst_abs_coefficient_error", sci(worst));
  std::printf("%d designs x periods, worst coefficient error %s\n", checked, sci(worst).c_str());
}

TEST(SimDiscreteObserver, EigenvaluesAreBeta) {
  // A root of multiplicity m moves by about (eps)^(1/m) under rounding:
  // ~1e-8 for the double root (order 1), ~1e-5 for the triple root (order 2).
  // The eigenvalues are computed in the scaled coordinates x_i h^i (diagonal
  // similarity D^-1 M D, D = diag(1, 1/h, 1/h^2)), where all entries are O(1);
  // without it the entries span 1 .. 1/h^2 and the solver's error grows.
  double worst[2] = {0.0, 0.0};
  for (const adrc::AdrcDesign& d : adrc_sim_test::design_grid()) {
    for (double h : periods_for(d)) {
      const ErrorDynamics e = error_dynamics(d, h);
      const Eigen::Index size = e.m.rows();
      Eigen::VectorXd scale(size);
      for (Eigen::Index i = 0; i < size; ++i) scale(i) = std::pow(h, -static_cast<double>(i));
      const Eigen::MatrixXd scaled = scale.cwiseInverse().asDiagonal() * e.m * scale.asDiagonal();
      const Eigen::VectorXcd ev = adrc_sim::eigenvalues(scaled);
      const double tol = d.order == 1 ? 1e-6 : 1e-4;
      for (Eigen::Index i = 0; i < ev.size(); ++i) {
        const double err = std::abs(ev(i) - std::complex<double>(e.beta, 0.0));
        worst[d.order - 1] = std::max(worst[d.order - 1], err);
        EXPECT_LE(err, tol) << describe(d) << ", h " << h;
      }
    }
  }
  std::printf("worst |lambda - beta|: order 1 %s, order 2 %s\n", sci(worst[0]).c_str(), sci(worst[1]).c_str());
}

TEST(SimDiscreteObserver, ErrorDecaysToZeroInTheLoop) {
  // The observer form of the discrete ADRC on its own model: the estimate of
  // a constant disturbance converges (end-to-end check of the current observer).
  const adrc::AdrcDesign d{2, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{2.0}};
  const double h = 0.01;
  const ErrorDynamics e = error_dynamics(d, h);
  Eigen::VectorXd err = Eigen::VectorXd::Ones(3);
  for (int k = 0; k < 200; ++k) err = e.m * err;
  EXPECT_LT(err.norm(), 1e-12);
}

}  // namespace
