// Edge cases of the Q15 engine's checks and carries, each a case a fuzz
// target (tests/fuzz) reached: sets no design makes that the step's headroom
// cannot hold, a refusal's status, a design's gain rounded past its
// precision's format, the order-2 PIDF's carry of its filter lag in apply(),
// an unconfigured extended controller. Run under the sanitizers by the
// host-sanitize preset, where an overflow fails the test.
#include <gtest/gtest.h>

#include <cstdint>

#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Q15;
using adrc::Q15Precision;
using adrc::Status;

constexpr Q15Precision kX = Q15Precision::kExtended;

Q15 q(int raw) { return Q15::from_raw(static_cast<std::int16_t>(raw)); }

// A standard ADRC set whose observer gain l1 is negative: x1 = p + (l1 e << 2)
// no longer lies between p and y, so its sum could leave 32 bits. Refused.
TEST(Q15EdgeCases, NegativeObserverGainIsRefused) {
  adrc::Designed<adrc::Q15AdrcCoefficients<1>> d;
  auto& c = d.coefficients;
  c.c1 = {0, 17};
  c.l1 = {-32764, 17};
  c.lw = {-19620, 31};
  c.kr = {0, 17};
  c.command_exp = 10;
  c.limits = {-32660, -20384, 0};
  adrc::Q15Adrc<1> standard;
  adrc::Q15Adrc<1, kX> extended;
  EXPECT_EQ(standard.configure(d), Status::kQ15CoefficientOverflow);
  EXPECT_EQ(extended.configure(d), Status::kQ15CoefficientOverflow);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(standard.step(q(0), q(32767)).raw(), 0);  // still unconfigured
}

// The order-1 PIDF's filter gain: 0 <= 4 fb <= 1 in both precisions (the
// extended precision does not clamp yf); 4 fb = 1 exactly is a filter faster
// than the sample rate (yf = y) and is taken.
TEST(Q15EdgeCases, OrderOneFilterGainBeyondOneIsRefused) {
  adrc::Designed<adrc::Q15PidfCoefficients<1>> d;
  auto& c = d.coefficients;
  c.precision = kX;
  c.command_exp = 10;
  c.limits = {-32000, 32000, 0};
  c.fb = {26736, 15};  // 4 fb = 3.26
  adrc::Q15Pidf<1, kX> p;
  EXPECT_EQ(p.configure(d), Status::kQ15CoefficientOverflow);
  for (int k = 0; k < 60; ++k) EXPECT_EQ(p.step(q(0), q(32767)).raw(), 0);
  c.fb = {-16384, 17};
  EXPECT_EQ(p.configure(d), Status::kQ15CoefficientOverflow);
  c.fb = {16384, 16};  // 4 fb = 1
  ASSERT_EQ(p.configure(d), Status::kOk);
  for (int k = 0; k < 60; ++k) static_cast<void>(p.step(q(0), q(k % 2 == 0 ? 32767 : -32768)));
  EXPECT_EQ(p.filtered_measurement(), adrc::q15_to_signal(-32768));  // yf = y, the last sample
}

// An extended set names its cause on a standard controller, whatever else
// its formats hold (here a command format only the extended one reaches).
TEST(Q15EdgeCases, AnExtendedSetIsRefusedForItsPrecisionFirst) {
  const auto set = adrc::design_q15_adrc<1>(
      AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{0.001}}, adrc::Seconds{1e-3},
      adrc::Q15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{4.0}});
  ASSERT_EQ(set.status, Status::kOk);
  ASSERT_EQ(set.coefficients.precision, kX);
  ASSERT_GT(set.coefficients.command_exp, adrc::kMaxCommandExp);
  adrc::Q15Adrc<1> standard;
  EXPECT_EQ(standard.configure(set), Status::kQ15NeedsExtendedPrecision);
  adrc::Q15Adrc<1, kX> extended;
  EXPECT_EQ(extended.configure(set), Status::kOk);
}

