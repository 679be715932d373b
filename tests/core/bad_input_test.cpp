// Bad input at run time (docs/reliability.md), each with the plant in the
// loop: the command stays inside its limits, nothing in the state is
// corrupted, and the loop recovers afterwards.
// - float: NaN and infinity on every entry point, a sensor glitch of 1e30
//   and of FLT_MAX (arithmetic overflow: fault, held command, restart);
// - Q15: the sensor stuck at either rail (-32768, 32767) for 5000 ticks;
// - full-scale set-point jumps (float and Q15);
// - output limits changed while running (automatic and manual mode);
// - parameters published from another thread while a second thread runs the
//   tick loop (the hand-off of adrc/tick_loop.hpp): no torn parameters.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/tick_loop.hpp"
#include "plant.hpp"
#include "typed_test_names.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::OutputLimits;
using adrc::Q15;
using adrc::Status;

constexpr double kH = 1e-3;
AdrcDesign design(int order) {
  return order == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                    : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}
int settling_ticks(int order) { return order == 1 ? 1000 : 5000; }
adrc::test::Plant plant(int order) { return {order, 1.0, 1.0, 1.0, kH}; }

// ---- Float: NaN, infinity, overflow -----------------------------------------

template <typename C>
struct FloatCase : ::testing::Test {};
using FloatControllers = ::testing::Types<adrc::Adrc1f, adrc::Adrc2f, adrc::Pidf1f, adrc::Pidf2f>;
TYPED_TEST_SUITE(FloatCase, FloatControllers, adrc::test::TypeIndexNames);

template <typename C>
struct OrderOf;
template <typename T, int N>
struct OrderOf<adrc::Adrc<T, N>> {
  static constexpr int kValue = N;
};
template <typename T, int N>
struct OrderOf<adrc::Pidf<T, N>> {
  static constexpr int kValue = N;
};
template <typename C>
int order_of() {
  return OrderOf<C>::kValue;
}

/// Runs n ticks at reference r with measurement y = plant + glitch(k); checks the limits; returns the last y.
template <typename C, typename Glitch>
double run(C& c, adrc::test::Plant& p, float r, int n, const OutputLimits<float>& l, Glitch&& glitch) {
  for (int k = 0; k < n; ++k) {
    const float u = c.step(r, glitch(k, static_cast<float>(p.y())));
    EXPECT_TRUE(u >= l.u_min && u <= l.u_max) << "tick " << k << ": u = " << u;
    p.advance(static_cast<double>(u));
  }
  return p.y();
}

/// The paper's design for an ADRC or a PIDF, with the limits l.
template <typename C>
Status configure_with_limits(C& c, int n, const OutputLimits<float>& l) {
  if constexpr (std::is_same_v<C, adrc::Adrc1f> || std::is_same_v<C, adrc::Adrc2f>) {
    return c.configure(design(n), adrc::Seconds{kH}, l);
  } else {
    adrc::PidfOptions<float> o;
    o.limits = l;
    return c.configure(design(n), adrc::Seconds{kH}, o);
  }
}

TYPED_TEST(FloatCase, NonFiniteInputOnEveryEntryPointChangesNothing) {
  TypeParam c;
  const int n = order_of<TypeParam>();
  const OutputLimits<float> l{-1.9F, 1.9F};
  ASSERT_EQ(configure_with_limits(c, n, l), Status::kOk);
  auto p = plant(n);
  run(c, p, 1.0F, 300, l, [](int, float y) { return y; });
  const TypeParam before = c;
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity()};
  for (float b : bad) {
    EXPECT_EQ(c.step(1.0F, b), before.applied_command());
    EXPECT_EQ(c.step(b, 0.5F), before.applied_command());
    EXPECT_EQ(c.step(1.0F, 0.5F, b), before.applied_command());
    c.set_applied_command(b);
    c.set_manual(b);
    if constexpr (std::is_same_v<TypeParam, adrc::Adrc1f> || std::is_same_v<TypeParam, adrc::Adrc2f>) {
      c.preset(b, 0.0F);
      c.preset(0.0F, b);
      EXPECT_EQ(c.state(), before.state());
    } else {
      EXPECT_EQ(c.integral(), before.integral());
      EXPECT_EQ(c.filtered_measurement(), before.filtered_measurement());
    }
    EXPECT_EQ(c.applied_command(), before.applied_command());
    EXPECT_EQ(c.mode(), adrc::Mode::kAutomatic);
    EXPECT_TRUE(c.fault());
  }
  c.clear_fault();
  EXPECT_NEAR(run(c, p, 1.0F, 3 * settling_ticks(n), l, [](int, float y) { return y; }), 1.0, 1e-3);
  EXPECT_FALSE(c.fault());
}

