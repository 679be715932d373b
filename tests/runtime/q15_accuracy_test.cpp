// Accuracy of the Q15 controllers against the same controllers in double:
// plant simulated in double, y quantised to Q15 (round to nearest), u
// converted back, full scales about twice the largest signal of the double
// run. Promise: max |y_q15 - y_double| <= 2 LSB of y on every golden case and
// on the paper's sweeps, at h = 1 ms and h = 0.1 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc_sim/golden.hpp"
#include "adrc_sim/simulate.hpp"
#include "runtime_helpers.hpp"

namespace {

using adrc::test::Experiment;

struct Scenario {
  Experiment e;
  std::optional<double> umin, umax;
  std::string name;
};

std::vector<Scenario> scenarios() {
  std::vector<Scenario> out;
  for (const auto& c : adrc_sim::load_golden_cases(ADRC_GOLDEN_DIR)) {
    Experiment e{c.design, c.plant_order, c.plant_gain, c.plant_time_s, c.plant_damping, c.duration_s, c.r};
    out.push_back({e, c.umin, c.umax, c.name});
  }
  for (const auto& e : adrc::test::paper_sweeps()) {
    out.push_back({e, {}, {}, "sweep_o" + std::to_string(e.design.order) + "_K" + std::to_string(e.gain) + "_T" +
                                 std::to_string(e.time_constant_s)});
  }
  return out;
}

struct Result {
  double dy_lsb = 0.0;  ///< max |y_q15 - y_double| in LSB of y
  double du_lsb = 0.0;  ///< max |u_q15 - u_double| in LSB of u
};

enum class Kind { kAdrc, kPidf, kPidfExact };
const char* name_of(Kind k) { return k == Kind::kAdrc ? "adrc" : (k == Kind::kPidf ? "pidf" : "pidf-exact"); }

/// Runs the scenario's order of one kind in double and in Q15.
template <int N>
Result compare(const Scenario& s, double h, Kind kind) {
  const auto ticks = static_cast<std::size_t>(std::lround(s.e.duration_s / h)) + 1;
  adrc::OutputLimits<double> lim;
  if (s.umin) lim.u_min = *s.umin;
  if (s.umax) lim.u_max = *s.umax;
  const auto plant = adrc::test::plant_of(s.e);
  adrc_sim::Trajectory ref;
  if (kind == Kind::kAdrc) {
    adrc::Adrc<double, N> c;
    EXPECT_EQ(c.configure(s.e.design, adrc::Seconds{h}, lim), adrc::Status::kOk);
    ref = adrc_sim::simulate_discrete(c, plant, h, ticks, s.e.r);
  } else if (kind == Kind::kPidf) {
    adrc::Pidf<double, N> c;
    adrc::PidfOptions<double> o;
    o.limits = lim;
    EXPECT_EQ(c.configure(s.e.design, adrc::Seconds{h}, o), adrc::Status::kOk);
    ref = adrc_sim::simulate_discrete(c, plant, h, ticks, s.e.r);
  } else {
    adrc::PidfExact<double, N> c;
    EXPECT_EQ(c.configure(s.e.design, adrc::Seconds{h}, lim), adrc::Status::kOk);
    ref = adrc_sim::simulate_discrete(c, plant, h, ticks, s.e.r);
  }
  const adrc::Q15Scaling scaling{adrc::YFullScale{2.0 * std::fmax(adrc::test::max_abs(ref.y), std::fabs(s.e.r))},
                                 adrc::UFullScale{2.0 * adrc::test::max_abs(ref.u)}};
  adrc_sim::Trajectory q;
  auto run_q15 = [&](auto& c, const auto& d) {
    EXPECT_EQ(d.status, adrc::Status::kOk) << adrc::to_string(d.status);
    EXPECT_EQ(c.configure(d), adrc::Status::kOk);
    adrc::test::Q15Adaptor<std::remove_reference_t<decltype(c)>> a{&c, scaling};
    q = adrc_sim::simulate_discrete(a, plant, h, ticks, s.e.r);
  };
  // Each set on the controller of the precision it needs.
  if (kind == Kind::kAdrc) {
    const auto d = adrc::design_q15_adrc<N>(s.e.design, adrc::Seconds{h}, scaling, lim);
    adrc::with_q15_precision(d.coefficients.precision, [&](auto p) {
      adrc::Q15Adrc<N, p.value> c;
      run_q15(c, d);
    });
  } else if (kind == Kind::kPidf) {
    const auto d = adrc::design_q15_pidf<N>(s.e.design, adrc::Seconds{h}, scaling, lim);
    adrc::with_q15_precision(d.coefficients.precision, [&](auto p) {
      adrc::Q15Pidf<N, p.value> c;
      run_q15(c, d);
    });
  } else {
    const auto d = adrc::design_q15_pidf_exact<N>(s.e.design, adrc::Seconds{h}, scaling, lim);
    adrc::with_q15_precision(d.coefficients.precision, [&](auto p) {
      adrc::Q15PidfExact<N, p.value> c;
      run_q15(c, d);
    });
  }
  return {adrc::test::max_abs_diff(q.y, ref.y) / (scaling.y_full_scale / 32768.0),
          adrc::test::max_abs_diff(q.u, ref.u) / (scaling.u_full_scale / 32768.0)};
}

class Q15Accuracy : public ::testing::TestWithParam<std::tuple<Scenario, double>> {};

TEST_P(Q15Accuracy, OutputWithinTwoLsbOfDouble) {
  const auto& [s, h] = GetParam();
  for (Kind kind : {Kind::kAdrc, Kind::kPidf, Kind::kPidfExact}) {
    const Result r = s.e.design.order == 1 ? compare<1>(s, h, kind) : compare<2>(s, h, kind);
    std::printf("%-28s h=%-6g %s: max|dy| = %.3f LSB_y, max|du| = %.2f LSB_u\n", s.name.c_str(), h,
                name_of(kind), r.dy_lsb, r.du_lsb);
    EXPECT_LE(r.dy_lsb, 2.0) << s.name << " " << name_of(kind) << " h=" << h;
  }
}

INSTANTIATE_TEST_SUITE_P(GoldenAndSweeps, Q15Accuracy,
                         ::testing::Combine(::testing::ValuesIn(scenarios()), ::testing::Values(1e-3, 1e-4)),
                         [](const auto& param_info) {
                           std::string n = std::get<0>(param_info.param).name + (std::get<1>(param_info.param) > 5e-4 ? "_h1ms" : "_h100us");
                           for (char& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// Steady state: |y - r| <= 2 LSB of y + |P(0)| * 1 LSB of u after a long run.
template <typename Ctrl, typename Design>
void check_steady_state(const Design& make, const Experiment& e, double h, const char* what) {
  const adrc::Q15Scaling scaling{adrc::YFullScale{2.0}, adrc::UFullScale{2.0 * 8.0}};
  Ctrl c;
  ASSERT_EQ(c.configure(make(scaling)), adrc::Status::kOk);
  adrc::test::Q15Adaptor<Ctrl> a{&c, scaling};
  const auto ticks = static_cast<std::size_t>(std::lround(20.0 * e.duration_s / h));
  const auto q = adrc_sim::simulate_discrete(a, adrc::test::plant_of(e), h, ticks, e.r);
  const double bound = 2.0 * scaling.y_full_scale / 32768.0 + std::fabs(e.gain) * scaling.u_full_scale / 32768.0;
  double worst = 0.0;
  for (std::size_t k = ticks - ticks / 4; k < ticks; ++k) worst = std::fmax(worst, std::fabs(q.y[k] - e.r));
  std::printf("%s K=%g T=%g: steady-state |y - r| = %.3g, bound %.3g\n", what, e.gain, e.time_constant_s, worst, bound);
  EXPECT_LE(worst, bound) << what;
}

TEST(Q15SteadyState, NoSteadyStateErrorOrLimitCycleBeyondResolution) {
  const double h = 1e-3;
  for (const auto& e : adrc::test::paper_sweeps()) {
    if (e.design.order == 1) {
      check_steady_state<adrc::Q15Adrc<1>>(
          [&](adrc::Q15Scaling s) { return adrc::design_q15_adrc<1>(e.design, adrc::Seconds{h}, s); }, e, h, "adrc1");
      check_steady_state<adrc::Q15Pidf<1>>(
          [&](adrc::Q15Scaling s) { return adrc::design_q15_pidf<1>(e.design, adrc::Seconds{h}, s); }, e, h, "pidf1");
    } else {
      check_steady_state<adrc::Q15Adrc<2>>(
          [&](adrc::Q15Scaling s) { return adrc::design_q15_adrc<2>(e.design, adrc::Seconds{h}, s); }, e, h, "adrc2");
      check_steady_state<adrc::Q15Pidf<2>>(
          [&](adrc::Q15Scaling s) { return adrc::design_q15_pidf<2>(e.design, adrc::Seconds{h}, s); }, e, h, "pidf2");
    }
  }
}

// No dead band: a constant error of 1 LSB of y keeps moving the integrating
// state (the PIDF's integrator, the ADRC's disturbance estimate) and the
// command; a 16-bit integrator with the same gain stalls.
TEST(Q15DeadBand, OneLsbErrorKeepsIntegrating) {
  const double h = 1e-4;
  const adrc::AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const adrc::Q15Scaling scaling{adrc::YFullScale{2.0}, adrc::UFullScale{16.0}};
  adrc::Q15Pidf<1> pidf;
  ASSERT_EQ(pidf.configure(adrc::design_q15_pidf<1>(d, adrc::Seconds{h}, scaling)), adrc::Status::kOk);
  adrc::Q15Adrc<1> adrc1;
  ASSERT_EQ(adrc1.configure(adrc::design_q15_adrc<1>(d, adrc::Seconds{h}, scaling)), adrc::Status::kOk);
  const adrc::Q15 r = adrc::Q15::from_raw(1), y = adrc::Q15::from_raw(0);  // the plant does not move
  const std::int64_t i0 = pidf.integral();
  adrc::Q15 u_pidf{}, u_adrc{};
  std::int32_t w_half = 0;
  for (int k = 0; k < 20000; ++k) {
    u_pidf = pidf.step(r, y);
    u_adrc = adrc1.step(r, y);
    if (k == 9999) w_half = adrc1.w();
  }
  EXPECT_GT(pidf.integral(), i0);
  EXPECT_GT(u_pidf.raw(), 1);
  EXPECT_NE(adrc1.w(), w_half);  // still moving in the second second
  EXPECT_GT(u_adrc.raw(), 1);
  // The same gain in a 16-bit integrator: ki h Y/U * 1 LSB rounds to 0 LSB per tick.
  const double ki_h = adrc::pidf_equivalent(d).ki * h * scaling.y_full_scale / scaling.u_full_scale;
  std::int16_t integ16 = 0;
  for (int k = 0; k < 20000; ++k) integ16 = static_cast<std::int16_t>(integ16 + std::lround(ki_h * 1.0));
  std::printf("ki h Y/U = %.3g LSB per tick per LSB of error: 16-bit integrator %d; after 2 s PIDF %d, ADRC %d LSB of u\n",
              ki_h, integ16, static_cast<int>(u_pidf.raw()), static_cast<int>(u_adrc.raw()));
  EXPECT_EQ(integ16, 0);
}

}  // namespace
