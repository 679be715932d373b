// ADRC (built from its observer and control law) against the PIDF (built from
// its PI/PID law and measurement filter): the y path is identical, the r path
// agrees at both ends of the frequency axis, and for order 1 the exact
// reference path agrees everywhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdio>
#include <vector>

#include "adrc/tuning.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/state_space.hpp"
#include "sim_test_util.hpp"

namespace {

using adrc_sim::Complex;
using adrc_sim::controller_response;
using adrc_sim_test::describe;
using adrc_sim_test::rel_err;

// 200 log-spaced frequencies from three decades below wc to three above wo.
std::vector<double> grid_for(const adrc::AdrcDesign& d) {
  const adrc::AdrcGains g = adrc::adrc_gains(d);
  return adrc_sim::logspace(1e-3 * g.wc_rad_s, 1e3 * g.wo_rad_s, 200);
}

TEST(SimEquivalence, AdrcMeasurementPathEqualsPidf) {
  double worst = 0.0;
  for (const adrc::AdrcDesign& d : adrc_sim_test::design_grid()) {
    const adrc_sim::StateSpace adrc = adrc_sim::adrc_continuous(d);
    const adrc_sim::StateSpace pidf = adrc_sim::pidf_equivalent(d);
    for (double w : grid_for(d)) {
      const double e = rel_err(controller_response(pidf, w).cy, controller_response(adrc, w).cy);
      worst = std::max(worst, e);
      ASSERT_LE(e, 1e-9) << describe(d) << ", w " << w;
    }
  }
  RecordProperty("worst_relative_error", adrc_sim_test::sci(worst));
  std::printf("worst relative error of Cy: %s\n", adrc_sim_test::sci(worst).c_str());
}

TEST(SimEquivalence, AdrcMatchesClosedFormTransferFunctions) {
  // Cr, Cy of formulas.md section 1 (as corrected there), evaluated directly.
  for (const adrc::AdrcDesign& d : adrc_sim_test::design_grid()) {
    const adrc_sim::StateSpace adrc = adrc_sim::adrc_continuous(d);
    const double g = d.observer_factor;
    const double t = d.settling_time_s;
    const double b0 = d.b0;
    for (double w : grid_for(d)) {
      const Complex s(0.0, w);
      Complex cr;
      Complex cy;
      if (d.order == 1) {
        const Complex den = b0 * t * t * s * (t * s + 8.0 * g + 4.0);
        cr = 4.0 * (t * s + 4.0 * g) * (t * s + 4.0 * g) / den;
        cy = -16.0 * g * (t * (g + 2.0) * s + 4.0 * g) / den;
      } else {
        const double q = 3.0 * g * g + 6.0 * g + 1.0;
        const Complex den = b0 * t * t * t * s * (t * t * s * s + (18.0 * g + 12.0) * t * s + 36.0 * q);
        cr = 36.0 * std::pow(t * s + 6.0 * g, 3) / den;
        cy = -216.0 * g *
             ((g * g + 6.0 * g + 3.0) * t * t * s * s + (12.0 * g * g + 18.0 * g) * t * s + 36.0 * g * g) / den;
      }
      const adrc_sim::ControllerResponse c = controller_response(adrc, w);
      ASSERT_LE(rel_err(c.cr, cr), 1e-9) << describe(d) << ", w " << w;
      ASSERT_LE(rel_err(c.cy, cy), 1e-9) << describe(d) << ", w " << w;
    }
  }
}

TEST(SimEquivalence, ReferencePathAgreesAtBothEnds) {
  for (const adrc::AdrcDesign& d : adrc_sim_test::design_grid()) {
    const adrc_sim::StateSpace adrc = adrc_sim::adrc_continuous(d);
    const adrc_sim::StateSpace pidf = adrc_sim::pidf_equivalent(d);
    const adrc::AdrcGains g = adrc::adrc_gains(d);
    for (double w : {1e-8 * g.wc_rad_s, 1e9 * g.wo_rad_s}) {
      EXPECT_LE(rel_err(controller_response(pidf, w).cr, controller_response(adrc, w).cr), 1e-6)
          << describe(d) << ", w " << w;
    }
    // The high-frequency limit is the direct feedthrough: KP/b0 on both sides.
    EXPECT_LE(rel_err(pidf.d(0, 0), adrc.d(0, 0)), 1e-12) << describe(d);
  }
}

TEST(SimEquivalence, ReferencePathDiffersAtMidFrequencies) {
  // The approximation is real: order 1, Tset 1, g 10 differs by > 10 % somewhere.
  const adrc::AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const adrc_sim::StateSpace adrc = adrc_sim::adrc_continuous(d);
  const adrc_sim::StateSpace pidf = adrc_sim::pidf_equivalent(d);
  double worst = 0.0;
  for (double w : adrc_sim::logspace(1e-2, 1e4, 600)) {
    worst = std::max(worst, rel_err(controller_response(pidf, w).cr, controller_response(adrc, w).cr));
  }
  EXPECT_GT(worst, 0.1);
}

TEST(SimEquivalence, Order1ExactReferencePathAgreesEverywhere) {
  for (const adrc::AdrcDesign& d : adrc_sim_test::design_grid()) {
    if (d.order != 1) continue;
    const adrc_sim::StateSpace adrc = adrc_sim::adrc_continuous(d);
    const adrc_sim::StateSpace exact = adrc_sim::pidf_exact_reference(d);
    for (double w : grid_for(d)) {
      const adrc_sim::ControllerResponse a = controller_response(adrc, w);
      const adrc_sim::ControllerResponse e = controller_response(exact, w);
      ASSERT_LE(rel_err(e.cr, a.cr), 1e-9) << describe(d) << ", w " << w;
      ASSERT_LE(rel_err(e.cy, a.cy), 1e-9) << describe(d) << ", w " << w;
    }
  }
}

}  // namespace
