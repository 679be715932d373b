// The exact discrete PI (order 1) against the discrete ADRC: the same
// command, tick by tick, to 1e-12 relative in double over 10,000 ticks, for
// h from 1e-4 times the settling time to the largest h that adrc::validate
// accepts (0.063 Tset for order 1, 0.0497 Tset for order 2 at g = 10; the
// list's 0.1 is beyond it and runs at the bound): with r = 0 and an arbitrary
// measurement, with reference steps in closed loop, and with output limits
// active (the saturated responses are identical too).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"

namespace {

constexpr adrc::AdrcDesign kDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
constexpr adrc::AdrcDesign kDesign2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
const double kRelativePeriods[] = {1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1};  // h / Tset

/// rel * Tset, or the largest sample period the design allows if that is smaller.
double period_for(double rel, const adrc::AdrcDesign& d) {
  return std::fmin(rel * d.settling_time_s, adrc::max_sample_period_s(d));
}
constexpr int kTicks = 10000;

double worst_relative(const std::vector<double>& a, const std::vector<double>& b) {
  return adrc::test::max_abs_diff(a, b) / std::fmax(adrc::test::max_abs(a), 1e-300);
}

template <int N>
void check_measurement_response(const adrc::AdrcDesign& d) {
  for (double rel : kRelativePeriods) {
    const double h = period_for(rel, d);
    adrc::Adrc<double, N> adrc;
    adrc::PidfExact<double, N> pid;
    ASSERT_EQ(adrc.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
    ASSERT_EQ(pid.configure(d, adrc::Seconds{h}), adrc::Status::kOk);
    std::vector<double> ua, up;
    for (int k = 0; k < kTicks; ++k) {  // r = 0, y an arbitrary signal
      const double y = std::sin(0.37 * k) + 0.3 * std::cos(0.011 * k) + ((k * 7919) % 13) / 13.0;
      ua.push_back(adrc.step(0.0, y));
      up.push_back(pid.step(0.0, y));
    }
    const double rel_err = worst_relative(ua, up);
    std::printf("order %d h/Tset %g: y-path max relative difference %.2g\n", N, h / d.settling_time_s, rel_err);
    EXPECT_LE(rel_err, 1e-12) << "order " << N << " h/Tset = " << h / d.settling_time_s;
  }
}

TEST(PidfExact, MeasurementResponseEqualsAdrcOrder1) { check_measurement_response<1>(kDesign); }
TEST(PidfExact, MeasurementResponseEqualsAdrcOrder2) { check_measurement_response<2>(kDesign2); }

template <int N>
void check_closed_loop(const adrc::AdrcDesign& d) {
  for (double rel : kRelativePeriods) {
    const double h = period_for(rel, d);
    for (bool limited : {false, true}) {
      adrc::OutputLimits<double> lim;
      if (limited) lim = {-1.5, 1.5, adrc::PerSecond{20.0}};
      adrc::Adrc<double, N> adrc;
      adrc::PidfExact<double, N> pid;
      ASSERT_EQ(adrc.configure(d, adrc::Seconds{h}, lim), adrc::Status::kOk);
      ASSERT_EQ(pid.configure(d, adrc::Seconds{h}, lim), adrc::Status::kOk);
      std::vector<double> r(kTicks);
      for (int k = 0; k < kTicks; ++k) r[static_cast<std::size_t>(k)] = (k / 2500) % 2 == 0 ? 1.0 : -0.5;
      const auto plant = N == 1 ? adrc_sim::first_order_plant(1.0, 1.0) : adrc_sim::second_order_plant(1.0, 1.0, 1.0);
      const auto ta = adrc_sim::simulate_discrete(adrc, plant, h, r);
      const auto tp = adrc_sim::simulate_discrete(pid, plant, h, r);
      EXPECT_LE(worst_relative(ta.u, tp.u), 1e-12) << "order " << N << " h/Tset = " << rel << (limited ? " limited" : "");
      EXPECT_LE(worst_relative(ta.y, tp.y), 1e-12) << "order " << N << " h/Tset = " << rel << (limited ? " limited" : "");
    }
  }
}

TEST(PidfExact, ClosedLoopStepsAndSaturationEqualAdrcOrder1) { check_closed_loop<1>(kDesign); }
TEST(PidfExact, ClosedLoopStepsAndSaturationEqualAdrcOrder2) { check_closed_loop<2>(kDesign2); }

TEST(PidfExact, GeneralDesignMatchesClosedFormsOfOrder1) {
  for (double h : {1e-4, 1e-3, 1e-2, 0.1}) {
    const auto closed = adrc::exact_discrete_pi(kDesign, h);
    const auto general = adrc::exact_discrete_pid<1>(kDesign, h);
    EXPECT_NEAR(general.af[0][0], closed.p, 1e-13);
    EXPECT_NEAR(general.kp, closed.kpd, 1e-11 * closed.kpd);
    EXPECT_NEAR(general.ki_h, closed.kid * h, 1e-11 * closed.kid * h);
    EXPECT_NEAR(general.gi, closed.gi, 1e-12);
    EXPECT_NEAR(general.gf[0], closed.gf, 1e-11 * closed.gf);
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

namespace {

TEST(PidfExact, Order2GainsConvergeAsHShrinks) {
  // The integral gain tends to the paper's ki; kp and kd tend to limits of
  // their own (the filter keeps a zero in the limit: docs/theory.md section 9).
  const auto c = adrc::pidf_equivalent(kDesign2);
  const auto e6 = adrc::exact_discrete_pid<2>(kDesign2, 1e-6);
  const auto e7 = adrc::exact_discrete_pid<2>(kDesign2, 1e-7);
  std::printf("order 2, h = 1e-6: kp %.9g, ki %.9g (paper %.9g), kd %.9g; paper kp %.9g, kd %.9g\n", e6.kp,
              e6.ki_h / 1e-6, c.ki, e6.kd, c.kp, c.kd);
  EXPECT_NEAR(e6.ki_h / 1e-6, c.ki, 1e-4 * c.ki);
  EXPECT_NEAR(e6.kp, e7.kp, 1e-5 * e7.kp);
  EXPECT_NEAR(e6.kd, e7.kd, 1e-5 * e7.kd);
}

}  // namespace
