// Anti-windup modes: kTracking with a tracking time
// (default: the ADRC's own, so that Pidf saturates like the ADRC),
// kClamping, kNone, for Pidf and PidfExact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "adrc/adrc.hpp"
#include "adrc/anti_windup.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_design.hpp"
#include "plant.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::AntiWindup;
using adrc::Status;

// The ADRC's tracking time read off its exact discrete PID: the limits'
// correction of the feed enters the integrator with gi per tick, so
// Tt = h / gi. adrc_tracking_time_s() is its closed form, 2 / wo (order 1)
// and (3 + 6 / g) / wo (order 2).
TEST(AntiWindup, TheDefaultTrackingTimeIsTheAdrcsOwn) {
  for (int order : {1, 2}) {
    for (double g : {2.0, 3.0, 5.0, 10.0, 20.0, 40.0}) {
      for (double tsettle : {0.01, 1.0, 5.0}) {
        const AdrcDesign d{order, adrc::Seconds{tsettle}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}};
        const double wo = adrc::adrc_gains(d).wo_rad_s;
        const double h = 1e-4 / wo;  // wo h = 1e-4: the continuous limit
        const double gi = order == 1 ? adrc::exact_discrete_pid<1>(d, h).gi : adrc::exact_discrete_pid<2>(d, h).gi;
        EXPECT_NEAR(adrc::adrc_tracking_time_s(d), h / gi, 1e-3 * adrc::adrc_tracking_time_s(d))
            << "order " << order << " g " << g << " Tset " << tsettle;
      }
    }
  }
}

/// The noise-near-the-limit case: the nominal plant (K = T = D = 1) at r = 1,
/// so the steady command is 1, under an upper limit of 1.2, measurement
/// noise of standard deviation sigma (seeded); the mean of (r - y) / r over
/// the last three quarters of the run, percent. The limit clips the noise's
/// positive peaks of the command, and a controller that winds down by what
/// the limit removed holds y below r on average.
template <typename Ctrl, typename Configure>
double mean_error_percent(int order, double sigma, Configure configure) {
  const double h = 1e-3;
  Ctrl c;
  EXPECT_EQ(configure(c, h), Status::kOk);
  adrc::test::Plant plant(order, 1.0, 1.0, 1.0, h);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, sigma);
  const int ticks = order == 1 ? 200000 : 400000;
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < ticks; ++k) {
    const double u = c.step(1.0, plant.y() + noise(rng));
    plant.advance(u);
    if (k >= ticks / 4) {
      sum += 1.0 - plant.y();
      ++n;
    }
  }
  return 100.0 * sum / n;
}

struct NoiseCase {
  int order;
  double sigma;
};

class NoiseNearTheLimit : public ::testing::TestWithParam<NoiseCase> {};

TEST_P(NoiseNearTheLimit, PidfDefaultTracksLikeTheAdrc) {
  const NoiseCase nc = GetParam();
  const AdrcDesign d{nc.order, adrc::Seconds{nc.order == 1 ? 1.0 : 5.0}, adrc::ObserverFactor{10.0},
                     adrc::InputGain{1.0}};
  const adrc::OutputLimits<double> lim{-10.0, 1.2};
  const auto adrc = [&](auto& c, double h) { return c.configure(d, adrc::Seconds{h}, lim); };
  const auto pidf = [&](AntiWindup mode) {
    return [=](auto& c, double h) {
      adrc::PidfOptions<double> o;
      o.limits = lim;
      o.anti_windup = mode;
      return c.configure(d, adrc::Seconds{h}, o);
    };
  };
  const auto exact = [&](AntiWindup mode) {
    return [=](auto& c, double h) { return c.configure(d, adrc::Seconds{h}, lim, mode); };
  };
  double e_adrc = 0.0, e_pidf = 0.0, e_clamp = 0.0, e_exact = 0.0;
  if (nc.order == 1) {
    e_adrc = mean_error_percent<adrc::Adrc1d>(1, nc.sigma, adrc);
    e_pidf = mean_error_percent<adrc::Pidf1d>(1, nc.sigma, pidf(AntiWindup::kTracking));
    e_clamp = mean_error_percent<adrc::Pidf1d>(1, nc.sigma, pidf(AntiWindup::kClamping));
    e_exact = mean_error_percent<adrc::PidfExact<double, 1>>(1, nc.sigma, exact(AntiWindup::kTracking));
  } else {
    e_adrc = mean_error_percent<adrc::Adrc2d>(2, nc.sigma, adrc);
    e_pidf = mean_error_percent<adrc::Pidf2d>(2, nc.sigma, pidf(AntiWindup::kTracking));
    e_clamp = mean_error_percent<adrc::Pidf2d>(2, nc.sigma, pidf(AntiWindup::kClamping));
    e_exact = mean_error_percent<adrc::PidfExact<double, 2>>(2, nc.sigma, exact(AntiWindup::kTracking));
  }
  // Tt = h: the tracking of the previous runtime, for the record.
  double e_fast = 0.0;
  {
    const auto fast = [&](auto& c, double h) {
      adrc::PidfOptions<double> o;
      o.limits = lim;
      o.tracking_time_s = adrc::Seconds{h};
      return c.configure(d, adrc::Seconds{h}, o);
    };
    e_fast = nc.order == 1 ? mean_error_percent<adrc::Pidf1d>(1, nc.sigma, fast)
                           : mean_error_percent<adrc::Pidf2d>(2, nc.sigma, fast);
  }
  std::printf("order %d noise %.3g: mean error ADRC %.3f %%, PidfExact %.3f %%, Pidf default %.3f %%, "
              "Pidf clamping %.3f %%, Pidf with Tt = h %.3f %%\n",
              nc.order, nc.sigma, e_adrc, e_exact, e_pidf, e_clamp, e_fast);
  EXPECT_NEAR(e_pidf, e_adrc, 0.2);   // the target: within 0.2 percentage points
  EXPECT_NEAR(e_exact, e_adrc, 0.01);  // the exact PIDF tracks as the ADRC does
  EXPECT_GT(std::fabs(e_fast - e_adrc), 0.2);  // the test can tell: Tt = h does not meet it
}

