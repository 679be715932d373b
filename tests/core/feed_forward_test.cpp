// Feed-forward, re-tuning and reverse-acting loops of the floating-point
// controllers: the ADRC's observer sees the
// applied command less u_ff, so ADRC + u_ff equals its exact PIDF + u_ff and
// a constant u_ff leaves no offset; a Pidf on the exact reference path
// re-tuned from a design answers like a fresh one; designs with b0 < 0 run
// in every family.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "plant.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::OutputLimits;
using adrc::Status;

constexpr double kH = 0.001;

AdrcDesign design_of(int order, double b0 = 1.0) {
  return order == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{b0}}
                    : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{b0}};
}

/// Runs ctrl in closed loop on the plant K / (T s + 1)^n (K = b0 T^n, so
/// that b0 is exact) for `ticks` at reference r with u_ff(k); returns y and u.
template <typename Ctrl, typename Ff>
void run(Ctrl& c, int order, double b0, double r, int ticks, Ff u_ff, std::vector<double>& y,
         std::vector<double>& u) {
  using T = decltype(u_ff(0));
  adrc::test::Plant p(order, b0, 1.0, 1.0, kH);
  y.clear();
  u.clear();
  for (int k = 0; k < ticks; ++k) {
    y.push_back(p.y());
    u.push_back(static_cast<double>(c.step(static_cast<T>(r), static_cast<T>(p.y()), u_ff(k))));
    p.advance(u.back());
  }
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0, m = 1e-300;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::fmax(d, std::fabs(a[i] - b[i]));
    m = std::fmax(m, std::fabs(a[i]));
  }
  return d / m;
}

TEST(FeedForward, ConstantFeedForwardLeavesNoSteadyStateOffset) {
  // Seen before the fix: order 1, r = 0.5, u_ff = 0.4 settled at y = 0.600.
  for (int order : {1, 2}) {
    for (double b0 : {1.0, -2.0}) {
      for (double ff : {0.4, -1.3}) {
        std::vector<double> y, u;
        const int ticks = order == 1 ? 8000 : 40000;
        adrc::Adrc<double, 1> a1;
        adrc::Adrc<double, 2> a2;
        if (order == 1) {
          ASSERT_EQ(a1.configure(design_of(1, b0), adrc::Seconds{kH}), Status::kOk);
          run(a1, 1, b0, 0.5, ticks, [&](int) { return ff; }, y, u);
        } else {
          ASSERT_EQ(a2.configure(design_of(2, b0), adrc::Seconds{kH}), Status::kOk);
          run(a2, 2, b0, 0.5, ticks, [&](int) { return ff; }, y, u);
        }
        EXPECT_NEAR(y.back(), 0.5, 1e-6) << "order " << order << " b0 " << b0 << " u_ff " << ff;
      }
    }
  }
}

TEST(FeedForward, FloatAdrcSettlesOnTheReferenceWithFeedForward) {
  for (int order : {1, 2}) {
    std::vector<double> y, u;
    const int ticks = order == 1 ? 8000 : 40000;
    adrc::Adrc1f a1;
    adrc::Adrc2f a2;
    if (order == 1) {
      ASSERT_EQ(a1.configure(design_of(1), adrc::Seconds{kH}), Status::kOk);
      run(a1, 1, 1.0, 0.5, ticks, [](int) { return 0.4F; }, y, u);
    } else {
      ASSERT_EQ(a2.configure(design_of(2), adrc::Seconds{kH}), Status::kOk);
      run(a2, 2, 1.0, 0.5, ticks, [](int) { return 0.4F; }, y, u);
    }
    EXPECT_NEAR(y.back(), 0.5, 1e-4) << "order " << order;
  }
}

/// ADRC + u_ff against PidfExact + u_ff: the same commands in double.
template <int N>
double adrc_vs_exact(double b0, const OutputLimits<double>& lim, int ff_kind) {
  std::mt19937_64 rng(7 + static_cast<unsigned>(ff_kind));
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  std::vector<double> ffs(N == 1 ? 4000 : 12000);
  for (std::size_t k = 0; k < ffs.size(); ++k) {
    const double t = static_cast<double>(k) * kH;
    ffs[k] = ff_kind == 0 ? 0.4 : (ff_kind == 1 ? 0.2 * t - 0.3 : noise(rng));
  }
  adrc::Adrc<double, N> a;
  adrc::PidfExact<double, N> p;
  EXPECT_EQ(a.configure(design_of(N, b0), adrc::Seconds{kH}, lim), Status::kOk);
  EXPECT_EQ(p.configure(design_of(N, b0), adrc::Seconds{kH}, lim), Status::kOk);
  std::vector<double> ya, ua, yp, up;
  const auto ff = [&](int k) { return ffs[static_cast<std::size_t>(k)]; };
  run(a, N, b0, 1.0, static_cast<int>(ffs.size()), ff, ya, ua);
  run(p, N, b0, 1.0, static_cast<int>(ffs.size()), ff, yp, up);
  return max_rel_diff(ua, up);
}