TYPED_TEST(FloatCase, SensorGlitchOf1e30IsSurvivedWithinTheLimits) {
  TypeParam c;
  const int n = order_of<TypeParam>();
  const OutputLimits<float> l{-1.9F, 1.9F, adrc::PerSecond{50.0}};
  ASSERT_EQ(configure_with_limits(c, n, l), Status::kOk);
  auto p = plant(n);
  run(c, p, 1.0F, 2 * settling_ticks(n), l, [](int, float y) { return y; });
  run(c, p, 1.0F, 3, l, [](int, float) { return 1e30F; });  // three ticks of a wild sample
  EXPECT_FALSE(c.fault());  // 1e30 times the gains still fits in float: no overflow
  EXPECT_NEAR(run(c, p, 1.0F, 8 * settling_ticks(n), l, [](int, float y) { return y; }), 1.0, 1e-3);
}

TYPED_TEST(FloatCase, OverflowRaisesFaultHoldsTheCommandAndRecovers) {
  TypeParam c;
  const int n = order_of<TypeParam>();
  const OutputLimits<float> l{-1.9F, 1.9F};
  ASSERT_EQ(configure_with_limits(c, n, l), Status::kOk);
  auto p = plant(n);
  run(c, p, 1.0F, 2 * settling_ticks(n), l, [](int, float y) { return y; });
  // FLT_MAX (finite) times an observer or filter gain above 1 overflows float.
  run(c, p, 1.0F, 2, l, [](int, float) { return std::numeric_limits<float>::max(); });
  EXPECT_TRUE(c.fault());
  EXPECT_TRUE(std::isfinite(c.applied_command()));
  // The first real samples still meet the huge estimates (and may overflow
  // once more); after that the restarted observer or filter is sane.
  run(c, p, 1.0F, 10, l, [](int, float y) { return y; });
  c.clear_fault();
  EXPECT_NEAR(run(c, p, 1.0F, 4 * settling_ticks(n), l, [](int, float y) { return y; }), 1.0, 1e-3);
  EXPECT_FALSE(c.fault());
}

TYPED_TEST(FloatCase, FullScaleSetpointJumpsStayWithinTheLimitsAndSettle) {
  TypeParam c;
  const int n = order_of<TypeParam>();
  const OutputLimits<float> l{-2.0F, 2.0F, adrc::PerSecond{100.0}};
  ASSERT_EQ(configure_with_limits(c, n, l), Status::kOk);
  auto p = plant(n);
  float last = c.applied_command();
  for (int jump = 0; jump < 20; ++jump) {
    const float r = jump % 2 == 0 ? 1.9F : -1.9F;
    for (int k = 0; k < 200; ++k) {
      const float u = c.step(r, static_cast<float>(p.y()));
      ASSERT_TRUE(u >= l.u_min && u <= l.u_max);
      ASSERT_LE(std::fabs(u - last), 0.1F * 1.0001F);  // 100 per s at 1 ms
      last = u;
      p.advance(static_cast<double>(u));
    }
  }
  EXPECT_NEAR(run(c, p, 1.0F, 4 * settling_ticks(n), l, [](int, float y) { return y; }), 1.0, 1e-3);
  EXPECT_FALSE(c.fault());
}

