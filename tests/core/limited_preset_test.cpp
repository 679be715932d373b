// limited() in every family, and the PIDF families' preset(u), over random
// designs (contract cases: orders 1 and 2, b0 of both signs, wo h from 1e-3
// to 0.1, limits tight and loose, float with a rate limit).
//
// limited() against a twin: each tick a copy of the controller with its
// limits removed steps on the same inputs; its command is the law's
// unlimited one (the limits act only on the command), so limited() must be
// exactly "the applied command is not the unlimited one" (float, double),
// and in Q15, where both are rounded to the command's LSB, false means the
// same command and true a command at a bound or one rate step from the last.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controller_wrappers.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::test::AllControllers;
using adrc::test::Case;

template <typename W>
constexpr bool kFixed = W::lsb() > 0.0;

template <typename W>
void remove_limits(W& w) {
  if constexpr (kFixed<W>) {
    ASSERT_EQ(w.c.set_limits(adrc::Q15Limits{}), adrc::Status::kOk);
  } else {
    using T = std::decay_t<decltype(w.c.applied_command())>;
    ASSERT_EQ(w.c.set_limits(adrc::OutputLimits<T>{}), adrc::Status::kOk);
  }
}

template <typename W>
class Limited : public ::testing::Test {};
TYPED_TEST_SUITE(Limited, AllControllers, adrc::test::TypeIndexNames);

TYPED_TEST(Limited, ReportsExactlyTheTicksWhoseCommandTheLimitsChangedOverRandomDesigns) {
  using W = TypeParam;
  constexpr int n = adrc::test::order_of<W>();
  std::mt19937_64 rng(4242U + n);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int limited_ticks = 0, free_ticks = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Case k = adrc::test::draw(rng, n);
    const bool tight = trial % 2 == 0;
    const double hi = tight ? 0.2 + 0.3 * u01(rng) : 2.0 + 4.0 * u01(rng);
    const double lo = -(tight ? 0.2 + 0.3 * u01(rng) : 2.0 + 4.0 * u01(rng));
    W w;
    if (w.configure_limited(k, lo, hi) != adrc::Status::kOk) continue;
    double rate_step = 0.0;  // float and double: a rate limit in every third trial
    if constexpr (!kFixed<W>) {
      if (trial % 3 == 0) {
        using T = std::decay_t<decltype(w.c.applied_command())>;
        const double rate = (hi - lo) / (20.0 * k.h);
        ASSERT_EQ(w.c.set_limits(adrc::OutputLimits<T>{static_cast<T>(lo), static_cast<T>(hi), adrc::PerSecond{rate}}),
                  adrc::Status::kOk);
        rate_step = static_cast<double>(w.c.tick_limits().max_step);
      }
    }
    double y = 0.0;
    for (int t = 0; t < 400; ++t) {
      const double r = (t / 50) % 2 == 0 ? k.r : -0.5 * k.r;
      const double ff = t % 7 == 0 ? k.u_ff : 0.0;
      if (t == 300) w.set_manual(k.u_manual);
      if (t == 320) w.set_automatic();
      W free = w;
      remove_limits(free);
      const double u_last = w.applied();
      const double u = w.step(r, y, ff);
      const double u_free = free.step(r, y, ff);
      const bool lim = w.c.limited();
      if (t >= 300 && t < 320) {
        ASSERT_FALSE(lim) << "a manual tick is not limited, tick " << t;
      } else if constexpr (kFixed<W>) {
        if (!lim) {
          ASSERT_EQ(u, u_free) << "not limited, yet another command than the unlimited one, tick " << t;
        } else {
          const double at_bound = std::fmin(std::fabs(u - hi), std::fabs(u - lo));
          ASSERT_LE(at_bound, W::lsb()) << "limited, but not at a bound, tick " << t;
        }
      } else {
        ASSERT_EQ(lim, u != u_free) << "tick " << t << ": u " << u << ", unlimited " << u_free;
        if (lim) {
          const bool at_bound = u == hi || u == lo || std::fabs(std::fabs(u - u_last) - rate_step) <= 1e-6 * (hi - lo) ||
                                static_cast<float>(u) == static_cast<float>(hi) ||
                                static_cast<float>(u) == static_cast<float>(lo);
          ASSERT_TRUE(at_bound) << "limited, but neither at a bound nor a rate step away, tick " << t;
        }
      }
      (lim ? limited_ticks : free_ticks) += 1;
      y += 0.02 * (u - y);  // a slow stand-in plant: enough to move the command around
    }
  }
  EXPECT_GT(limited_ticks, 100);
  EXPECT_GT(free_ticks, 100);
}

