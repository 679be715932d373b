// Implausible measurements: the optional measurement range of every family
// and arithmetic (set_measurement_range), and finite samples so large that
// T overflows. A sample outside the range, or not finite, raises fault(),
// holds the last command and leaves the state untouched; no family
// restarts its observer or filter from such a sample.
//
// - RlPlantGlitch: the current loop of the brief (RL plant of order 1,
//   b0 = 1000, Tset 5 ms, g = 5, limits +-24 V, h = 100 us, r = 10 A, sensor
//   full scale +-50 A, range +-30 A): glitches of 1e20, 3e38 and +-full scale,
//   one sample and a burst of ten. With the range: the command never leaves
//   its pre-glitch value during the glitch, and y is back within 1 % of r
//   one settling time after it. Without it, what happens is printed (the
//   table of docs/reliability.md) and the 3e38 case must hold the command
//   and keep the state (before: the observer or filter restarted from the
//   sample, 30 ms at full voltage).
// - Property (random designs: orders 1 and 2, b0 of both signs, h from 1 us
//   to 10 ms, limits off, loose and tight; bursts of 1 to 10 implausible
//   samples, NaN and infinities included): with the range, every command
//   in the glitch is the pre-glitch one bit for bit and afterwards the
//   controller runs exactly as a copy that never saw the glitch.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "controller_wrappers.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Q15;
using adrc::Status;
using adrc::test::Fixed;
using adrc::test::Floating;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The scaling of the Q15 controllers here: y at 50 (the sensor's full scale), u at 24.
constexpr double kY = 50.0, kU = 24.0;

template <class W>
struct Io;

template <class Ctrl, class T>
struct Io<Floating<Ctrl, T>> {
  static constexpr bool kQ15 = false;
  using Signal = T;
  static Signal in(double v) { return static_cast<T>(v); }
  static double out(Signal v) { return static_cast<double>(v); }
  static auto set(const AdrcDesign& d, double h, double lo, double hi) { return Floating<Ctrl, T>::designed(d, h, lo, hi); }
  static Status range(Ctrl& c, double lo, double hi) { return c.set_measurement_range(static_cast<T>(lo), static_cast<T>(hi)); }
  static bool same(Signal a, Signal b) { return std::memcmp(&a, &b, sizeof a) == 0; }
};

template <class Ctrl>
struct Io<Fixed<Ctrl>> {
  static constexpr bool kQ15 = true;
  using Signal = Q15;
  static adrc::Q15Scaling scaling() { return {adrc::YFullScale{kY}, adrc::UFullScale{kU}}; }
  static Signal in(double v) { return Q15::from_double(v / kY); }  // saturates: a Q15 sample is within full scale
  static double out(Signal v) { return v.to_double() * kU; }
  static auto set(const AdrcDesign& d, double h, double lo, double hi) {
    return Ctrl::design(d, adrc::Seconds{h}, scaling(),
                        adrc::OutputLimits<double>{std::isfinite(lo) ? lo : -kU, std::isfinite(hi) ? hi : kU});
  }
  static Status range(Ctrl& c, double lo, double hi) { return c.set_measurement_range(in(lo), in(hi)); }
  static bool same(Signal a, Signal b) { return a.raw() == b.raw(); }
};

template <class W>
class Implausible : public ::testing::Test {};
TYPED_TEST_SUITE(Implausible, adrc::test::AllControllers, adrc::test::TypeIndexNames);

// ---- The current loop ---------------------------------------------------------
struct Glitch {
  const char* name;
  double value;
  int ticks;
};
constexpr double kFullScale = 50.0;
const Glitch kGlitches[] = {{"1e20 x1", 1e20, 1},          {"1e20 x10", 1e20, 10},
                            {"3e38 x1", 3e38, 1},          {"3e38 x10", 3e38, 10},
                            {"+full scale x1", kFullScale, 1}, {"+full scale x10", kFullScale, 10},
                            {"-full scale x1", -kFullScale, 1}, {"-full scale x10", -kFullScale, 10}};

TYPED_TEST(Implausible, RlPlantGlitchIsHeldWithTheRangeAndReportedWithout) {
  using IoW = Io<TypeParam>;
  using Ctrl = decltype(TypeParam{}.c);
  if constexpr (adrc::test::order_of<TypeParam>() != 1) {
    GTEST_SKIP() << "the current loop is of order 1";
  } else {
    constexpr double kH = 1e-4, kR = 10.0, kRange = 30.0;
    constexpr int kSettleTicks = 50;  // Tset = 5 ms
    const AdrcDesign design{1, adrc::Seconds{0.005}, adrc::ObserverFactor{5}, adrc::InputGain{1000}};
    const auto set = IoW::set(design, kH, -24.0, 24.0);
    ASSERT_EQ(set.status, Status::kOk);
    for (const bool with_range : {true, false}) {
      for (const Glitch& g : kGlitches) {
        if (IoW::kQ15 && std::fabs(g.value) > kFullScale) continue;  // a Q15 sample cannot exceed full scale
        Ctrl c;
        const Status configured = c.configure(set);
        if (configured == Status::kQ15NeedsExtendedPrecision) GTEST_SKIP() << "the extended type runs this design";
        ASSERT_EQ(configured, Status::kOk);
        if (with_range) {
          ASSERT_EQ(IoW::range(c, -kRange, kRange), Status::kOk);
        }
        adrc::test::Plant plant(1, 1.0, 1e-3, 1.0, kH);  // L = 1 mH, R = 1 Ohm: K = 1, T = 1 ms, b0 = K / T
        typename IoW::Signal u{};
        for (int k = 0; k < 8 * kSettleTicks; ++k) plant.advance(IoW::out(u = c.step(IoW::in(kR), IoW::in(plant.y()))));
        ASSERT_NEAR(plant.y(), kR, 0.01 * kR) << g.name;
        ASSERT_FALSE(c.fault());
        const auto u_pre = u;
        const Ctrl before = c;
        double worst = 0.0;
        for (int k = 0; k < g.ticks; ++k) {
          u = c.step(IoW::in(kR), IoW::in(g.value));
          worst = std::fmax(worst, std::fabs(IoW::out(u) - IoW::out(u_pre)));
          if (with_range) {
            ASSERT_TRUE(IoW::same(u, u_pre)) << g.name << ": the command left its pre-glitch value";
            EXPECT_TRUE(c.fault()) << g.name;
          }
          plant.advance(IoW::out(u));
        }
        if (g.value == 3e38 && std::is_same_v<typename IoW::Signal, float>) {
          // Without a range too (float): T overflows, the command is held and the
          // state is the one before (the observer or filter does not restart).
          EXPECT_TRUE(c.fault()) << g.name;
          EXPECT_EQ(worst, 0.0) << g.name << ": the command moved";
          Ctrl twin = before;  // the same state: the same next command
          EXPECT_TRUE(IoW::same(twin.step(IoW::in(kR), IoW::in(plant.y())), Ctrl(c).step(IoW::in(kR), IoW::in(plant.y()))))
              << g.name << ": the state changed";
        }
        int back = -1;
        double y_dev = 0.0;
        for (int k = 0; k < 40 * kSettleTicks; ++k) {
          plant.advance(IoW::out(c.step(IoW::in(kR), IoW::in(plant.y()))));
          const double dev = std::fabs(plant.y() - kR);
          y_dev = std::fmax(y_dev, dev);
          if (dev > 0.01 * kR) back = -1;
          else if (back < 0) back = k + 1;
        }
        if (with_range) {
          EXPECT_GE(back, 0) << g.name;
          EXPECT_LE(back, kSettleTicks) << g.name << ": not within 1 % of r one settling time after the glitch";
        } else {
          std::printf("RL glitch, no range: %-16s max |u - u_pre| during it %6.2f V, max |y - r| after %8.3g A, "
                      "within 1 %% of r after %d ticks (%s)\n",
                      g.name, worst, y_dev, back, IoW::kQ15 ? "Q15" : (sizeof(typename IoW::Signal) == 4 ? "float" : "double"));
        }
      }
    }
  }
}

// ---- Refusals ------------------------------------------------------------------
TYPED_TEST(Implausible, AnInvalidRangeIsRefusedAndChangesNothing) {
  using IoW = Io<TypeParam>;
  using Ctrl = decltype(TypeParam{}.c);
  constexpr int kOrder = adrc::test::order_of<TypeParam>();
  const AdrcDesign design{kOrder, adrc::Seconds{kOrder == 1 ? 1.0 : 4.0}, adrc::ObserverFactor{10}, adrc::InputGain{1}};
  Ctrl c;
  const Status configured = c.configure(IoW::set(design, 1e-3, -2.0, 2.0));
  if (configured == Status::kQ15NeedsExtendedPrecision) GTEST_SKIP() << "the extended type runs this design";
  ASSERT_EQ(configured, Status::kOk);
  ASSERT_EQ(IoW::range(c, -1.0, 1.0), Status::kOk);
  EXPECT_EQ(IoW::range(c, 1.0, -1.0), Status::kInvalidLimits);
  if constexpr (!IoW::kQ15) {
    EXPECT_EQ(IoW::range(c, kNan, 1.0), Status::kInvalidLimits);
    EXPECT_EQ(IoW::range(c, -1.0, kNan), Status::kInvalidLimits);
    EXPECT_EQ(IoW::range(c, 1.0, 1.0), Status::kInvalidLimits);
  }
  EXPECT_TRUE(IoW::same(c.measurement_min(), IoW::in(-1.0)));
  EXPECT_TRUE(IoW::same(c.measurement_max(), IoW::in(1.0)));
  // Still in force: 1.5 is outside.
  (void)c.step(IoW::in(0.5), IoW::in(1.5));
  EXPECT_TRUE(c.fault());
}

// ---- Property: random designs, bursts of implausible samples -------------------
struct Case {
  AdrcDesign design;
  double h = 1e-3;
  double plant_gain = 1.0;
  double r = 1.0;
  double lo = -kInf, hi = kInf;
  double y_lo = -2.0, y_hi = 2.0;  // the range
  int warm_ticks = 100;
  int burst = 1;
};

Case draw(std::mt19937_64& rng, int order) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Case c;
  const adrc::test::RandomDesign d = adrc::test::draw_design(rng, order);
  c.design = d.design;
  c.h = adrc::test::draw_sample_period_s(rng);
  c.plant_gain = adrc::test::draw_plant_gain(rng, d);
  c.r = (u01(rng) < 0.5 ? -1.0 : 1.0) * (0.3 + 0.7 * u01(rng));
  const double u_ss = std::fabs(c.r / c.plant_gain);
  const double span = adrc::test::draw_limit_span(rng, u_ss);
  c.lo = -span;
  c.hi = span;
  c.y_lo = -1.5 - u01(rng);
  c.y_hi = 1.5 + u01(rng);
  c.warm_ticks = 20 + static_cast<int>(u01(rng) * 300.0);
  c.burst = 1 + static_cast<int>(u01(rng) * 10.0);
  return c;
}