TYPED_TEST(FloatCase, LimitsChangedWhileRunningHoldFromTheNextTick) {
  TypeParam c;
  const int n = order_of<TypeParam>();
  const OutputLimits<float> wide{-5.0F, 5.0F};
  if constexpr (std::is_same_v<TypeParam, adrc::Adrc1f> || std::is_same_v<TypeParam, adrc::Adrc2f>) {
    ASSERT_EQ(c.configure(design(n), adrc::Seconds{kH}, wide), Status::kOk);
  } else {
    adrc::PidfOptions<float> o;
    o.limits = wide;
    ASSERT_EQ(c.configure(design(n), adrc::Seconds{kH}, o), Status::kOk);
  }
  auto p = plant(n);
  run(c, p, 1.5F, 2 * settling_ticks(n), wide, [](int, float y) { return y; });  // u settles at 1.5
  // Narrower than the command in force: the very next command obeys them.
  const OutputLimits<float> narrow{-0.5F, 0.5F, adrc::PerSecond{10.0}};
  ASSERT_EQ(c.set_limits(narrow), Status::kOk);
  run(c, p, 1.5F, 100, narrow, [](int, float y) { return y; });
  EXPECT_EQ(c.applied_command(), 0.5F);  // saturated: the plant cannot reach 1.5
  // Manual mode, then limits narrower than the manual command.
  c.set_manual(0.4F);
  EXPECT_EQ(c.step(1.5F, static_cast<float>(p.y())), 0.4F);
  ASSERT_EQ(c.set_limits({-0.2F, 0.2F}), Status::kOk);
  EXPECT_EQ(c.step(1.5F, static_cast<float>(p.y())), 0.2F);
  // An external clamp reported outside the limits: the manual output still obeys them.
  c.set_applied_command(3.0F);
  EXPECT_EQ(c.step(1.5F, static_cast<float>(p.y())), 0.2F);
  // Back to automatic with wide limits and a rate limit: moves at the rate, then settles.
  ASSERT_EQ(c.set_limits({-5.0F, 5.0F, adrc::PerSecond{10.0}}), Status::kOk);
  c.set_automatic();
  float last = c.applied_command();
  for (int k = 0; k < 3 * settling_ticks(n); ++k) {
    const float u = c.step(1.5F, static_cast<float>(p.y()));
    ASSERT_LE(std::fabs(u - last), 0.01F * 1.0001F);
    last = u;
    p.advance(static_cast<double>(u));
  }
  EXPECT_NEAR(p.y(), 1.5, 1e-3);
}

// ---- Q15: rails, set-point jumps, limits ------------------------------------

constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{2.0}, adrc::UFullScale{2.0}};  // |y| and |u| up to 2
const OutputLimits<double> kQ15Limits{-1.9, 1.9};

template <typename C>
struct Q15Case : ::testing::Test {};
template <int N, adrc::Q15Precision P = adrc::Q15Precision::kStandard>
struct Q15AdrcOf {
  using Ctrl = adrc::Q15Adrc<N, P>;
  static constexpr int kOrder = N;
  static auto make(const OutputLimits<double>& l) {
    return adrc::design_q15_adrc<N>(design(N), adrc::Seconds{kH}, kScaling, l);
  }
};
template <int N, adrc::Q15Precision P = adrc::Q15Precision::kStandard>
struct Q15PidfOf {
  using Ctrl = adrc::Q15Pidf<N, P>;
  static constexpr int kOrder = N;
  static auto make(const OutputLimits<double>& l) {
    return adrc::design_q15_pidf<N>(design(N), adrc::Seconds{kH}, kScaling, l);
  }
};
using Q15Controllers = ::testing::Types<Q15AdrcOf<1>, Q15AdrcOf<2>, Q15PidfOf<1>, Q15PidfOf<2>, Q15AdrcOf<1, adrc::Q15Precision::kExtended>,
                                        Q15AdrcOf<2, adrc::Q15Precision::kExtended>, Q15PidfOf<1, adrc::Q15Precision::kExtended>,
                                        Q15PidfOf<2, adrc::Q15Precision::kExtended>>;