TEST(FeedForward, AdrcEqualsExactPidfWithConstantRampAndRandomFeedForward) {
  // Before the fix the exact PIDF's v took u_ff in and the ADRC's observer
  // did too: they agreed with each other but not with PIDF + u_ff. Now both
  // leave u_ff out of the loop; the limits act in the saturated cases.
  for (int kind : {0, 1, 2}) {
    for (double b0 : {1.0, -1.5}) {
      for (bool limited : {false, true}) {
        const OutputLimits<double> lim =
            limited ? OutputLimits<double>{-1.2, 1.2, adrc::PerSecond{30.0}} : OutputLimits<double>{};
        EXPECT_LE(adrc_vs_exact<1>(b0, lim, kind), 1e-12) << "order 1 ff " << kind << " b0 " << b0 << " lim " << limited;
        EXPECT_LE(adrc_vs_exact<2>(b0, lim, kind), 1e-12) << "order 2 ff " << kind << " b0 " << b0 << " lim " << limited;
      }
    }
  }
}

TEST(FeedForward, AdrcWithFeedForwardIsAdrcWithoutItPlusTheFeedForwardOnTheMeasurementPath) {
  // Open loop in y: the same measurement sequence, with and without u_ff:
  // the commands differ by exactly u_ff (to rounding) when no limit acts.
  adrc::Adrc<double, 2> with, without;
  ASSERT_EQ(with.configure(design_of(2), adrc::Seconds{kH}), Status::kOk);
  ASSERT_EQ(without.configure(design_of(2), adrc::Seconds{kH}), Status::kOk);
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double y = std::sin(0.01 * k);
    const double ff = 0.3 * std::cos(0.002 * k);
    worst = std::fmax(worst, std::fabs(with.step(1.0, y, ff) - ff - without.step(1.0, y)));
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(FeedForward, RetuneWithFeedForwardIsBumpless) {
  adrc::Adrc<double, 1> a;
  ASSERT_EQ(a.configure(design_of(1), adrc::Seconds{kH}), Status::kOk);
  adrc::test::Plant p(1, 1.0, 1.0, 1.0, kH);
  double u = 0.0;
  for (int k = 0; k < 6000; ++k) {
    u = a.step(0.5, p.y(), 0.4);
    p.advance(u);
  }
  AdrcDesign other = design_of(1);
  other.b0 = 2.0;
  ASSERT_EQ(a.retune(other, adrc::Seconds{kH}), Status::kOk);
  const double next = a.step(0.5, p.y(), 0.4);
  EXPECT_NEAR(next, u, 1e-6);
}

TEST(FeedForward, RetuneInATransientIsBumpless) {
  // Tset 1 -> 0.5 at y = 0.535 during a step: a re-tuning that corrects the
  // disturbance estimate for b0 only makes the float ADRC's command jump from
  // 2.30 to 4.15; the new law continues from the last command.
  for (double ff : {0.0, 0.3}) {
    adrc::Adrc<float, 1> a;
    ASSERT_EQ(a.configure(design_of(1), adrc::Seconds{kH}), Status::kOk);
    adrc::test::Plant p(1, 1.0, 1.0, 1.0, kH);
    float u = 0.0F;
    while (p.y() < 0.535) {
      u = a.step(1.0F, static_cast<float>(p.y()), static_cast<float>(ff));
      p.advance(static_cast<double>(u));
    }
    ASSERT_EQ(a.retune(AdrcDesign{1, adrc::Seconds{0.5}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{kH}),
              Status::kOk);
    const float next = a.step(1.0F, static_cast<float>(p.y()), static_cast<float>(ff));
    EXPECT_NEAR(next, u, 0.02) << "u_ff " << ff;  // one tick of the transient: about 0.01
  }
}

TEST(PidfRetune, ExactReferencePathRetunedFromADesignAnswersLikeAFreshController) {
  // Seen before the fix: Tset 1 -> 2 kept the old kpr, kdr and deviated
  // from a fresh controller by 0.135 |r| over the next step.
  adrc::PidfOptions<double> opt;
  opt.reference_path = adrc::ReferencePath::kExact;
  const AdrcDesign first{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const AdrcDesign second{1, adrc::Seconds{2.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  adrc::Pidf<double, 1> retuned, fresh;
  ASSERT_EQ(retuned.configure(first, adrc::Seconds{kH}, opt), Status::kOk);
  ASSERT_EQ(fresh.configure(second, adrc::Seconds{kH}, opt), Status::kOk);
  adrc::test::Plant p1(1, 1.0, 1.0, 1.0, kH), p2(1, 1.0, 1.0, 1.0, kH);
  for (int k = 0; k < 10000; ++k) {  // both to the steady state at r = 0.5
    p1.advance(retuned.step(0.5, p1.y()));
    p2.advance(fresh.step(0.5, p2.y()));
  }
  ASSERT_EQ(retuned.retune(second, adrc::Seconds{kH}), Status::kOk);
  double worst = 0.0;
  for (int k = 0; k < 6000; ++k) {  // a step to r = 1.5
    p1.advance(retuned.step(1.5, p1.y()));
    p2.advance(fresh.step(1.5, p2.y()));
    worst = std::fmax(worst, std::fabs(p1.y() - p2.y()));
  }
  EXPECT_LE(worst, 1e-6) << "max |y_retuned - y_fresh|";
}

TEST(PidfRetune, RawGainRetuneOfTheExactReferencePathIsRefusedAndChangesNothing) {
  adrc::PidfOptions<double> opt;
  opt.reference_path = adrc::ReferencePath::kExact;
  adrc::Pidf<double, 1> c;
  ASSERT_EQ(c.configure(design_of(1), adrc::Seconds{kH}, opt), Status::kOk);
  (void)c.step(1.0, 0.2);
  const double integral = c.integral();
  EXPECT_EQ(c.retune(adrc::pidf_equivalent(
                         AdrcDesign{1, adrc::Seconds{2.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}),
                     adrc::Seconds{kH}),
            Status::kReferenceGainsRequired);
  EXPECT_EQ(c.integral(), integral);
  EXPECT_EQ(
      c.retune(AdrcDesign{2, adrc::Seconds{2.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, adrc::Seconds{kH}),
      Status::kOrderMismatch);
}

/// Every family runs a reverse-acting design (b0 < 0) like the mirror image
/// of the direct one: u(b0 < 0) = -u(-b0) on the mirrored plant. `options`:
/// configure()'s arguments after the design and h.
template <typename Ctrl, typename... Options>
void check_mirror(const Options&... options) {
  constexpr int order = Ctrl::kOrder;
  const auto make = [&](double b0) {
    Ctrl c;
    EXPECT_EQ(c.configure(design_of(order, b0), adrc::Seconds{kH}, options...), Status::kOk);
    return c;
  };
  auto direct = make(1.0);
  auto reverse = make(-1.0);
  adrc::test::Plant pd(order, 1.0, 1.0, 1.0, kH), pr(order, -1.0, 1.0, 1.0, kH);
  double worst = 0.0;
  for (int k = 0; k < (order == 1 ? 5000 : 15000); ++k) {
    const double ud = direct.step(1.0, pd.y());
    const double ur = reverse.step(1.0, pr.y());
    worst = std::fmax(worst, std::fabs(ud + ur));
    pd.advance(ud);
    pr.advance(ur);
  }
  EXPECT_LE(worst, 1e-12) << "order " << order;
  EXPECT_NEAR(pr.y(), 1.0, 1e-3);
}

TEST(ReverseActing, EveryFamilyAcceptsNegativeB0AndMirrorsTheDirectLoop) {
  // Seen before the fix: Pidf refused the gains of any design with b0 < 0
  // ("invalid PIDF gain (must be finite and >= 0)").
  check_mirror<adrc::Pidf<double, 1>>();
  check_mirror<adrc::Adrc<double, 1>>();
  check_mirror<adrc::PidfExact<double, 1>>();
  adrc::PidfOptions<double> opt;
  opt.reference_path = adrc::ReferencePath::kExact;
  check_mirror<adrc::Pidf<double, 1>>(opt);
  check_mirror<adrc::Pidf<double, 2>>();
  check_mirror<adrc::Adrc<double, 2>>();
  check_mirror<adrc::PidfExact<double, 2>>();
}

TEST(ReverseActing, MixedGainSignsAreRefused) {
  adrc::Pidf<double, 2> c;
  adrc::PidfGains g = adrc::pidf_equivalent(design_of(2, -1.0));
  EXPECT_EQ(c.configure(g, adrc::Seconds{kH}), Status::kOk);
  g.kd = -g.kd;
  EXPECT_EQ(c.configure(g, adrc::Seconds{kH}), Status::kMixedGainSigns);
}

}  // namespace
