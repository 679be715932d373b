// Float against double at every sample rate, for the
// ADRC, the PIDF and the exact PIDF: the paper's designs on their nominal plants from h = 1 ms down to
// wo h = 1e-4 (order 1: h = 2.5 us), float within 2e-6 |r| of double at
// 1 ms and 0.1 ms and within 1e-5 |r| below; and no dead band: with the
// command far from 0, a constant error of about 1e-6 |r| keeps the integrating
// state moving at every one of those rates, as in double. Before the
// deviation form and the compensated sums the float ADRC reached 1.6e-4 |r|
// (order 1, 20 us) and 2.2e-3 |r| (order 2, wo h = 1e-4), the PIDF and the
// exact PIDF 3.0e-3 and 2.9e-3 |r| (order 1, wo h = 1e-4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"

namespace {

struct Rate {
  double h;
  double tolerance;  ///< of |r|
};

adrc::AdrcDesign paper(int order) {
  return order == 1 ? adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                    : adrc::AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}

/// The sample periods: 1 ms, 0.1 ms, then down to wo h = 1e-4.
std::vector<Rate> rates(int order) {
  const double wo = adrc::adrc_gains(paper(order)).wo_rad_s;
  return {{1e-3, 2e-6}, {1e-4, 2e-6}, {2e-5, 1e-5}, {1e-3 / wo, 1e-5}, {1e-4 / wo, 1e-5}};
}

template <template <typename, int> class Ctrl, int N>
double float_vs_double(double h) {
  const adrc::test::Experiment e{paper(N), N, 1.0, 1.0, 1.0, N == 1 ? 2.0 : 15.0, 1.0};
  const auto ticks = static_cast<std::size_t>(std::lround(e.duration_s / h)) + 1;
  Ctrl<double, N> d;
  Ctrl<float, N> f;
  EXPECT_EQ(d.configure(e.design, adrc::Seconds{h}), adrc::Status::kOk);
  EXPECT_EQ(f.configure(e.design, adrc::Seconds{h}), adrc::Status::kOk);
  adrc::test::FloatAdaptor<Ctrl<float, N>> a{&f};
  const auto ref = adrc_sim::simulate_discrete(d, adrc::test::plant_of(e), h, ticks, e.r);
  const auto got = adrc_sim::simulate_discrete(a, adrc::test::plant_of(e), h, ticks, e.r);
  return adrc::test::max_abs_diff(got.y, ref.y) / std::fabs(e.r);
}

template <template <typename, int> class Ctrl>
void check_every_rate(const char* name) {
  for (int order : {1, 2}) {
    for (const Rate& rate : rates(order)) {
      const double err = order == 1 ? float_vs_double<Ctrl, 1>(rate.h) : float_vs_double<Ctrl, 2>(rate.h);
      const double wo_h = adrc::adrc_gains(paper(order)).wo_rad_s * rate.h;
      std::printf("%s order %d h %.3g s (wo h %.2g): max |y_float - y_double| = %.3g |r|\n", name, order, rate.h,
                  wo_h, err);
      EXPECT_LE(err, rate.tolerance) << name << " order " << order << " h " << rate.h;
    }
  }
}

TEST(FloatAccuracy, AdrcFollowsDoubleAtEverySampleRate) { check_every_rate<adrc::Adrc>("adrc"); }
TEST(FloatAccuracy, PidfFollowsDoubleAtEverySampleRate) { check_every_rate<adrc::Pidf>("pidf"); }
TEST(FloatAccuracy, PidfExactFollowsDoubleAtEverySampleRate) { check_every_rate<adrc::PidfExact>("pidf-exact"); }

/// The command's change over 4 `ticks` ticks of a constant error of 2^-20 |r|
/// (9.5e-7, exact in float), from a steady state with a command of 5 (far
/// from 0, where a float's ulp is 4.8e-7; reached through `ticks` ticks of
/// manual mode at y = r): the integrating state must keep moving.
template <template <typename, int> class Ctrl, typename T, int N>
double ramp(double h, int ticks) {
  Ctrl<T, N> c;
  EXPECT_EQ(c.configure(paper(N), adrc::Seconds{h}), adrc::Status::kOk);
  const T r = T(1), y = T(1.0 - 1.0 / 1048576.0);
  c.set_manual(T(5));
  for (int k = 0; k < ticks; ++k) (void)c.step(r, r);
  c.set_automatic();
  const T u0 = c.step(r, r);
  T u = u0;
  for (int k = 0; k < 4 * ticks; ++k) u = c.step(r, y);  // a ramp far above the command's ulp
  return static_cast<double>(u) - static_cast<double>(u0);
}

template <template <typename, int> class Ctrl>
void check_no_dead_band(const char* name) {
  for (int order : {1, 2}) {
    for (const Rate& rate : rates(order)) {
      // Long enough for the observer or filter to settle (20 / wo) and the ramp to build up.
      const double wo = adrc::adrc_gains(paper(order)).wo_rad_s;
      const int ticks = static_cast<int>(std::lround(20.0 / (wo * rate.h)));
      const double in_double = order == 1 ? ramp<Ctrl, double, 1>(rate.h, ticks) : ramp<Ctrl, double, 2>(rate.h, ticks);
      const double in_float = order == 1 ? ramp<Ctrl, float, 1>(rate.h, ticks) : ramp<Ctrl, float, 2>(rate.h, ticks);
      std::printf("%s order %d h %.3g s: command ramp over %d ticks of a 2^-20 error: double %.4g, float %.4g\n", name,
                  order, rate.h, ticks, in_double, in_float);
      EXPECT_GT(std::fabs(in_double), 1e-6);
      EXPECT_NEAR(in_float, in_double, 0.1 * std::fabs(in_double)) << name << " order " << order << " h " << rate.h;
    }
  }
}

TEST(FloatAccuracy, AdrcHasNoDeadBand) { check_no_dead_band<adrc::Adrc>("adrc"); }
TEST(FloatAccuracy, PidfHasNoDeadBand) { check_no_dead_band<adrc::Pidf>("pidf"); }
TEST(FloatAccuracy, PidfExactHasNoDeadBand) { check_no_dead_band<adrc::PidfExact>("pidf-exact"); }

}  // namespace