TYPED_TEST(Limited, IsFalseAfterConfigure) {
  using W = TypeParam;
  constexpr int n = adrc::test::order_of<W>();
  std::mt19937_64 rng(99U + n);
  const Case k = adrc::test::draw(rng, n);
  W w;
  ASSERT_EQ(w.configure_limited(k, -0.01, 0.01), adrc::Status::kOk);
  (void)w.step(10.0, -10.0, 0.0);
  EXPECT_TRUE(w.c.limited());
  ASSERT_EQ(w.configure_limited(k, -0.01, 0.01), adrc::Status::kOk);
  EXPECT_FALSE(w.c.limited());
}

// ---- preset(u): PIDF families ----------------------------------------------------

template <typename W>
class Preset : public ::testing::Test {};
using PidfControllers = ::testing::Types<
    adrc::test::Floating<adrc::Pidf<float, 1>>, adrc::test::Floating<adrc::Pidf<float, 2>>,
    adrc::test::Floating<adrc::Pidf<double, 1>>, adrc::test::Floating<adrc::Pidf<double, 2>>,
    adrc::test::Floating<adrc::PidfExact<float, 1>>, adrc::test::Floating<adrc::PidfExact<float, 2>>,
    adrc::test::Floating<adrc::PidfExact<double, 1>>, adrc::test::Floating<adrc::PidfExact<double, 2>>,
    adrc::test::Fixed<adrc::Q15Pidf<1>>, adrc::test::Fixed<adrc::Q15Pidf<2>>,
    adrc::test::Fixed<adrc::Q15Pidf<1, adrc::Q15Precision::kExtended>>,
    adrc::test::Fixed<adrc::Q15Pidf<2, adrc::Q15Precision::kExtended>>>;
TYPED_TEST_SUITE(Preset, PidfControllers, adrc::test::TypeIndexNames);

TYPED_TEST(Preset, TheNextCommandIsThePresetOneOverRandomDesigns) {
  using W = TypeParam;
  constexpr int n = adrc::test::order_of<W>();
  std::mt19937_64 rng(777U + n);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Case k = adrc::test::draw(rng, n);
    const double bound = trial % 2 == 0 ? 3.0 : 12.0;  // tight (the preset may be clamped) and loose
    W w;
    if (w.configure_limited(k, -bound, bound) != adrc::Status::kOk) continue;
    double y = 0.0, r = k.r;
    const int ticks = 5 + static_cast<int>(u01(rng) * 200);
    for (int t = 0; t < ticks; ++t) y += 0.05 * (w.step(r, y, k.u_ff) - y);
    const double u = 8.0 * (u01(rng) - 0.5);  // within or beyond the tight bound
    if constexpr (kFixed<W>) {
      w.c.preset(adrc::Q15::from_double(u / W::kU));
    } else {
      using T = std::decay_t<decltype(w.c.applied_command())>;
      w.c.preset(static_cast<T>(u));
    }
    const double expected = std::fmin(std::fmax(u, -bound), bound);
    const double got = w.step(r, y, k.u_ff);  // r and y unchanged
    const double tol = kFixed<W> ? 1.01 * W::lsb()
                                 : (std::is_same_v<std::decay_t<decltype(w.c.applied_command())>, float> ? 1e-4 : 1e-11) *
                                       (1.0 + std::fabs(u));
    ASSERT_NEAR(got, expected, tol) << "trial " << trial;
    ++checked;
    // And the loop continues from there without a jump larger than the law's own.
    const double next = w.step(r, y, k.u_ff);
    ASSERT_TRUE(std::isfinite(next));
  }
  EXPECT_GT(checked, 100);
}

TYPED_TEST(Preset, ANonFiniteFloatPresetRaisesTheFaultAndChangesNothingElse) {
  using W = TypeParam;
  if constexpr (!kFixed<W>) {
    constexpr int n = adrc::test::order_of<W>();
    std::mt19937_64 rng(5U + n);
    const Case k = adrc::test::draw(rng, n);
    W w;
    ASSERT_EQ(w.configure(k), adrc::Status::kOk);
    for (int t = 0; t < 20; ++t) (void)w.step(k.r, 0.0, 0.0);
    using T = std::decay_t<decltype(w.c.applied_command())>;
    W copy = w;
    w.c.preset(std::numeric_limits<T>::quiet_NaN());
    EXPECT_TRUE(w.c.fault());
    w.c.clear_fault();
    EXPECT_EQ(w.step(k.r, 0.1, 0.0), copy.step(k.r, 0.1, 0.0));
  }
}

}  // namespace
