// The building blocks of adrc::sim: state space and frequency response, ZOH,
// transfer-function realisations, the controllers against their own
// transfer functions, the loop interconnection, the gang of seven and the
// tick loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

#include "adrc/tuning.hpp"
#include "adrc_sim/closed_loop.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/discretize.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "adrc_sim/state_space.hpp"
#include "sim_test_util.hpp"

namespace {

using adrc_sim::Complex;
using adrc_sim::StateSpace;
using adrc_sim_test::rel_err;

const Complex kJ(0.0, 1.0);

TEST(SimStateSpace, ZohOfIntegratorChainIsClosedForm) {
  // formulas.md section 5, for the ESO model with its disturbance state.
  for (int order : {1, 2}) {
    for (double h : {1e-4, 1e-3, 0.01, 0.5}) {
      const adrc_sim::AdrcParts p =
          adrc_sim::adrc_parts({order, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{3.0}});
      const adrc_sim::ZohMatrices z = adrc_sim::zoh_matrices(p.a, p.b, h);
      Eigen::MatrixXd phi;
      Eigen::VectorXd gam;
      if (order == 1) {
        phi.resize(2, 2);
        phi << 1.0, h, 0.0, 1.0;
        gam.resize(2);
        gam << 3.0 * h, 0.0;
      } else {
        phi.resize(3, 3);
        phi << 1.0, h, h * h / 2.0, 0.0, 1.0, h, 0.0, 0.0, 1.0;
        gam.resize(3);
        gam << 3.0 * h * h / 2.0, 3.0 * h, 0.0;
      }
      EXPECT_LE((z.phi - phi).norm(), 1e-15) << order << " " << h;
      EXPECT_LE((z.gam - gam).norm(), 1e-15 * gam.norm()) << order << " " << h;
    }
  }
}

TEST(SimStateSpace, ZohOfFirstOrderPlantIsExact) {
  const double k = 2.5;
  const double t = 0.7;
  for (double h : {1e-3, 0.1, 2.0}) {
    const StateSpace d = adrc_sim::zoh(adrc_sim::first_order_plant(k, t), h);
    EXPECT_NEAR(d.a(0, 0), std::exp(-h / t), 1e-15);
    EXPECT_NEAR(d.b(0, 0), -k * std::expm1(-h / t), 1e-15);
    EXPECT_EQ(d.sample_period_s, h);
  }
}

TEST(SimStateSpace, PlantsHaveTheirTransferFunctions) {
  const StateSpace p1 = adrc_sim::first_order_plant(2.0, 0.5);
  const StateSpace p2 = adrc_sim::second_order_plant(3.0, 0.4, 0.3);
  for (double w : adrc_sim::logspace(1e-3, 1e3, 50)) {
    const Complex s = kJ * w;
    EXPECT_LE(rel_err(adrc_sim::siso_response(p1, w), 2.0 / (0.5 * s + 1.0)), 1e-13);
    EXPECT_LE(rel_err(adrc_sim::siso_response(p2, w), 3.0 / (0.16 * s * s + 2.0 * 0.3 * 0.4 * s + 1.0)), 1e-13);
  }
}

TEST(SimStateSpace, ComparisonControllersHaveTheirTransferFunctions) {
  const StateSpace pi = adrc_sim::suggested_pi();
  const StateSpace pid = adrc_sim::suggested_pid();
  for (double w : adrc_sim::logspace(1e-3, 1e4, 80)) {
    const Complex s = kJ * w;
    const Complex c_pi = 3.85 * (1.0 + 1.0 / s);
    const Complex c_pid = 0.6 * (1.0 + s) * (1.0 + s) / (s * (1.0 + 0.2 * s));
    const adrc_sim::ControllerResponse a = adrc_sim::controller_response(pi, w);
    const adrc_sim::ControllerResponse b = adrc_sim::controller_response(pid, w);
    EXPECT_LE(rel_err(a.cr, c_pi), 1e-13);
    EXPECT_LE(rel_err(a.cy, -c_pi), 1e-13);
    EXPECT_LE(rel_err(b.cr, c_pid), 1e-12);
    EXPECT_LE(rel_err(b.cy, -c_pid), 1e-12);
  }
}

TEST(SimStateSpace, PidfHasItsTransferFunction) {
  // Cr = kp b + ki/s, Cy = -(kp + ki/s + kd s) / filter(s).
  for (int order : {1, 2}) {
    const adrc::PidfGains g =
        adrc::pidf_equivalent({order, adrc::Seconds{2.0}, adrc::ObserverFactor{7.0}, adrc::InputGain{0.8}});
    const StateSpace c = adrc_sim::pidf(g, order);
    for (double w : adrc_sim::logspace(1e-3, 1e4, 80)) {
      const Complex s = kJ * w;
      const Complex filter = order == 1 ? g.tf_s * s + 1.0 : g.tf_s * g.tf_s * s * s + 2.0 * g.d * g.tf_s * s + 1.0;
      const adrc_sim::ControllerResponse r = adrc_sim::controller_response(c, w);
      EXPECT_LE(rel_err(r.cr, g.kp * g.b + g.ki / s), 1e-12) << order << " " << w;
      EXPECT_LE(rel_err(r.cy, -(g.kp + g.ki / s + g.kd * s) / filter), 1e-12) << order << " " << w;
    }
  }
}

TEST(SimStateSpace, DiscreteAdrcOrder1IsTheDiscretePiOfFormulasSection6) {
  // formulas.md section 6: evaluated at z = exp(j w h) by the discrete response.
  for (double h : {1e-3, 0.01, 0.1}) {
    const adrc::AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{2.0}};
    if (adrc::validate(d, adrc::Seconds{h}) != adrc::Status::kOk) continue;
    const double kp = adrc::adrc_gains(d).k_p;
    const double beta = adrc::discrete_observer(d, h).beta;
    const double b0 = d.b0;
    const double p = beta * beta * (1.0 - kp * h);
    const double kpd = (1.0 - beta) * (1.0 - beta + 2.0 * beta * kp * h) / (b0 * h * (1.0 - p));
    const double kid = kp * (1.0 - beta) * (1.0 - beta) / (b0 * h * (1.0 - p));
    const StateSpace c = adrc_sim::adrc_discrete(d, h);
    for (double w : adrc_sim::logspace(1e-3, 0.999 * 3.141592653589793 / h, 100)) {
      const Complex z = std::exp(kJ * (w * h));
      const Complex f = (1.0 - p) / (1.0 - p / z);
      const Complex cy = -f * (kpd + kid * h / (1.0 - 1.0 / z));
      const Complex cr = kp * (z - beta) * (z - beta) / (b0 * (z - 1.0) * (z - p));
      const adrc_sim::ControllerResponse r = adrc_sim::controller_response(c, w);
      EXPECT_LE(rel_err(r.cy, cy), 1e-9) << "h " << h << ", w " << w;
      EXPECT_LE(rel_err(r.cr, cr), 1e-9) << "h " << h << ", w " << w;
    }
  }
}

