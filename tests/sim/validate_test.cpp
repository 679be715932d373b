// The tuning core: adrc::validate rejects every invalid input with its own
// status and puts the sample-period bound exactly where tuning.hpp says; the
// tuning functions work at compile time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Status;
using adrc::validate;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- Compile time ------------------------------------------------------------
constexpr AdrcDesign kO1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
constexpr AdrcDesign kO2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
static_assert(validate(kO1) == Status::kOk);
static_assert(validate(kO2, adrc::Seconds{0.002}) == Status::kOk);
// The margin bound (docs/theory.md, section 5): order 1, g = 10 keeps GM >= 2
// and PM >= 30 deg up to wc h = 0.2521 (h = 0.063 s); at h = 0.25 (the old
// bound, wc h = 1) its gain margin is 1.34.
static_assert(validate(AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.063}) == Status::kOk);
static_assert(validate(AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.0631}) == Status::kSamplePeriodTooLarge);
static_assert(validate(AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.25}) == Status::kSamplePeriodTooLarge);
static_assert(validate(AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{20.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.25}) == Status::kSamplePeriodTooLarge);
static_assert(validate(AdrcDesign{2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.298}) == Status::kOk);  // wc = 1
static_assert(validate(AdrcDesign{2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.75}) == Status::kSamplePeriodTooLarge);
// Pidf's own bound is tighter; one sample of latency tightens both.
static_assert(validate(AdrcDesign{2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.2}, adrc::Family::kPidf) == Status::kSamplePeriodTooLarge);
static_assert(validate(AdrcDesign{2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.08}, adrc::Family::kPidf) == Status::kOk);
static_assert(validate(AdrcDesign{2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.08}, adrc::Latency::kOneSample) == Status::kSamplePeriodTooLarge);
static_assert(validate(AdrcDesign{2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{0.065}, adrc::Latency::kOneSample) == Status::kOk);
static_assert(validate(AdrcDesign{0, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}) ==
              Status::kInvalidOrder);
static_assert(validate(AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{0.0}}) ==
              Status::kInvalidB0);
constexpr double kAbs(double x) { return x < 0.0 ? -x : x; }
static_assert(adrc::adrc_gains(kO1).k_p == 4.0 && adrc::adrc_gains(kO1).observer_gains[1] == 1600.0);
static_assert(kAbs(adrc::adrc_gains(kO2).k_p - 1.44) < 1e-15 && kAbs(adrc::adrc_gains(kO2).k_d - 2.4) < 1e-15);
static_assert(kAbs(adrc::adrc_gains(kO2).observer_gains[2] - 1728.0) < 1e-12);
static_assert(kAbs(adrc::pidf_equivalent(kO1).kp - 22.857142857142858) < 1e-13);
static_assert(kAbs(adrc::pidf_equivalent(kO2).d - 0.8421052631578947) < 1e-15);
static_assert(kAbs(adrc::exact_reference_path(kO1).kdr - 1.0 / 21.0) < 1e-16);
static_assert(kAbs(adrc::discrete_observer(kO1, 0.001).beta - 0.9607894391523232) < 1e-15);
static_assert(kAbs(adrc::discrete_observer(kO2, 0.002).observer_gains[2] - 3.3340368951403665) < 1e-12);

TEST(SimTuningCore, ConstexprEqualsRuntime) {
  constexpr adrc::DiscreteObserver kCt = adrc::discrete_observer(kO2, 0.002);
  volatile double h = 0.002;  // forces evaluation at run time
  const adrc::DiscreteObserver rt = adrc::discrete_observer(kO2, h);
  EXPECT_EQ(kCt.beta, rt.beta);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(kCt.observer_gains[i], rt.observer_gains[i]);
  constexpr adrc::PidfGains kP = adrc::pidf_equivalent(kO2);
  volatile double g = 10.0;
  const adrc::PidfGains p =
      adrc::pidf_equivalent({2, adrc::Seconds{5.0}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}});
  EXPECT_EQ(kP.kp, p.kp);
  EXPECT_EQ(kP.tf_s, p.tf_s);
  EXPECT_EQ(kP.d, p.d);
}

// ---- Rejections ----------------------------------------------------------------
AdrcDesign with_order(int order) {
  return {order, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}
AdrcDesign with_tset(double t) { return {1, adrc::Seconds{t}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}; }
AdrcDesign with_g(double g) { return {2, adrc::Seconds{1.0}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}}; }
AdrcDesign with_b0(double b0) { return {1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{b0}}; }

TEST(SimTuningCore, RejectsInvalidOrder) {
  for (int order : {0, -1, 3, 4, std::numeric_limits<int>::max(), std::numeric_limits<int>::min()}) {
    EXPECT_EQ(validate(with_order(order)), Status::kInvalidOrder) << order;
    EXPECT_EQ(validate(with_order(order), adrc::Seconds{1e-3}), Status::kInvalidOrder) << order;
  }
  EXPECT_EQ(validate(with_order(1)), Status::kOk);
  EXPECT_EQ(validate(with_order(2)), Status::kOk);
}

TEST(SimTuningCore, RejectsInvalidSettlingTime) {
  // 1e-160: wc^2 overflows; 1e-310: wc itself overflows.
  for (double t : {0.0, -0.0, -1.0, kNaN, kInf, -kInf, 1e-160, 1e-310}) {
    EXPECT_EQ(validate(with_tset(t)), Status::kInvalidSettlingTime) << t;
  }
  EXPECT_EQ(validate(with_tset(1e-100)), Status::kOk);
  EXPECT_EQ(validate(with_tset(1e300)), Status::kOk);
}