TYPED_TEST(Implausible, ABurstOutsideTheRangeHoldsTheCommandAndLeavesTheStateUntouched) {
  using IoW = Io<TypeParam>;
  using Ctrl = decltype(TypeParam{}.c);
  constexpr int kOrder = adrc::test::order_of<TypeParam>();
  std::mt19937_64 rng(9100 + 10 * kOrder);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double glitches_float[] = {kNan, kInf, -kInf, 3e38, -3e38, 1e20, -1e20, 2.9, -2.9, 40.0};
  const double glitches_q15[] = {kY, -kY, 2.9, -2.9, 40.0, -49.0};
  int cases = 0;
  for (int n = 0; n < 80 && cases < 30; ++n) {
    const Case k = draw(rng, kOrder);
    const auto set = IoW::set(k.design, k.h, k.lo, k.hi);
    Ctrl c;
    if (set.status != Status::kOk || c.configure(set) != Status::kOk) continue;
    ASSERT_EQ(IoW::range(c, k.y_lo, k.y_hi), Status::kOk);
    ++cases;
    adrc::test::Plant plant(kOrder, k.plant_gain, 1.0, 1.0, k.h);
    typename IoW::Signal u{};
    for (int i = 0; i < k.warm_ticks; ++i) plant.advance(IoW::out(u = c.step(IoW::in(k.r), IoW::in(plant.y()))));
    if (!(plant.y() > k.y_lo && plant.y() < k.y_hi)) continue;  // the plant itself left the range: not this test
    const bool fault_before = c.fault();
    const Ctrl clean = c;  // never sees the glitch
    const auto u_pre = u;
    for (int i = 0; i < k.burst; ++i) {
      const double v = IoW::kQ15 ? glitches_q15[static_cast<std::size_t>(u01(rng) * 6.0)]
                                 : glitches_float[static_cast<std::size_t>(u01(rng) * 10.0)];
      u = c.step(IoW::in(k.r), IoW::in(v));
      ASSERT_TRUE(IoW::same(u, u_pre)) << "case " << n << " glitch " << v;
      ASSERT_TRUE(c.fault());
      plant.advance(IoW::out(u));
    }
    Ctrl twin = clean;
    for (int i = 0; i < 200; ++i) {
      const auto y = IoW::in(plant.y());
      const auto ua = c.step(IoW::in(k.r), y);
      ASSERT_TRUE(IoW::same(ua, twin.step(IoW::in(k.r), y))) << "case " << n << " tick " << i << " after the glitch";
      plant.advance(IoW::out(ua));
    }
    static_cast<void>(fault_before);
  }
  EXPECT_GE(cases, 8);
}