TEST(SimStateSpace, DiscreteAdrcTendsToContinuousAsHShrinks) {
  for (int order : {1, 2}) {
    const adrc::AdrcDesign d{order, adrc::Seconds{1.0}, adrc::ObserverFactor{5.0}, adrc::InputGain{1.0}};
    const StateSpace cont = adrc_sim::adrc_continuous(d);
    double previous = 1.0;
    for (double h : {1e-3, 1e-4, 1e-5}) {
      const StateSpace disc = adrc_sim::adrc_discrete(d, h);
      double worst = 0.0;
      for (double w : adrc_sim::logspace(0.1, 100.0, 40)) {
        worst = std::max(worst, rel_err(adrc_sim::controller_response(disc, w).cy,
                                        adrc_sim::controller_response(cont, w).cy));
      }
      EXPECT_LT(worst, previous / 5.0) << "order " << order << ", h " << h;  // first order in h
      previous = worst;
    }
    EXPECT_LT(previous, 1e-3);
  }
}

TEST(SimClosedLoop, InterconnectionGivesTheGangOfSeven) {
  const StateSpace plant = adrc_sim::second_order_plant(2.0, 0.5, 0.7);
  const StateSpace ctrl =
      adrc_sim::adrc_continuous({2, adrc::Seconds{3.0}, adrc::ObserverFactor{8.0}, adrc::InputGain{8.0}});
  const StateSpace loop = adrc_sim::close_loop(ctrl, plant);
  const std::vector<double> w = adrc_sim::logspace(1e-2, 1e3, 60);
  const adrc_sim::GangOfSeven g = adrc_sim::gang_of_seven(plant, ctrl, w);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Eigen::MatrixXcd r = adrc_sim::frequency_response(loop, w[i]);
    EXPECT_LE(rel_err(r(0, 0), g.tf[i]), 1e-9) << w[i];   // r -> y
    EXPECT_LE(rel_err(r(1, 0), g.csf[i]), 1e-9) << w[i];  // r -> u
    EXPECT_LE(std::abs(g.s[i] + g.t[i] - 1.0), 1e-12);
    EXPECT_LE(rel_err(g.sf[i] + g.tf[i], g.sf[i] / g.s[i]), 1e-9);  // SF + TF = F
  }
}

