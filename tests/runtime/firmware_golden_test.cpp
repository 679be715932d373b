// Typical firmware designs against golden data computed independently of
// the runtime (tests/golden/firmware/generate.py: numerically placed
// observer, exact ZOH, from the definitions): a current loop (order 1,
// b0 = 1000, wc = 2000 rad/s, g = 5, h = 50 us and 20 us, K = 1, T = 1 ms,
// limits +-24), a speed loop at the PWM rate (order 1, wc = 50 rad/s,
// h = 50 us) and a position loop (order 2, wc = 20 rad/s, h = 100 us). The
// ADRC and its exact PIDF in double (1e-9 of the signal's scale), float
// (2e-6 |r| in y) and Q15 at the case's scales (the docs' rule, stored in
// cases.json: 2 LSB of y).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "adrc/adrc.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc_sim/golden.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"

namespace {

using adrc_sim::GoldenCase;

std::string dir() { return std::string(ADRC_GOLDEN_DIR) + "/firmware"; }

adrc_sim::StateSpace plant_of(const GoldenCase& c) {
  return c.plant_order == 1 ? adrc_sim::first_order_plant(c.plant_gain, c.plant_time_s)
                            : adrc_sim::second_order_plant(c.plant_gain, c.plant_time_s, c.plant_damping);
}

adrc::OutputLimits<double> limits_of(const GoldenCase& c) {
  adrc::OutputLimits<double> l;
  if (c.umin) l.u_min = *c.umin;
  if (c.umax) l.u_max = *c.umax;
  return l;
}

template <typename T>
adrc::OutputLimits<T> limits_in(const GoldenCase& c) {
  const auto l = limits_of(c);
  return {static_cast<T>(l.u_min), static_cast<T>(l.u_max), adrc::PerSecond{l.rate_per_s}};
}

adrc::Q15Scaling scaling_of(const GoldenCase& c) {
  return {adrc::YFullScale{c.raw.at("y_full_scale").get<double>()},
          adrc::UFullScale{c.raw.at("u_full_scale").get<double>()}};
}

template <template <typename, int> class Ctrl, typename T, int N>
adrc_sim::Trajectory run_floating(const GoldenCase& c, std::size_t ticks) {
  Ctrl<T, N> ctrl;
  EXPECT_EQ(ctrl.configure(c.design, adrc::Seconds{c.sample_period_s}, limits_in<T>(c)), adrc::Status::kOk) << c.name;
  if constexpr (std::is_same_v<T, double>) {
    return adrc_sim::simulate_discrete(ctrl, plant_of(c), c.sample_period_s, ticks, c.r);
  } else {
    adrc::test::FloatAdaptor<Ctrl<T, N>> a{&ctrl};
    return adrc_sim::simulate_discrete(a, plant_of(c), c.sample_period_s, ticks, c.r);
  }
}

template <typename Ctrl, typename Design>
adrc_sim::Trajectory run_q15(const GoldenCase& c, const Design& d, std::size_t ticks) {
  EXPECT_EQ(d.status, adrc::Status::kOk) << c.name << ": " << adrc::to_string(d.status);
  Ctrl ctrl;
  EXPECT_EQ(ctrl.configure(d), adrc::Status::kOk) << c.name;
  adrc::test::Q15Adaptor<Ctrl> a{&ctrl, scaling_of(c)};
  return adrc_sim::simulate_discrete(a, plant_of(c), c.sample_period_s, ticks, c.r);
}

struct Errors {
  double y_double, u_double, y_float, y_q15_lsb;
};

template <template <typename, int> class Ctrl, int N>
Errors errors_of(const GoldenCase& c, const adrc_sim::CsvTable& golden) {
  const auto& y = golden.column("y");
  const auto& u = golden.column("u");
  const std::size_t ticks = golden.rows();
  const auto d = run_floating<Ctrl, double, N>(c, ticks);
  const auto f = run_floating<Ctrl, float, N>(c, ticks);
  const adrc::Q15Scaling s = scaling_of(c);
  adrc_sim::Trajectory q;
  // The set on the controller of the precision it needs.
  if constexpr (std::is_same_v<Ctrl<double, N>, adrc::Adrc<double, N>>) {
    const auto set = adrc::design_q15_adrc<N>(c.design, adrc::Seconds{c.sample_period_s}, s, limits_of(c));
    adrc::with_q15_precision(set.coefficients.precision,
                             [&](auto p) { q = run_q15<adrc::Q15Adrc<N, p.value>>(c, set, ticks); });
  } else {
    const auto set = adrc::design_q15_pidf_exact<N>(c.design, adrc::Seconds{c.sample_period_s}, s, limits_of(c));
    adrc::with_q15_precision(set.coefficients.precision,
                             [&](auto p) { q = run_q15<adrc::Q15PidfExact<N, p.value>>(c, set, ticks); });
  }
  const double y_scale = std::fmax(std::fabs(c.r), adrc::test::max_abs(y));
  return {adrc::test::max_abs_diff(d.y, y) / y_scale, adrc::test::max_abs_diff(d.u, u) / adrc::test::max_abs(u),
          adrc::test::max_abs_diff(f.y, y) / std::fabs(c.r),
          adrc::test::max_abs_diff(q.y, y) / (s.y_full_scale / 32768.0)};
}

template <template <typename, int> class Ctrl>
void check(const char* family) {
  const auto cases = adrc_sim::load_golden_cases(dir());
  ASSERT_EQ(cases.size(), 4u);
  for (const GoldenCase& c : cases) {
    const auto golden = adrc_sim::read_csv(dir() + "/" + c.name + "_step.csv");
    const Errors e = c.design.order == 1 ? errors_of<Ctrl, 1>(c, golden) : errors_of<Ctrl, 2>(c, golden);
    std::printf("%s %s: double y %.3g, u %.3g (of scale); float y %.3g |r|; Q15 y %.3g LSB\n", family,
                c.name.c_str(), e.y_double, e.u_double, e.y_float, e.y_q15_lsb);
    EXPECT_LE(e.y_double, 1e-9) << family << " " << c.name;
    EXPECT_LE(e.u_double, 1e-9) << family << " " << c.name;
    EXPECT_LE(e.y_float, 2e-6) << family << " " << c.name;
    EXPECT_LE(e.y_q15_lsb, 2.0) << family << " " << c.name;
  }
}

TEST(FirmwareGolden, AdrcInDoubleFloatAndQ15) { check<adrc::Adrc>("adrc"); }
TEST(FirmwareGolden, PidfExactInDoubleFloatAndQ15) { check<adrc::PidfExact>("pidf-exact"); }

}  // namespace