// Without a range: finite samples so large that T overflows (float and
// double) hold the command and leave the state untouched in every family
// (before, the observer or filter restarted from the sample).
TYPED_TEST(Implausible, AnOverflowingSampleLeavesTheStateUntouchedWithoutARange) {
  using IoW = Io<TypeParam>;
  using Ctrl = decltype(TypeParam{}.c);
  if constexpr (IoW::kQ15) {
    GTEST_SKIP() << "a Q15 sample cannot overflow";
  } else {
    constexpr int kOrder = adrc::test::order_of<TypeParam>();
    using T = typename IoW::Signal;
    std::mt19937_64 rng(9300 + kOrder);
    int cases = 0, overflowing = 0;
    for (int n = 0; n < 60 && cases < 20; ++n) {
      const Case k = draw(rng, kOrder);
      const auto set = IoW::set(k.design, k.h, k.lo, k.hi);
      Ctrl c;
      if (set.status != Status::kOk || c.configure(set) != Status::kOk) continue;
      ++cases;
      adrc::test::Plant plant(kOrder, k.plant_gain, 1.0, 1.0, k.h);
      T u{};
      for (int i = 0; i < k.warm_ticks; ++i) plant.advance(IoW::out(u = c.step(IoW::in(k.r), IoW::in(plant.y()))));
      const Ctrl clean = c;
      const T u_pre = u;
      const T huge = std::numeric_limits<T>::max();
      // Only where T overflows (the design's gains times the sample): a
      // sample that does not overflow is a measurement like any other here.
      Ctrl probe = c;
      (void)probe.step(IoW::in(k.r), huge);
      if (!probe.fault()) continue;
      ++overflowing;
      for (int i = 0; i < k.burst; ++i) {
        const T got = c.step(IoW::in(k.r), huge);
        ASSERT_TRUE(IoW::same(got, u_pre)) << "case " << n;
        ASSERT_TRUE(c.fault());
      }
      Ctrl twin = clean;
      for (int i = 0; i < 50; ++i) {
        const T y = IoW::in(plant.y());
        const T ua = c.step(IoW::in(k.r), y);
        ASSERT_TRUE(IoW::same(ua, twin.step(IoW::in(k.r), y))) << "case " << n << " tick " << i;
        plant.advance(IoW::out(ua));
      }
    }
    EXPECT_GE(cases, 8);
    EXPECT_GE(overflowing, 4) << "too few designs overflow at the largest sample";
  }
}

}  // namespace
