// adrc/relay_tuner.hpp without the reference models: each abort cause on a
// plant that provokes it, the refused configurations, the float coefficient
// set against Adrc<T, N>::design(), the bumpless hand-over, and the
// integer-only Q15 experiment against the float one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "adrc/q15_design.hpp"
#include "adrc/relay_tuner.hpp"
#include "plant.hpp"

namespace {

using adrc::RelayConfig;
using adrc::RelayStatus;
using adrc::RelayTuner;

// K e^(-s L) / (T s + 1), L a whole number of ticks (<= 64).
struct DelayedFirstOrder {
  DelayedFirstOrder(double gain, double time_constant_s, int delay_ticks, double h)
      : plant(1, gain, time_constant_s, 1.0, h), delay(delay_ticks) {}
  double y() const { return plant.y(); }
  void advance(double u) {
    buffer[static_cast<std::size_t>(head)] = u;
    head = (head + 1) % (delay + 1);
    plant.advance(buffer[static_cast<std::size_t>(head)]);
  }
  adrc::test::Plant plant;
  int delay;
  int head = 0;
  std::array<double, 65> buffer{};
};

RelayConfig<double> base_config() {
  RelayConfig<double> c;
  c.sample_period_s = 0.01;
  c.bias = 0.0;
  c.amplitude_up = 1.0;
  c.amplitude_down = 0.6;
  c.hysteresis = 0.01;
  c.quiet_ticks = 10;
  c.timeout_ticks = 5000;
  return c;
}

// Runs the tuner on the plant until it stops; returns the ticks run.
template <typename Tuner, typename P>
int run(Tuner& tuner, P& plant, int max_ticks = 100000, double y_offset = 0.0) {
  int k = 0;
  while (tuner.status() == RelayStatus::kRunning && k < max_ticks) {
    const double u = static_cast<double>(tuner.step(static_cast<decltype(tuner.config().bias)>(plant.y() + y_offset)));
    plant.advance(u);
    ++k;
  }
  return k;
}

TEST(RelayTuner, FinishesOnADelayedFirstOrderPlantWithADesign) {
  RelayTuner<double> t;
  ASSERT_EQ(t.configure(base_config()), RelayStatus::kRunning);
  DelayedFirstOrder p(2.0, 1.0, 20, 0.01);
  run(t, p);
  ASSERT_EQ(t.status(), RelayStatus::kDone);
  const auto& r = t.result();
  EXPECT_EQ(r.measurement.gain_sign, 1);
  EXPECT_TRUE(r.measurement.gain_determined);
  EXPECT_EQ(r.model.kind, adrc::RelayModel::kFopdt);
  EXPECT_NEAR(r.model.gain, 2.0, 0.1);
  EXPECT_NEAR(r.model.delay_s, 0.2, 0.04);
  // The design: the dead-time rule with the margin, b0 from the model.
  EXPECT_EQ(r.design.order, 1);
  EXPECT_DOUBLE_EQ(r.design.settling_time_s, 1.0 * 26.0 * (r.model.delay_s + 0.01));  // tset_margin 1, g 5
  EXPECT_DOUBLE_EQ(r.design.b0, 1.5 * r.model.b0);  // b0_factor 1.5
  EXPECT_EQ(adrc::validate(adrc::AdrcDesign{1, adrc::Seconds{r.design.settling_time_s},
                                            adrc::ObserverFactor{r.design.observer_factor},
                                            adrc::InputGain{r.design.b0}},
                           adrc::Seconds{0.01}),
            adrc::Status::kOk);
}

TEST(RelayTuner, AbortsWhenYLeavesTheRange) {
  RelayConfig<double> c = base_config();
  c.y_max = 0.05;  // the relay's first half-cycle overshoots it
  RelayTuner<double> t;
  ASSERT_EQ(t.configure(c), RelayStatus::kRunning);
  DelayedFirstOrder p(2.0, 1.0, 20, 0.01);
  run(t, p);
  EXPECT_EQ(t.status(), RelayStatus::kOutOfRange);
  EXPECT_EQ(t.step(0.0), c.bias);  // the bias from then on
}

TEST(RelayTuner, AbortsOnANonFiniteSample) {
  RelayTuner<double> t;
  ASSERT_EQ(t.configure(base_config()), RelayStatus::kRunning);
  (void)t.step(0.0);
  EXPECT_EQ(t.step(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_EQ(t.status(), RelayStatus::kNonFinite);
}

TEST(RelayTuner, AbortsWhenYDoesNotAnswer) {
  RelayTuner<double> t;
  RelayConfig<double> c = base_config();
  c.timeout_ticks = 300;
  ASSERT_EQ(t.configure(c), RelayStatus::kRunning);
  DelayedFirstOrder p(0.0, 1.0, 5, 0.01);  // no gain
  const int k = run(t, p);
  EXPECT_EQ(t.status(), RelayStatus::kNoResponse);
  EXPECT_EQ(k, c.quiet_ticks + c.timeout_ticks + 1);
}

TEST(RelayTuner, AbortsWhenTheOscillationDoesNotSettleInTime) {
  RelayTuner<double> t;
  RelayConfig<double> c = base_config();
  c.timeout_ticks = 150;  // two cycles of this plant at most
  ASSERT_EQ(t.configure(c), RelayStatus::kRunning);
  DelayedFirstOrder p(2.0, 1.0, 20, 0.01);
  run(t, p);
  EXPECT_EQ(t.status(), RelayStatus::kNoLimitCycle);
}

TEST(RelayTuner, AbortsWhenTheHysteresisMakesTheOscillation) {
  // A hysteresis as large as the cycle's amplitude: no plant point to fit.
  RelayTuner<double> t;
  RelayConfig<double> c = base_config();
  c.hysteresis = 1.0;
  ASSERT_EQ(t.configure(c), RelayStatus::kRunning);
  DelayedFirstOrder p(2.0, 1.0, 0, 0.01);
  run(t, p);
  EXPECT_EQ(t.status(), RelayStatus::kNoModel);
}

TEST(RelayTuner, RefusesInvalidConfigurations) {
  auto refused = [](RelayConfig<double> c) {
    RelayTuner<double> t;
    return t.configure(c) == RelayStatus::kInvalidConfig && t.status() == RelayStatus::kInvalidConfig;
  };
  RelayConfig<double> c = base_config();
  EXPECT_FALSE(refused(c));
  c = base_config(); c.amplitude_up = 0.0; EXPECT_TRUE(refused(c));
  c = base_config(); c.amplitude_down = -1.0; EXPECT_TRUE(refused(c));
  c = base_config(); c.hysteresis = -0.1; EXPECT_TRUE(refused(c));
  c = base_config(); c.sample_period_s = 0.0; EXPECT_TRUE(refused(c));
  c = base_config(); c.u_max = 0.5; EXPECT_TRUE(refused(c));  // bias + d_up above the limit
  c = base_config(); c.y_min = 1.0; c.y_max = 1.0; EXPECT_TRUE(refused(c));
  c = base_config(); c.order = 3; EXPECT_TRUE(refused(c));
  c = base_config(); c.observer_factor = 30.0; EXPECT_TRUE(refused(c));  // outside the rule
  c = base_config(); c.tset_margin = 0.9; EXPECT_TRUE(refused(c));
  c = base_config(); c.b0_factor = 0.5; EXPECT_TRUE(refused(c));
  c = base_config(); c.order = 2; c.model = adrc::RelayModel::kIpdt; EXPECT_TRUE(refused(c));
  c = base_config(); c.measure_cycles = 0; EXPECT_TRUE(refused(c));
  c = base_config(); c.confirm_ticks = 0; EXPECT_TRUE(refused(c));
  c = base_config(); c.bias = std::numeric_limits<double>::quiet_NaN(); EXPECT_TRUE(refused(c));
}

TEST(RelayTuner, DeadTimeRatioTakesTheLargerNeighbour) {
  EXPECT_EQ(adrc::dead_time_ratio(1, 5.0f), 26.0f);
  EXPECT_EQ(adrc::dead_time_ratio(1, 4.0f), 26.0f);
  EXPECT_EQ(adrc::dead_time_ratio(2, 4.0f), 120.0f);
  EXPECT_EQ(adrc::dead_time_ratio(2, 15.0f), 130.0f);
  EXPECT_EQ(adrc::dead_time_ratio(1, 0.5f), 0.0f);
  EXPECT_EQ(adrc::dead_time_ratio(1, 21.0f), 0.0f);
}

// The float set of relay_coefficients within a few ulp of design()'s double
// computation rounded to float.
template <int Order>
void expect_coefficients_match(double tset, double g, double b0, double h) {
  adrc::RelayDesign<float> d{Order, static_cast<float>(tset), static_cast<float>(g), static_cast<float>(b0),
                             static_cast<float>(h)};
  const auto mine = adrc::relay_coefficients<float, Order>(d);
  const adrc::AdrcDesign ad{Order, adrc::Seconds{double(d.settling_time_s)}, adrc::ObserverFactor{double(d.observer_factor)},
                            adrc::InputGain{double(d.b0)}};
  const auto ref = adrc::Adrc<float, Order>::design(ad, adrc::Seconds{double(d.sample_period_s)});
  ASSERT_EQ(mine.status, adrc::Status::kOk);
  ASSERT_EQ(ref.status, adrc::Status::kOk);
  auto near = [](float a, float b) { return std::fabs(a - b) <= 8.0f * std::numeric_limits<float>::epsilon() * std::fabs(b); };
  const auto& m = mine.coefficients.law;
  const auto& r = ref.coefficients.law;
  EXPECT_TRUE(near(m.kr, r.kr));
  EXPECT_TRUE(near(m.observer_gain_w, r.observer_gain_w)) << m.observer_gain_w << " " << r.observer_gain_w;
  if constexpr (Order == 1) {
    EXPECT_TRUE(near(m.b0_h, r.b0_h));
    EXPECT_TRUE(near(m.beta2, r.beta2));
  } else {
    EXPECT_TRUE(near(m.h, r.h));
    EXPECT_TRUE(near(m.b0_h2_half, r.b0_h2_half));
    EXPECT_TRUE(near(m.b0_h, r.b0_h));
    EXPECT_TRUE(near(m.beta3, r.beta3));
    EXPECT_TRUE(near(m.observer_gain_v, r.observer_gain_v)) << m.observer_gain_v << " " << r.observer_gain_v;
    EXPECT_TRUE(near(m.kd, r.kd));
  }
  EXPECT_EQ(mine.coefficients.sample_period_s, ref.coefficients.sample_period_s);
  EXPECT_EQ(mine.coefficients.b0, ref.coefficients.b0);
}

TEST(RelayTuner, FloatCoefficientsAreDesignsWithinUlp) {
  expect_coefficients_match<1>(1.15, 3.0, 7.079, 0.01);
  expect_coefficients_match<1>(5.7, 5.0, -0.31, 0.002);
  expect_coefficients_match<1>(0.3, 10.0, 120.0, 0.0005);
  expect_coefficients_match<2>(5.0, 5.0, 1.0, 0.01);
  expect_coefficients_match<2>(19.0, 10.0, -0.02, 0.05);
  const auto wrong = adrc::relay_coefficients<float, 2>(adrc::RelayDesign<float>{1, 1.0f, 5.0f, 1.0f, 0.01f});
  EXPECT_EQ(wrong.status, adrc::Status::kOrderMismatch);
}

TEST(RelayTuner, HandsOverBumplesslyAndTheTunedLoopRegulates) {
  RelayTuner<float> t;
  RelayConfig<float> c;
  c.sample_period_s = 0.01f;
  c.bias = 0.5f;
  c.amplitude_up = 0.5f;
  c.amplitude_down = 0.3f;
  c.hysteresis = 0.01f;
  c.quiet_ticks = 10;
  c.u_min = 0.0f;
  c.u_max = 2.0f;
  ASSERT_EQ(t.configure(c), RelayStatus::kRunning);
  DelayedFirstOrder p(2.0, 1.0, 20, 0.01);
  // At rest at u = bias: y = 1 + plant's deviation.
  float u = 0.0f;
  while (t.status() == RelayStatus::kRunning) {
    u = t.step(static_cast<float>(1.0 + p.y()));
    p.advance(double(u) - 0.5);
  }
  ASSERT_EQ(t.status(), RelayStatus::kDone);
  adrc::Adrc<float, 1> ctrl;
  const float y_now = static_cast<float>(1.0 + p.y());
  ASSERT_EQ(t.apply(ctrl, y_now), adrc::Status::kOk);
  p.advance(double(u) - 0.5);
  // The first tick of the controller continues from the tuner's command.
  const float u1 = ctrl.step(t.result().measurement.y0, static_cast<float>(1.0 + p.y()));
  EXPECT_NEAR(u1, u, 0.05f);
  // Then it brings y to the set point and holds it.
  const float r = t.result().measurement.y0 + 0.2f;
  for (int k = 0; k < 3000; ++k) {
    const float uk = ctrl.step(r, static_cast<float>(1.0 + p.y()));
    p.advance(double(uk) - 0.5);
  }
  EXPECT_NEAR(1.0 + p.y(), double(r), 0.005);
}

TEST(RelayTuner, ApplyBeforeTheEndChangesNothing) {
  RelayTuner<float> t;
  RelayConfig<float> c;
  ASSERT_EQ(t.configure(c), RelayStatus::kRunning);
  adrc::Adrc<float, 1> ctrl;
  EXPECT_NE(t.apply(ctrl, 0.0f), adrc::Status::kOk);
}

// The Q15 experiment (integer per tick) finds the float one's design to the
// resolution of its Q15 samples.
TEST(Q15RelayTuner, GivesTheFloatDesignOnANoiselessPlant) {
  RelayConfig<float> c;
  c.sample_period_s = 0.01f;
  c.bias = 0.2f;
  c.amplitude_up = 0.5f;
  c.amplitude_down = 0.3f;
  c.hysteresis = 0.01f;
  c.quiet_ticks = 10;
  RelayTuner<float> tf;
  ASSERT_EQ(tf.configure(c), RelayStatus::kRunning);
  adrc::Q15RelayTuner tq;
  ASSERT_EQ(tq.configure(c, 4.0f, 2.0f), RelayStatus::kRunning);
  DelayedFirstOrder pf(2.0, 1.0, 20, 0.01), pq(2.0, 1.0, 20, 0.01);
  while (tf.status() == RelayStatus::kRunning) pf.advance(double(tf.step(static_cast<float>(pf.y()))) - 0.2);
  while (tq.status() == RelayStatus::kRunning) {
    const double y = std::round(pq.y() / 4.0 * 32768.0);
    const adrc::Q15 u = tq.step(adrc::Q15::from_raw(static_cast<std::int16_t>(y)));
    pq.advance(u.raw() / 32768.0 * 2.0 - 0.2);
  }
  ASSERT_EQ(tf.status(), RelayStatus::kDone);
  ASSERT_EQ(tq.status(), RelayStatus::kDone);
  const auto& f = tf.result();
  const auto& q = tq.result();
  EXPECT_EQ(q.measurement.gain_sign, f.measurement.gain_sign);
  EXPECT_NEAR(q.measurement.pu_s, f.measurement.pu_s, 0.01f);         // one tick over the cycles
  EXPECT_NEAR(q.measurement.amplitude, f.measurement.amplitude, 4.0f * 4.0f / 32768.0f);  // a few LSB of Y
  EXPECT_NEAR(q.design.settling_time_s, f.design.settling_time_s, 0.03f * f.design.settling_time_s);
  EXPECT_NEAR(q.design.b0, f.design.b0, 0.03f * std::fabs(f.design.b0));
  EXPECT_EQ(q.design.order, f.design.order);
  // A Q15 controller from the Q15 tuner's design (the design in double: on
  // the host or at compile time).
  const adrc::AdrcDesign ad{1, adrc::Seconds{double(q.design.settling_time_s)},
                            adrc::ObserverFactor{double(q.design.observer_factor)}, adrc::InputGain{double(q.design.b0)}};
  const auto set = adrc::design_q15_adrc<1>(ad, adrc::Seconds{double(q.design.sample_period_s)},
                                            adrc::Q15Scaling{adrc::YFullScale{4.0}, adrc::UFullScale{2.0}});
  EXPECT_EQ(set.status, adrc::Status::kOk);
}

}  // namespace