TYPED_TEST_SUITE(Q15Case, Q15Controllers, adrc::test::TypeIndexNames);

/// n ticks of the Q15 loop; `sensor(k, y)` gives the Q15 measurement. Checks the limits.
template <typename Ctrl, typename Sensor>
void run_q15(Ctrl& c, adrc::test::Plant& p, double r, int n, const OutputLimits<double>& l, Sensor&& sensor) {
  const Q15 rq = Q15::from_double(r / kScaling.y_full_scale);
  for (int k = 0; k < n; ++k) {
    const Q15 u = c.step(rq, sensor(k, Q15::from_double(p.y() / kScaling.y_full_scale)));
    const double ue = u.to_double() * kScaling.u_full_scale;
    // The limits as the design holds them: rounded to the nearest Q15 value (half an LSB).
    const double half_lsb = 0.5 * kScaling.u_full_scale / 32768.0;
    ASSERT_TRUE(ue >= l.u_min - half_lsb && ue <= l.u_max + half_lsb) << "tick " << k << ": u = " << ue;
    p.advance(ue);
  }
}

TYPED_TEST(Q15Case, SensorStuckAtEitherRailFor5000TicksThenRecovers) {
  constexpr int n = TypeParam::kOrder;
  for (const std::int16_t rail : {std::int16_t{INT16_MIN}, std::int16_t{INT16_MAX}}) {
    SCOPED_TRACE(rail);
    typename TypeParam::Ctrl c;
    ASSERT_EQ(c.configure(TypeParam::make(kQ15Limits)), Status::kOk);
    auto p = plant(n);
    const auto real = [](int, Q15 y) { return y; };
    run_q15(c, p, 1.0, 3 * settling_ticks(n), kQ15Limits, real);
    const std::int16_t settled = c.applied_command().raw();
    run_q15(c, p, 1.0, 5000, kQ15Limits, [rail](int, Q15) { return Q15::from_raw(rail); });
    // The controller pushed against the stuck reading as far as the limits allow.
    EXPECT_EQ(c.applied_command().raw(), rail < 0 ? Q15::from_double(1.9 / 2.0).raw() : Q15::from_double(-1.9 / 2.0).raw());
    // Released: back at the reference within 4 settling times, with the command it had before.
    run_q15(c, p, 1.0, 4 * settling_ticks(n), kQ15Limits, real);
    EXPECT_NEAR(p.y(), 1.0, 2e-3);
    EXPECT_NEAR(c.applied_command().raw(), settled, 64);  // the quantisation's dither of the command
  }
}

TYPED_TEST(Q15Case, FullScaleSetpointJumpsStayWithinTheLimitsAndSettle) {
  constexpr int n = TypeParam::kOrder;
  typename TypeParam::Ctrl c;
  ASSERT_EQ(c.configure(TypeParam::make({-2.0, 2.0, adrc::PerSecond{100.0}})),
            Status::kOk);  // the whole Q15 range, 0.1 per tick
  auto p = plant(n);
  std::int16_t last = 0;
  for (int jump = 0; jump < 20; ++jump) {
    const Q15 r = Q15::from_raw(jump % 2 == 0 ? INT16_MAX : INT16_MIN);
    for (int k = 0; k < 200; ++k) {
      const Q15 u = c.step(r, Q15::from_double(p.y() / kScaling.y_full_scale));
      ASSERT_LE(std::abs(u.raw() - last), 1639);  // 0.1 / 2 of full scale, rounded up
      last = u.raw();
      p.advance(u.to_double() * kScaling.u_full_scale);
    }
  }
  run_q15(c, p, 1.0, 4 * settling_ticks(n), {-2.0, 2.0}, [](int, Q15 y) { return y; });
  EXPECT_NEAR(p.y(), 1.0, 2e-3);
}