TEST(SimClosedLoop, ComparisonControllersHaveUnitPrefilter) {
  const StateSpace plant = adrc_sim::first_order_plant(1.0, 1.0);
  const std::vector<double> w = adrc_sim::logspace(1e-2, 1e2, 30);
  for (const StateSpace& c : {adrc_sim::suggested_pi(), adrc_sim::suggested_pid()}) {
    const adrc_sim::GangOfSeven g = adrc_sim::gang_of_seven(plant, c, w);
    for (std::size_t i = 0; i < w.size(); ++i) {
      EXPECT_LE(rel_err(g.sf[i], g.s[i]), 1e-14);
      EXPECT_LE(rel_err(g.tf[i], g.t[i]), 1e-14);
      EXPECT_LE(rel_err(g.csf[i], g.cs[i]), 1e-14);
    }
  }
}

double largest_real_part(const StateSpace& loop) {
  const Eigen::VectorXcd ev = adrc_sim::eigenvalues(loop.a);
  double m = -1e300;
  for (Eigen::Index i = 0; i < ev.size(); ++i) m = std::max(m, ev(i).real());
  return m;
}

TEST(SimClosedLoop, SecondOrderTSweepHasTheRobustnessLimitOfFormulas) {
  // formulas.md section 4: with the second-order plant, T = 0.1, 0.2, 0.3 give
  // an unstable loop (largest real parts about +13.4 and +4.5 for the first
  // two), T = 0.5 and the nominal T = 1 a stable one.
  const StateSpace ctrl =
      adrc_sim::adrc_continuous({2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}});
  const auto re = [&](double t) { return largest_real_part(adrc_sim::close_loop(ctrl, adrc_sim::second_order_plant(1.0, t, 1.0))); };
  std::printf("largest real part: T 0.1 %.3f, 0.2 %.3f, 0.3 %.3f, 0.5 %.3f, 1 %.3f\n", re(0.1), re(0.2), re(0.3),
              re(0.5), re(1.0));
  EXPECT_NEAR(re(0.1), 13.4, 0.05);
  EXPECT_NEAR(re(0.2), 4.5, 0.05);
  EXPECT_GT(re(0.3), 0.0);
  EXPECT_LT(re(0.5), 0.0);
  EXPECT_LT(re(1.0), 0.0);
}

