// The exact discrete PI (order 1) against the discrete ADRC: the same
// command, tick by tick, to 1e-12 relative in double over 10,000 ticks, for
// h from 1e-4 to 0.1 times the settling time: with r = 0 and an arbitrary
// measurement, with reference steps in closed loop, and with output limits
// active (the saturated responses are identical too).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"

namespace {

constexpr adrc::AdrcDesign kDesign{1, 1.0, 10.0, 1.0};
const double kPeriods[] = {1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1};
constexpr int kTicks = 10000;

double worst_relative(const std::vector<double>& a, const std::vector<double>& b) {
  return adrc::test::max_abs_diff(a, b) / std::fmax(adrc::test::max_abs(a), 1e-300);
}

TEST(PidfExact, MeasurementResponseEqualsAdrc) {
  for (double h : kPeriods) {
    adrc::Adrc1d adrc;
    adrc::PidfExact1<double> pi;
    ASSERT_EQ(adrc.configure(kDesign, h), adrc::Status::kOk);
    ASSERT_EQ(pi.configure(kDesign, h), adrc::Status::kOk);
    std::vector<double> ua, up;
    for (int k = 0; k < kTicks; ++k) {  // r = 0, y an arbitrary signal
      const double y = std::sin(0.37 * k) + 0.3 * std::cos(0.011 * k) + ((k * 7919) % 13) / 13.0;
      ua.push_back(adrc.step(0.0, y));
      up.push_back(pi.step(0.0, y));
    }
    EXPECT_LE(worst_relative(ua, up), 1e-12) << "h = " << h;
  }
}

TEST(PidfExact, ClosedLoopStepsAndSaturationEqualAdrc) {
  for (double h : kPeriods) {
    for (bool limited : {false, true}) {
      adrc::OutputLimits<double> lim;
      if (limited) lim = {-1.5, 1.5, 20.0};
      adrc::Adrc1d adrc;
      adrc::PidfExact1<double> pi;
      ASSERT_EQ(adrc.configure(kDesign, h, lim), adrc::Status::kOk);
      ASSERT_EQ(pi.configure(kDesign, h, lim), adrc::Status::kOk);
      std::vector<double> r(kTicks);
      for (int k = 0; k < kTicks; ++k) r[static_cast<std::size_t>(k)] = (k / 2500) % 2 == 0 ? 1.0 : -0.5;
      const auto plant = adrc_sim::first_order_plant(1.0, 1.0);
      const auto ta = adrc_sim::simulate_discrete(adrc, plant, h, r);
      const auto tp = adrc_sim::simulate_discrete(pi, plant, h, r);
      EXPECT_LE(worst_relative(ta.u, tp.u), 1e-12) << "h = " << h << (limited ? " limited" : "");
      EXPECT_LE(worst_relative(ta.y, tp.y), 1e-12) << "h = " << h << (limited ? " limited" : "");
    }
  }
}

TEST(PidfExact, GainsTendToTheContinuousPidfAsHShrinks) {
  const auto c = adrc::pidf_equivalent(kDesign);
  const auto e = adrc::exact_discrete_pi(kDesign, 1e-6);
  EXPECT_NEAR(e.kpd, c.kp, 1e-4 * c.kp);
  EXPECT_NEAR(e.kid, c.ki, 1e-4 * c.ki);
  EXPECT_NEAR(-1e-6 / std::log(e.p), c.tf_s, 1e-4 * c.tf_s);  // p = exp(-h / Tf) to first order
}

}  // namespace