TYPED_TEST(Q15Case, LimitsChangedByApplyHoldFromTheNextTick) {
  constexpr int n = TypeParam::kOrder;
  typename TypeParam::Ctrl c;
  ASSERT_EQ(c.configure(TypeParam::make({-1.9, 1.9})), Status::kOk);
  auto p = plant(n);
  run_q15(c, p, 1.5, 3 * settling_ticks(n), {-1.9, 1.9}, [](int, Q15 y) { return y; });
  const OutputLimits<double> narrow{-0.5, 0.5};
  ASSERT_EQ(c.apply(TypeParam::make(narrow)), Status::kOk);
  run_q15(c, p, 1.5, 200, narrow, [](int, Q15 y) { return y; });
  EXPECT_EQ(c.applied_command().raw(), Q15::from_double(0.25).raw());
  // Manual, then narrower limits and an external clamp outside them.
  c.set_manual(Q15::from_double(0.2));
  const OutputLimits<double> narrower{-0.2, 0.2};
  ASSERT_EQ(c.apply(TypeParam::make(narrower)), Status::kOk);
  run_q15(c, p, 1.5, 10, narrower, [](int, Q15 y) { return y; });
  c.set_applied_command(Q15::from_double(0.9));
  run_q15(c, p, 1.5, 10, narrower, [](int, Q15 y) { return y; });
  EXPECT_EQ(c.applied_command().raw(), Q15::from_double(0.1).raw());
  // Automatic again with the full limits: settles.
  ASSERT_EQ(c.apply(TypeParam::make({-1.9, 1.9})), Status::kOk);
  c.set_automatic();
  run_q15(c, p, 1.5, 4 * settling_ticks(n), {-1.9, 1.9}, [](int, Q15 y) { return y; });
  EXPECT_NEAR(p.y(), 1.5, 2e-3);
}

// ---- Parameters published from another thread --------------------------------

/// What main publishes: a set-point and limits, all derived from one sequence
/// number, so that a step can tell a torn copy from a whole one.
struct Params {
  std::uint32_t sequence = 0;
  float setpoint = 0.0F;
  float u_min = -1.0F;
  float u_max = 1.0F;
  std::uint32_t check = 0;  ///< ~sequence
};

Params params_for(std::uint32_t s) {
  Params p;
  p.sequence = s;
  p.setpoint = static_cast<float>(s % 100U) * 0.01F;
  p.u_min = -1.0F - static_cast<float>(s % 7U) * 0.1F;
  p.u_max = 1.0F + static_cast<float>(s % 5U) * 0.1F;
  p.check = ~s;
  return p;
}

bool whole(const Params& p) {
  const Params q = params_for(p.sequence);
  return p.check == q.check && p.setpoint == q.setpoint && p.u_min == q.u_min && p.u_max == q.u_max;
}

struct Clock {
  std::uint32_t now() const { return 0; }
};

/// The tick's application: the ADRC with the published limits applied inside
/// the tick (reconfiguration never runs concurrently with step()).
struct App {
  adrc::Adrc1f ctrl;
  adrc::test::Plant plant{1, 1.0, 1.0, 1.0, kH};
  std::uint32_t applied = 0;
  std::uint64_t torn = 0;
  std::uint64_t outside = 0;
  std::uint64_t backwards = 0;
  std::uint64_t steps = 0;
  float last_u = 0.0F;
  float u_min = -1.0F, u_max = 1.0F;

  float measure() const { return static_cast<float>(plant.y()); }
  float step(const Params& p, float y) {
    ++steps;
    if (!whole(p)) ++torn;
    if (p.sequence < applied) ++backwards;  // an older publication after a newer one
    if (p.sequence != applied) {
      applied = p.sequence;
      u_min = p.u_min;
      u_max = p.u_max;
      if (ctrl.set_limits({p.u_min, p.u_max}) != Status::kOk) ++torn;
    }
    const float u = ctrl.step(p.setpoint, y);
    if (u < u_min || u > u_max) ++outside;
    return u;
  }
  void actuate(float u) {
    last_u = u;
    plant.advance(static_cast<double>(u));
  }
};