TEST(SimSimulate, ContinuousStepSettlesAtTheReference) {
  for (int order : {1, 2}) {
    const adrc::AdrcDesign d{order, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
    const StateSpace plant = order == 1 ? adrc_sim::first_order_plant(1.0, 1.0) : adrc_sim::second_order_plant(1.0, 1.0, 1.0);
    const StateSpace loop = adrc_sim::close_loop(adrc_sim::adrc_continuous(d), plant);
    const adrc_sim::Trajectory t = adrc_sim::simulate_continuous_step(loop, {0.0, 1.0, 20.0}, 2.0);
    EXPECT_EQ(t.y[0], 0.0);
    EXPECT_NEAR(t.u[0], 2.0 * adrc::adrc_gains(d).k_p / d.b0, 1e-12);  // u(0) = KP r / b0
    EXPECT_NEAR(t.y[1], 2.0, 0.2);     // near the reference at the settling time
    EXPECT_NEAR(t.y[2], 2.0, 1e-9);    // integral action: no offset
  }
}

TEST(SimSimulate, DiscreteLoopMatchesContinuousForSmallH) {
  const adrc::AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const StateSpace plant = adrc_sim::first_order_plant(1.0, 1.0);
  const double h = 1e-4;
  adrc_sim::LinearController c(adrc_sim::adrc_discrete(d, h));
  const adrc_sim::Trajectory disc = adrc_sim::simulate_discrete(c, plant, h, 10001, 1.0);
  const adrc_sim::Trajectory cont = adrc_sim::simulate_continuous_step(
      adrc_sim::close_loop(adrc_sim::adrc_continuous(d), plant), {0.25, 0.5, 1.0}, 1.0);
  EXPECT_NEAR(disc.y[2500], cont.y[0], 2e-3);
  EXPECT_NEAR(disc.y[5000], cont.y[1], 2e-3);
  EXPECT_NEAR(disc.y[10000], cont.y[2], 2e-3);
}

TEST(SimSimulate, ObserverFormWithoutLimitsEqualsClosedForm) {
  const adrc::AdrcDesign d{2, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const StateSpace plant = adrc_sim::second_order_plant(1.0, 0.5, 0.8);
  const double h = 0.01;
  adrc_sim::LinearController observer_form(adrc_sim::adrc_discrete_observer_form(d, h));
  adrc_sim::LinearController closed(adrc_sim::adrc_discrete(d, h));
  const adrc_sim::Trajectory a = adrc_sim::simulate_discrete(observer_form, plant, h, 500, 1.0);
  const adrc_sim::Trajectory b = adrc_sim::simulate_discrete(closed, plant, h, 500, 1.0);
  for (std::size_t k = 0; k < a.u.size(); ++k) {
    ASSERT_NEAR(a.u[k], b.u[k], 1e-10) << k;
    ASSERT_NEAR(a.y[k], b.y[k], 1e-12) << k;
  }
}

TEST(SimSimulate, LimitedCommandReachesTheObserver) {
  // With limits, the observer form (windup protection) and the closed form
  // (which feeds back the unlimited u) must differ, and only the first
  // recovers without overshoot beyond what windup causes.
  const adrc::AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const StateSpace plant = adrc_sim::first_order_plant(1.0, 1.0);
  const double h = 1e-3;
  const adrc_sim::Limits limits{-1.5, 1.5};
  adrc_sim::LinearController protected_c(adrc_sim::adrc_discrete_observer_form(d, h));
  adrc_sim::LinearController naive(adrc_sim::adrc_discrete(d, h));
  const adrc_sim::Trajectory a = adrc_sim::simulate_discrete(protected_c, plant, h, 3000, 1.0, limits);
  const adrc_sim::Trajectory b = adrc_sim::simulate_discrete(naive, plant, h, 3000, 1.0, limits);
  for (double u : a.u) ASSERT_LE(std::abs(u), 1.5);
  EXPECT_EQ(a.u[0], 1.5);
  const double overshoot_a = *std::max_element(a.y.begin(), a.y.end()) - 1.0;
  const double overshoot_b = *std::max_element(b.y.begin(), b.y.end()) - 1.0;
  EXPECT_LT(overshoot_a, overshoot_b);
}

// A controller with the hook, recording what the loop tells it.
struct Recorder {
  std::vector<double> computed, applied_u;
  double step(double r, double y) {
    computed.push_back(10.0 * (r - y));
    return computed.back();
  }
  void applied(double u) { applied_u.push_back(u); }
};

// A controller without the hook, as the runtime controllers are.
struct NoHook {
  int calls = 0;
  double step(double r, double y) {
    ++calls;
    return r - y;
  }
};

TEST(SimSimulate, TickLoopReportsTheClampedCommand) {
  Recorder rec;
  const adrc_sim::Trajectory t =
      adrc_sim::simulate_discrete(rec, adrc_sim::first_order_plant(1.0, 1.0), 0.1, 5, 1.0, {-2.0, 3.0});
  ASSERT_EQ(rec.applied_u.size(), 5U);
  EXPECT_EQ(rec.computed[0], 10.0);
  EXPECT_EQ(rec.applied_u[0], 3.0);
  EXPECT_EQ(t.u[0], 3.0);
  EXPECT_EQ(t.y[0], 0.0);
  EXPECT_NEAR(t.y[1], -3.0 * std::expm1(-0.1), 1e-15);  // u held over [0, h) by exact ZOH
  EXPECT_NEAR(t.t[4], 0.4, 1e-15);
  NoHook plain;
  const adrc_sim::Trajectory n = adrc_sim::simulate_discrete(plain, adrc_sim::first_order_plant(1.0, 1.0), 0.1, 7, 1.0);
  EXPECT_EQ(plain.calls, 7);
  EXPECT_EQ(n.u[0], 1.0);
}

TEST(SimStateSpace, RejectsMalformedSystems) {
  StateSpace bad = adrc_sim::first_order_plant(1.0, 1.0);
  bad.b = Eigen::MatrixXd::Zero(2, 1);
  EXPECT_THROW(adrc_sim::check_dimensions(bad), std::invalid_argument);
  EXPECT_THROW((void)adrc_sim::zoh(adrc_sim::first_order_plant(1.0, 1.0), 0.0), std::invalid_argument);
  EXPECT_THROW(
      (void)adrc_sim::adrc_continuous({3, adrc::Seconds{1.0}, adrc::ObserverFactor{1.0}, adrc::InputGain{1.0}}),
      std::invalid_argument);
  EXPECT_THROW(
      (void)adrc_sim::adrc_discrete({1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 0.5),
      std::invalid_argument);  // wc h = 2
  EXPECT_THROW(adrc_sim::LinearController(
                   adrc_sim::adrc_continuous({1, adrc::Seconds{1.0}, adrc::ObserverFactor{1.0}, adrc::InputGain{1.0}})),
               std::invalid_argument);
  EXPECT_THROW(
      (void)adrc_sim::pidf_exact_reference({2, adrc::Seconds{1.0}, adrc::ObserverFactor{1.0}, adrc::InputGain{1.0}}),
      std::invalid_argument);
}

}  // namespace