// A design's extended gain just below 2^13 rounds to 2^13 (16384 / 2^1),
// beyond the format: the design refuses it, so that every set a design
// function returns with kOk is one its controller takes.
TEST(Q15EdgeCases, AGainRoundedToTheFormatsEdgeIsRefusedByTheDesign) {
  adrc::PidfGains g;
  g.kp = 1.2646221501541535;
  g.ki = 19.158122292533637;
  g.kd = 1;
  g.b = 0;
  g.tf_s = 1.0000000000000219e-4;
  g.d = 0.76961674761075516;
  const auto set = adrc::design_q15_pidf<2>(
      g, adrc::Seconds{4.5585164821728699e-4},
      adrc::Q15Scaling{adrc::YFullScale{4.6836909899544787}, adrc::UFullScale{4.6836909991712732}});
  // Neither precision holds it (the standard one's command format, the
  // extended one's kv): a refusal naming a format.
  EXPECT_TRUE(set.status == Status::kQ15CoefficientOverflow || set.status == Status::kQ15StateOverflow)
      << adrc::to_string(set.status);
  adrc::Q15Pidf<2, kX> c;
  EXPECT_EQ(c.configure(set), set.status);
}

// apply() of the order-2 PIDF carries its filter's lag to the new filter:
// the shift of yf is summed in 64 bits and clamped (a transient at the rails,
// then a set at h = 10 us whose lag is far larger). The command after it
// stays inside the new limits.
TEST(Q15EdgeCases, OrderTwoFilterCarryInApplyIsClamped) {
  const auto a = adrc::design_q15_pidf<2>(
      AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, adrc::Seconds{1e-3},
      adrc::Q15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}}, adrc::OutputLimits<double>{-6.0, 6.0});
  adrc::PidfGains g;
  g.kp = 32.638146643694348;
  g.ki = 239.81866743497184;
  g.kd = 0.32638146643694343;
  g.b = 1.0502063303139968;
  g.tf_s = 0.0023162546550708875;
  g.d = 2.2675278367145415;
  const auto b = adrc::design_q15_pidf<2>(g, adrc::Seconds{1e-5},
                                          adrc::Q15Scaling{adrc::YFullScale{1.0}, adrc::UFullScale{1.0}},
                                          adrc::OutputLimits<double>{-0.26254812777137881, 0.25456930711153236});
  ASSERT_EQ(a.status, Status::kOk);
  ASSERT_EQ(b.status, Status::kOk);
  ASSERT_EQ(b.coefficients.precision, Q15Precision::kStandard);
  adrc::Q15Pidf<2> c;
  ASSERT_EQ(c.configure(a), Status::kOk);
  for (int k = 0; k < 487; ++k) static_cast<void>(c.step(q(32767), q(32767)));
  const int inputs[][2] = {{0, -32768},      {-32768, -32768}, {0, -26690}, {32767, -32768}, {-32768, -32754},
                           {-32768, -32513}, {32767, -32768},  {0, 0},      {5268, -29170}};
  for (const auto& in : inputs) static_cast<void>(c.step(q(in[0]), q(in[1])));
  ASSERT_EQ(c.apply(b), Status::kOk);
  const auto limits = b.coefficients.limits;
  for (int k = 0; k < 100; ++k) {
    const int u = c.step(q(0), q(-20000)).raw();
    EXPECT_GE(u, limits.u_min);
    EXPECT_LE(u, limits.u_max);
  }
}

// An extended controller before configure(): zero gains, commands 0 (its
// gains' shifts are the largest, so the product's rounding term exists).
template <typename Ctrl>
void expect_quiet_before_configure() {
  Ctrl c;
  for (int k = 0; k < 20; ++k) EXPECT_EQ(c.step(q(12345), q(k % 2 == 0 ? 32767 : -32768)).raw(), 0);
}
TEST(Q15EdgeCases, ExtendedControllersStepQuietlyBeforeConfigure) {
  expect_quiet_before_configure<adrc::Q15Adrc<1, kX>>();
  expect_quiet_before_configure<adrc::Q15Adrc<2, kX>>();
  expect_quiet_before_configure<adrc::Q15Pidf<1, kX>>();
  expect_quiet_before_configure<adrc::Q15Pidf<2, kX>>();
  expect_quiet_before_configure<adrc::Q15PidfExact<1, kX>>();
  expect_quiet_before_configure<adrc::Q15PidfExact<2, kX>>();
}

}  // namespace