TEST(TickLoopThreads, PublicationsFromAnotherThreadAreNeverTorn) {
  // The single-core rules of tick_loop.hpp on two host threads: the tick
  // thread runs on_tick() (the "interrupt"); the writer publishes while ticks
  // run, but never starts a publication while a tick is running, which is
  // what a main context that the tick preempts cannot do either. A tick may
  // still start during a publication (preempting the writer), the case the
  // double buffer is for.
  App app;
  Clock clock;
  ASSERT_EQ(app.ctrl.configure(design(1), adrc::Seconds{kH}, {-1.0F, 1.0F}), Status::kOk);
  adrc::TickLoop<Params, App, Clock> loop(app, clock, adrc::TickLoopConfig{1000}, params_for(0));
  std::atomic<bool> in_tick{false};
  std::atomic<bool> done{false};
  std::atomic<unsigned> idle_sink{0};
  constexpr int kTicks = 100000;

  std::thread tick([&] {
    for (int k = 0; k < kTicks; ++k) {
      in_tick.store(true, std::memory_order_seq_cst);
      std::atomic_thread_fence(std::memory_order_seq_cst);
      loop.on_tick(static_cast<std::uint32_t>(k) * 1000U);
      in_tick.store(false, std::memory_order_seq_cst);
      for (int idle = 0; idle < 200; ++idle) idle_sink.fetch_add(1, std::memory_order_relaxed);  // the rest of the period
    }
    done.store(true);
  });
  std::uint32_t published = 0;
  std::thread writer([&] {
    while (!done.load()) {
      std::atomic_thread_fence(std::memory_order_seq_cst);
      if (in_tick.load(std::memory_order_seq_cst)) continue;  // the tick preempts us, never the reverse
      published = loop.publish(params_for(published + 1U));
    }
  });
  tick.join();
  writer.join();

  EXPECT_EQ(app.steps, static_cast<std::uint64_t>(kTicks));
  EXPECT_EQ(app.torn, 0U);
  EXPECT_EQ(app.backwards, 0U);
  EXPECT_EQ(app.outside, 0U);
  EXPECT_GT(loop.applied_sequence(), 100U) << "the writer must have published while ticks ran";
  EXPECT_TRUE(std::isfinite(app.last_u));
  std::printf("[          ] %d ticks, %u publications, %u taken up by a tick\n", kTicks, published,
              loop.applied_sequence());
}


// The return to automatic continues from the applied command; an applied
// command reported at T's largest value (set_applied_command(FLT_MAX)) put
// that target out of reach of the law in T, and the Adrc's first automatic
// tick returned +inf (found by fuzz_c_api). Now every family holds it with
// fault() raised, and the command stays finite.
template <typename Ctrl>
void resume_from_the_largest_applied_command() {
  using T = std::decay_t<decltype(std::declval<Ctrl>().applied_command())>;
  constexpr int n = Ctrl::kOrder;
  const adrc::AdrcDesign d{n, adrc::Seconds{n == 1 ? 0.5 : 1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  for (const T big : {std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest()}) {
    Ctrl c;
    ASSERT_EQ(c.configure(d, adrc::Seconds{1e-3}), adrc::Status::kOk);
    for (int k = 0; k < 5; ++k) (void)c.step(T(0.6), T(-1.2));
    c.set_manual(T(0.1));
    (void)c.step(T(0.6), T(-1.2));
    c.set_automatic();
    c.set_applied_command(big);
    for (int k = 0; k < 5; ++k) {
      const T u = c.step(T(-2), T(0));
      ASSERT_TRUE(std::isfinite(u)) << "tick " << k;
    }
  }
}
TEST(BadInput, TheReturnToAutomaticFromTheLargestAppliedCommandStaysFinite) {
  resume_from_the_largest_applied_command<adrc::Adrc<float, 1>>();
  resume_from_the_largest_applied_command<adrc::Adrc<float, 2>>();
  resume_from_the_largest_applied_command<adrc::Adrc<double, 1>>();
  resume_from_the_largest_applied_command<adrc::Adrc<double, 2>>();
  resume_from_the_largest_applied_command<adrc::Pidf<float, 1>>();
  resume_from_the_largest_applied_command<adrc::Pidf<float, 2>>();
}

}  // namespace