TEST(SimTuningCore, RejectsInvalidObserverFactor) {
  // 1e103 with wc = 6: wo^3 overflows.
  for (double g : {0.0, -0.0, -2.0, kNaN, kInf, -kInf, 1e103}) {
    EXPECT_EQ(validate(with_g(g)), Status::kInvalidObserverFactor) << g;
  }
  EXPECT_EQ(validate(with_g(1e-3)), Status::kOk);
  EXPECT_EQ(validate(with_g(1e100)), Status::kOk);
}

TEST(SimTuningCore, RejectsInvalidB0) {
  // 1e-310 is subnormal: 1/b0 overflows.
  for (double b0 : {0.0, -0.0, kNaN, kInf, -kInf, 1e-310, -1e-310}) {
    EXPECT_EQ(validate(with_b0(b0)), Status::kInvalidB0) << b0;
  }
  EXPECT_EQ(validate(with_b0(-1.0)), Status::kOk);  // a negative input gain is a valid model
  EXPECT_EQ(validate(with_b0(1e-300)), Status::kOk);
}

TEST(SimTuningCore, RejectsInvalidSamplePeriod) {
  for (double h : {0.0, -0.0, -1e-3, kNaN, kInf, -kInf}) {
    EXPECT_EQ(validate(with_order(1), adrc::Seconds{h}), Status::kInvalidSamplePeriod) << h;
  }
  // The design is checked first.
  EXPECT_EQ(validate(with_b0(0.0), adrc::Seconds{kNaN}), Status::kInvalidB0);
}

// ---- The bound on h, on both sides ----------------------------------------------
constexpr adrc::Family kFamilies[] = {adrc::Family::kAdrc, adrc::Family::kPidf, adrc::Family::kPidfExact};
constexpr adrc::Latency kLatencies[] = {adrc::Latency::kNone, adrc::Latency::kOneSample};

TEST(SimTuningCore, AcceptsTheSamePeriodBoundOnBothSides) {
  for (int order : {1, 2}) {
    for (double g : {0.05, 0.1, 0.5, 1.0, 1.15, 2.0, 5.0, 10.0, 30.0, 500.0, 2000.0}) {
      for (adrc::Family family : kFamilies) {
        for (adrc::Latency latency : kLatencies) {
          const AdrcDesign d{order, adrc::Seconds{2.0}, adrc::ObserverFactor{g}, adrc::InputGain{-3.0}};
          const double h = adrc::max_sample_period_s(d, family, latency);
          EXPECT_EQ(validate(d, adrc::Seconds{h}, family, latency), Status::kOk) << order << " " << g;
          EXPECT_EQ(validate(d, adrc::Seconds{std::nextafter(h, 0.0)}, family, latency), Status::kOk)
              << order << " " << g;
          EXPECT_EQ(validate(d, adrc::Seconds{std::nextafter(h, kInf)}, family, latency), Status::kSamplePeriodTooLarge)
              << order << " " << g;
          // The table's bound, under the pole-placement caps; the observer's wo h <= 10 does not bind.
          const double wc = (order == 1 ? 4.0 : 6.0) / d.settling_time_s;
          const double x = adrc::max_wc_h(order, g, family, latency);
          EXPECT_LE(x, order == 1 ? adrc::kMaxWcH_Order1 : adrc::kMaxWcH_Order2);
          EXPECT_GT(x, 0.0);
          EXPECT_NEAR(h, x / wc, 1e-15 * h);
          EXPECT_LT(g * x, adrc::kMaxWoH);
        }
      }
      // Adrc and PidfExact run the same loop: one bound. Without a family, the ADRC's without latency.
      const AdrcDesign d{order, adrc::Seconds{1.0}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}};
      EXPECT_EQ(adrc::max_sample_period_s(d, adrc::Family::kPidfExact), adrc::max_sample_period_s(d));
      EXPECT_EQ(validate(d, adrc::Seconds{1e-3}),
                validate(d, adrc::Seconds{1e-3}, adrc::Family::kAdrc, adrc::Latency::kNone));
    }
  }
  // The pole-placement caps, kept from the first bound.
  EXPECT_EQ(adrc::kMaxWcH_Order1, 1.0);
  EXPECT_EQ(adrc::kMaxWcH_Order2, 0.75);
  EXPECT_EQ(adrc::kMaxWoH, 10.0);
}

TEST(SimTuningCore, BoundIsTheTableAtItsNodes) {
  // At a node the bound is the table's entry, between nodes linear in 1/g.
  using adrc::internal::kBoundG;
  using adrc::internal::kBoundWcH;
  for (int i = 0; i < adrc::internal::kBoundNodes; ++i) {
    const double x = std::fmin(kBoundWcH[0][1][0][i], adrc::kMaxWcH_Order2);
    EXPECT_EQ(adrc::max_wc_h(2, kBoundG[i]), x) << kBoundG[i];
  }
  const double g = 2.0 / (1.0 / 5.0 + 1.0 / 7.0);  // midway in 1/g between the nodes 5 and 7
  EXPECT_NEAR(adrc::max_wc_h(1, g, adrc::Family::kPidf), 0.5 * (0.3212 + 0.2421), 1e-12);
  // Above the last node: a constant wo h.
  EXPECT_NEAR(adrc::max_wc_h(1, 1000.0) * 1000.0, adrc::max_wc_h(1, 500.0) * 500.0, 1e-12);
}

}  // namespace