INSTANTIATE_TEST_SUITE_P(Cases, NoiseNearTheLimit,
                         ::testing::Values(NoiseCase{1, 0.05}, NoiseCase{2, 0.01}),
                         [](const ::testing::TestParamInfo<NoiseCase>& param_info) {
                           return "order" + std::to_string(param_info.param.order);
                         });

/// A step into the limit and out: the overshoot after the command left it.
template <typename Ctrl, typename Configure>
double overshoot(int order, Configure configure) {
  const double h = 1e-3;
  Ctrl c;
  EXPECT_EQ(configure(c, h), Status::kOk);
  adrc::test::Plant plant(order, 1.0, 1.0, 1.0, h);
  double peak = 0.0;
  for (int k = 0; k < (order == 1 ? 8000 : 40000); ++k) {
    const double u = c.step(1.0, plant.y());
    plant.advance(u);
    peak = std::fmax(peak, plant.y());
  }
  return peak - 1.0;
}

TEST(AntiWindup, EveryModeOfPidfAndPidfExactLimitsTheWindupButNone) {
  for (int order : {1, 2}) {
    // Tset 1 s for both orders: the step asks for several times the steady
    // command of 1 at first, and the limit of 1.5 holds it there for a while.
    const AdrcDesign d{order, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
    const adrc::OutputLimits<double> lim{-1.5, 1.5};
    double pidf[3] = {}, exact[3] = {};
    for (int m = 0; m < 3; ++m) {
      const auto mode = static_cast<AntiWindup>(m);
      const auto p = [&](auto& c, double h) {
        adrc::PidfOptions<double> o;
        o.limits = lim;
        o.anti_windup = mode;
        return c.configure(d, adrc::Seconds{h}, o);
      };
      const auto e = [&](auto& c, double h) { return c.configure(d, adrc::Seconds{h}, lim, mode); };
      pidf[m] = order == 1 ? overshoot<adrc::Pidf1d>(1, p) : overshoot<adrc::Pidf2d>(2, p);
      exact[m] = order == 1 ? overshoot<adrc::PidfExact<double, 1>>(1, e) : overshoot<adrc::PidfExact<double, 2>>(2, e);
    }
    std::printf("order %d overshoot after saturation: Pidf tracking %.4f clamping %.4f none %.4f; "
                "PidfExact tracking %.4f clamping %.4f none %.4f\n",
                order, pidf[0], pidf[1], pidf[2], exact[0], exact[1], exact[2]);
    for (int m = 0; m < 2; ++m) {
      EXPECT_LT(pidf[m], 0.5 * pidf[2]) << "order " << order << " mode " << m;
      EXPECT_LT(exact[m], 0.5 * exact[2]) << "order " << order << " mode " << m;
    }
  }
}

TEST(AntiWindup, ATrackingTimeShorterThanTheSamplePeriodIsRefused) {
  const AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  adrc::PidfOptions<double> o;
  o.tracking_time_s = adrc::Seconds{0.5e-3};
  adrc::Pidf1d p;
  EXPECT_EQ(p.configure(d, adrc::Seconds{1e-3}, o), Status::kInvalidTrackingTime);
  o.tracking_time_s = adrc::Seconds{-1.0};
  EXPECT_EQ(p.configure(d, adrc::Seconds{1e-3}, o), Status::kInvalidTrackingTime);
  o.tracking_time_s = adrc::Seconds{std::nan("")};
  EXPECT_EQ(p.configure(d, adrc::Seconds{1e-3}, o), Status::kInvalidTrackingTime);
  adrc::PidfExact<double, 1> e;
  EXPECT_EQ(e.configure(d, adrc::Seconds{1e-3}, {}, AntiWindup::kTracking, adrc::Seconds{0.5e-3}),
            Status::kInvalidTrackingTime);
  EXPECT_EQ(e.configure(d, adrc::Seconds{1e-3}, {}, AntiWindup::kTracking, adrc::Seconds{2e-3}), Status::kOk);
  EXPECT_EQ(
      adrc::design_q15_pidf<1>(d, adrc::Seconds{1e-3}, adrc::Q15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}},
                               {}, AntiWindup::kTracking, adrc::Seconds{0.5e-3})
          .status,
      Status::kInvalidTrackingTime);
}

}  // namespace
