// The Q15 controllers under heavy saturation: the command
// sum must not saturate term by term when its final value is limited anyway,
// so a Q15 loop that spends a long time at its command limit follows the
// same controller in double. Promise: max |y_q15 - y_double| <= 2 LSB of y.
//
// The double reference is the library's Adrc<double, N>, Pidf<double, N>,
// PidfExact<double, N> without limits of its own; the limiter is applied
// outside it and the controller is told the command it is responsible for,
// u_applied - u_ff (set_applied_command). That is the feed-forward semantics
// of docs/fixed-point.md whatever the double controller does with u_ff.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "plant.hpp"

#ifndef ADRC_TEST_SATURATED
#define ADRC_TEST_SATURATED(out, ctrl) (out).saturated = (ctrl).saturated()
#endif

namespace {

using adrc::AdrcDesign;
using adrc::Q15;
using adrc::Status;

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

enum class Kind { kAdrc, kPidf, kPidfExact };
const char* name_of(Kind k) { return k == Kind::kAdrc ? "adrc" : (k == Kind::kPidf ? "pidf" : "pidf-exact"); }

/// One closed-loop run: design, plant, reference step, limits, feed-forward.
struct Case {
  AdrcDesign design{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  double h = 1e-3;
  double plant_gain = 1.0;
  double plant_time_s = 1.0;
  double plant_damping = 1.0;
  double r = 1.0;
  bool limited = false;
  double u_min = 0.0, u_max = 0.0;  // engineering units, when limited
  double rate_per_s = 0.0;          // 0: no rate limit
  double u_ff = 0.0;                // constant feed-forward (engineering units)
  double y_step = 0.0;              // a step added to the measured output (a disturbance) ...
  int y_step_tick = 0;              // ... from this tick on
  int ticks = 3000;
  std::string label;
};

/// The limiter of the Q15 controllers in double: rate, then magnitude.
struct Limiter {
  double lo = -HUGE_VAL, hi = HUGE_VAL, step = 0.0, prev = 0.0;
  double operator()(double u) {
    if (step > 0.0) u = std::clamp(u, prev - step, prev + step);
    prev = std::clamp(u, lo, hi);
    return prev;
  }
};

/// Runs the double controller of the kind; returns y(k) and u(k).
/// With Q15 LSBs given (y_lsb, u_lsb > 0) the double loop sees the Q15
/// loop's quantisation: r and y rounded to LSBs of y, the command applied to
/// the plant rounded to LSBs of u (the controller keeps the unrounded one).
template <int N>
void run_double(const Case& c, Kind kind, double u_ff, std::vector<double>& y, std::vector<double>& u,
                double y_lsb = 0.0, double u_lsb = 0.0, double u_fs = 0.0) {
  const auto quantise = [](double v, double lsb) { return lsb > 0.0 ? std::round(v / lsb) * lsb : v; };
  Limiter lim;
  if (c.limited) {
    lim.lo = c.u_min;
    lim.hi = c.u_max;
    lim.step = c.rate_per_s * c.h;
    // The Q15 rate limit is whole LSB of U per tick (floored): the reference
    // limits alike once U is known.
    if (u_fs > 0.0 && lim.step > 0.0) lim.step = std::floor(lim.step / (u_fs / 32768.0)) * (u_fs / 32768.0);
  }
  adrc::test::Plant p{N, c.plant_gain, c.plant_time_s, c.plant_damping, c.h};
  auto loop = [&](auto& ctrl) {
    y.clear();
    u.clear();
    for (int k = 0; k < c.ticks; ++k) {
      const double yk = p.y() + (k >= c.y_step_tick ? c.y_step : 0.0);
      const double law = ctrl.step(quantise(c.r, y_lsb), quantise(yk, y_lsb));
      const double uk = lim(law + u_ff);
      ctrl.set_applied_command(uk - u_ff);  // the command the law is responsible for
      y.push_back(yk);
      u.push_back(uk);
      p.advance(quantise(uk, u_lsb));
    }
  };
  if (kind == Kind::kAdrc) {
    adrc::Adrc<double, N> ctrl;
    ASSERT_EQ(ctrl.configure(c.design, adrc::Seconds{c.h}), Status::kOk);
    loop(ctrl);
  } else if (kind == Kind::kPidf) {
    adrc::Pidf<double, N> ctrl;
    ASSERT_EQ(ctrl.configure(c.design, adrc::Seconds{c.h}), Status::kOk);
    loop(ctrl);
  } else {
    adrc::PidfExact<double, N> ctrl;
    ASSERT_EQ(ctrl.configure(c.design, adrc::Seconds{c.h}), Status::kOk);
    loop(ctrl);
  }
}

struct Outcome {
  bool ran = false;
  double dy_lsb = 0.0;
  double dy_quantised_lsb = 0.0;  ///< the double loop fed y rounded to Q15, against the double loop
  double dy_to_quantised_lsb = 0.0;  ///< max |y_q15 - y of the double loop fed y rounded to Q15|
  Status status = Status::kOk;
  bool saturated = false;
};

/// Runs the case in double, picks the full scales (Y twice the largest |y|
/// or |r|; U twice the limit, or twice the largest |u| without limits), runs
/// it in Q15 and returns max |y_q15 - y_double| in LSB of y.
template <int N>
Outcome compare(const Case& c, Kind kind) {
  std::vector<double> yd, ud;
  // u_ff is applied in Q15 of a U that depends on the double run: the double
  // run without u_ff fixes U, then both run with the quantised u_ff.
  double u_fs = 0.0;
  if (c.limited) {
    u_fs = 2.0 * std::max(std::fabs(c.u_min), std::fabs(c.u_max));
  } else {
    run_double<N>(c, kind, c.u_ff, yd, ud);
    u_fs = 2.0 * std::max(max_abs(ud), std::fabs(c.u_ff));
  }
  const double u_ff = Q15::from_double(c.u_ff / u_fs).to_double() * u_fs;
  run_double<N>(c, kind, u_ff, yd, ud, 0.0, 0.0, u_fs);
  const adrc::Q15Scaling s{adrc::YFullScale{2.0 * std::max(max_abs(yd), std::fabs(c.r))}, adrc::UFullScale{u_fs}};
  Outcome out;
  std::vector<double> yq, u_quantised;
  {
    run_double<N>(c, kind, u_ff, yq, u_quantised, s.y_full_scale / 32768.0, s.u_full_scale / 32768.0, u_fs);
    for (std::size_t k = 0; k < yq.size(); ++k) {
      out.dy_quantised_lsb = std::max(out.dy_quantised_lsb, std::fabs(yq[k] - yd[k]) / (s.y_full_scale / 32768.0));
    }
  }
  adrc::OutputLimits<double> l;
  if (c.limited) {
    l.u_min = c.u_min;
    l.u_max = c.u_max;
    if (c.rate_per_s > 0.0) l.rate_per_s = c.rate_per_s;
  }
  adrc::test::Plant p{N, c.plant_gain, c.plant_time_s, c.plant_damping, c.h};
  const Q15 rq = Q15::from_double(c.r / s.y_full_scale), ffq = Q15::from_double(u_ff / s.u_full_scale);
  auto loop = [&](auto& ctrl, const auto& d) {
    out.status = d.status;
    if (d.status != Status::kOk) return;
    EXPECT_EQ(ctrl.configure(d), Status::kOk);
    out.ran = true;
    for (int k = 0; k < c.ticks; ++k) {
      const double yk = p.y() + (k >= c.y_step_tick ? c.y_step : 0.0);
      const auto i = static_cast<std::size_t>(k);
      out.dy_lsb = std::max(out.dy_lsb, std::fabs(yk - yd[i]) / (s.y_full_scale / 32768.0));
      out.dy_to_quantised_lsb = std::max(out.dy_to_quantised_lsb, std::fabs(yk - yq[i]) / (s.y_full_scale / 32768.0));
      const Q15 uq = ctrl.step(rq, Q15::from_double(yk / s.y_full_scale), ffq);
      p.advance(uq.to_double() * s.u_full_scale);
    }
    ADRC_TEST_SATURATED(out, ctrl);
  };
  // Each set on the controller of the precision it needs.
  const auto run = [&](const auto& d, auto make) {
    adrc::with_q15_precision(d.coefficients.precision, [&](auto precision) {
      auto ctrl = make(precision);
      loop(ctrl, d);
    });
  };
  if (kind == Kind::kAdrc) {
    run(adrc::design_q15_adrc<N>(c.design, adrc::Seconds{c.h}, s, l), [](auto q) { return adrc::Q15Adrc<N, q.value>{}; });
  } else if (kind == Kind::kPidf) {
    run(adrc::design_q15_pidf<N>(c.design, adrc::Seconds{c.h}, s, l), [](auto q) { return adrc::Q15Pidf<N, q.value>{}; });
  } else {
    run(adrc::design_q15_pidf_exact<N>(c.design, adrc::Seconds{c.h}, s, l),
        [](auto q) { return adrc::Q15PidfExact<N, q.value>{}; });
  }
  return out;
}

/// 2 LSB of y; in a loop that amplifies the quantisation (by more than
/// 1 LSB), 2 LSB plus twice the quantisation's own effect.
double bound_lsb(const Outcome& o) { return o.dy_quantised_lsb > 1.0 ? 2.0 + 2.0 * o.dy_quantised_lsb : 2.0; }

Outcome compare(const Case& c, Kind kind) { return c.design.order == 1 ? compare<1>(c, kind) : compare<2>(c, kind); }

double log_uniform(std::mt19937& g, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(g));
}

/// Steady-state command of the plant for y = r.
double steady_command(const Case& c) { return c.r / c.plant_gain; }

// The proportional kick KP |r| / b0 far beyond the command's full scale,
// with a tight limit: the loop spends seconds at the limit. Order 1: a step
// of the measured output (a disturbance) while saturated; before the fix the
// ADRC's command sum saturated term by term and the loop deviated by 2284 LSB.
TEST(Q15Saturation, SaturatedOrderOneFollowsDouble) {
  Case c;
  c.design = AdrcDesign{1, adrc::Seconds{0.2}, adrc::ObserverFactor{10.0},
                        adrc::InputGain{1.0}};  // KP = 20: KP r / b0 = 20, 6.7 x U
  c.h = 1e-3;
  c.plant_gain = 1.0;
  c.plant_time_s = 1.0;
  c.r = 1.0;
  c.limited = true;
  c.u_min = -1.5;
  c.u_max = 1.5;  // U = 3
  c.y_step = 0.5;
  c.y_step_tick = 300;
  c.ticks = 6000;
  for (Kind kind : {Kind::kAdrc, Kind::kPidf, Kind::kPidfExact}) {
    const Outcome o = compare(c, kind);
    ASSERT_TRUE(o.ran) << adrc::to_string(o.status);
    std::printf("order 1 saturated %s: max|dy| = %.2f LSB of y (quantisation alone %.2f)\n", name_of(kind), o.dy_lsb,
                o.dy_quantised_lsb);
    EXPECT_LE(o.dy_lsb, 2.0) << name_of(kind);
    EXPECT_FALSE(o.saturated) << name_of(kind);
  }
}

// Order 2, a slow plant (T = 3 s, b0 = 1/9) at a limit of 1.5 x the
// steady-state command: KP r / b0 = 324 = 108 x U; the loop is at the limit
// for about 4 s. Before the fix the ADRC deviated by 10114 LSB.
TEST(Q15Saturation, SaturatedOrderTwoFollowsDouble) {
  Case c;
  c.design = AdrcDesign{2, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0 / 9.0}};
  c.h = 1e-3;
  c.plant_gain = 1.0;
  c.plant_time_s = 3.0;
  c.r = 1.0;
  c.limited = true;
  c.u_min = -1.5;
  c.u_max = 1.5;
  c.ticks = 10000;
  for (Kind kind : {Kind::kAdrc, Kind::kPidf, Kind::kPidfExact}) {
    const Outcome o = compare(c, kind);
    ASSERT_TRUE(o.ran) << adrc::to_string(o.status);
    std::printf("order 2 saturated %s: max|dy| = %.2f LSB of y (quantisation alone %.2f)\n", name_of(kind), o.dy_lsb,
                o.dy_quantised_lsb);
    EXPECT_LE(o.dy_lsb, bound_lsb(o)) << name_of(kind);
    EXPECT_FALSE(o.saturated) << name_of(kind);
  }
}

/// A random slow-plant, tight-limit case (the kind a command sum saturated
/// term by term fails): plant time constant 2-10 x 1/wc, limits 1.05-1.6 x
/// the steady-state command, U = 2 x the limit, a few thousand ticks covering the saturated
/// phase and the settling.
Case slow_plant_tight_limit(std::mt19937& g, int order) {
  Case c;
  const double sign = std::bernoulli_distribution(0.5)(g) ? 1.0 : -1.0;
  const double tset = log_uniform(g, 0.05, 5.0);
  const double tc = order == 1 ? tset / 4.0 : tset / 6.0;
  c.plant_time_s = tc * std::uniform_real_distribution<double>(2.0, 10.0)(g);
  c.plant_gain = sign * log_uniform(g, 0.2, 5.0);
  const double b0 = order == 1 ? c.plant_gain / c.plant_time_s : c.plant_gain / (c.plant_time_s * c.plant_time_s);
  c.design =
      AdrcDesign{order, adrc::Seconds{tset}, adrc::ObserverFactor{std::uniform_real_distribution<double>(4.0, 15.0)(g)},
                 adrc::InputGain{b0}};
  c.r = std::bernoulli_distribution(0.5)(g) ? 1.0 : -0.7;
  const double uss = std::fabs(steady_command(c));
  const double m = std::uniform_real_distribution<double>(1.05, 1.6)(g) * uss;
  c.limited = true;
  c.u_min = -m;
  c.u_max = m;
  const double duration = (order == 1 ? 6.0 : 10.0) * c.plant_time_s + 3.0 * tset;
  c.ticks = 3000;
  c.h = duration / c.ticks;
  if (std::bernoulli_distribution(0.5)(g)) c.u_ff = steady_command(c) * std::uniform_real_distribution<double>(-0.3, 0.8)(g);
  if (std::bernoulli_distribution(0.3)(g)) {  // a step of the measured output, during or after the saturated phase
    c.y_step = c.r * std::uniform_real_distribution<double>(-0.4, 0.4)(g);
    c.y_step_tick = std::uniform_int_distribution<int>(100, c.ticks - 500)(g);
  }
  return c;
}

/// Every family on 150 cases from make(g, order) that keep(c) accepts, each
/// compared with double and held to bound_lsb(); prints the tally.
template <typename Make, typename Keep>
void check_random_cases(const char* label, std::mt19937& g, Make make, Keep keep) {
  int runs = 0, refused = 0, flagged = 0, sensitive = 0, beyond2 = 0;
  std::map<std::string, int> refusals;
  double worst = 0.0;
  for (int i = 0; i < 150; ++i) {
    const Case c = make(g, 1 + i % 2);
    if (!keep(c)) continue;
    for (Kind kind : {Kind::kAdrc, Kind::kPidf, Kind::kPidfExact}) {
      const Outcome o = compare(c, kind);
      if (!o.ran) {
        ++refused;
        refusals[std::string(name_of(kind)) + ": " + adrc::to_string(o.status)] += 1;
        continue;
      }
      ++runs;
      worst = std::max(worst, o.dy_lsb);
      // The promise is 2 LSB. A loop that amplifies quantisation (the double
      // loop fed the Q15 loop's rounded y, r and u moves by more than 1 LSB)
      // amplifies the Q15 arithmetic's sub-LSB rounding alike: there the
      // bound is 2 LSB plus twice what the quantisation alone does.
      if (o.dy_quantised_lsb > 1.0) ++sensitive;
      if (o.dy_lsb > 2.0) ++beyond2;
      EXPECT_LE(o.dy_lsb, bound_lsb(o)) << label << " case " << i << " " << name_of(kind) << " order "
                                        << c.design.order << " Tset " << c.design.settling_time_s << " g "
                                        << c.design.observer_factor << " b0 " << c.design.b0 << " T "
                                        << c.plant_time_s << " h " << c.h << " limits " << c.limited << " "
                                        << c.u_min << " " << c.u_max << " rate " << c.rate_per_s << " u_ff "
                                        << c.u_ff << " saturated " << o.saturated << " quantisation alone "
                                        << o.dy_quantised_lsb << " to quantised " << o.dy_to_quantised_lsb;
      flagged += o.saturated ? 1 : 0;
    }
  }
  std::printf("%s: %d runs, %d refused, %d saturated, %d amplify the quantisation beyond 1 LSB; %d beyond 2 LSB; "
              "worst max|dy| = %.2f LSB of y\n",
              label, runs, refused, flagged, sensitive, beyond2, worst);
  for (const auto& [why, n] : refusals) std::printf("  refused %d: %s\n", n, why.c_str());
  EXPECT_GE(runs, 300);
}

TEST(Q15Saturation, RandomSlowPlantsWithTightLimitsFollowDouble) {
  std::mt19937 g(1616);
  check_random_cases("slow plants, tight limits", g, slow_plant_tight_limit, [](const Case& c) {
    return c.h >= 1e-5 && c.h <= 1e-2 && adrc::validate(c.design, adrc::Seconds{c.h}) == Status::kOk;
  });
}

/// A random design of any kind: orders 1 and 2, b0 of both signs, h from
/// 10 us to 10 ms, plants faster and slower than the design, limits off,
/// loose or tight, u_ff on and off.
Case random_case(std::mt19937& g, int order) {
  Case c;
  const double sign = std::bernoulli_distribution(0.5)(g) ? 1.0 : -1.0;
  c.h = log_uniform(g, 1e-5, 1e-2);
  const double tset = c.h * log_uniform(g, 300.0, 1300.0);
  const double tc = order == 1 ? tset / 4.0 : tset / 6.0;
  c.plant_time_s = tc * log_uniform(g, order == 1 ? 0.2 : 0.5, 10.0);
  c.plant_gain = sign * log_uniform(g, 0.1, 10.0);
  const double b0 = order == 1 ? c.plant_gain / c.plant_time_s : c.plant_gain / (c.plant_time_s * c.plant_time_s);
  c.design =
      AdrcDesign{order, adrc::Seconds{tset}, adrc::ObserverFactor{std::uniform_real_distribution<double>(3.0, 15.0)(g)},
                 adrc::InputGain{b0}};
  c.r = std::bernoulli_distribution(0.5)(g) ? 1.0 : -0.6;
  const double uss = std::fabs(steady_command(c));
  const int limits = std::uniform_int_distribution<int>(0, 2)(g);  // off, loose, tight
  if (limits > 0) {
    const double m = uss * (limits == 1 ? log_uniform(g, 3.0, 10.0) : std::uniform_real_distribution<double>(1.1, 2.0)(g));
    c.limited = true;
    c.u_max = m;
    c.u_min = -m * std::uniform_real_distribution<double>(0.5, 1.0)(g);
    if (std::bernoulli_distribution(0.3)(g)) c.rate_per_s = m / (tset * log_uniform(g, 0.02, 0.5));
  }
  if (std::bernoulli_distribution(0.5)(g)) c.u_ff = steady_command(c) * std::uniform_real_distribution<double>(-0.5, 1.0)(g);
  const double duration = 3.0 * tset + (order == 1 ? 5.0 : 8.0) * std::max(c.plant_time_s, tc);
  c.ticks = std::min(4000, static_cast<int>(duration / c.h));
  return c;
}

TEST(Q15Saturation, RandomDesignsFollowDouble) {
  std::mt19937 g(16);
  check_random_cases("random designs", g, random_case,
                     [](const Case& c) { return adrc::validate(c.design, adrc::Seconds{c.h}) == Status::kOk; });
}

// ---------------------------------------------------------------------------
// The saturation report: saturated() is set when a state was clamped to its
// range, never because the command limits act. Each clamp is forced with a
// coefficient set made by hand in the controllers' format (configure()
// accepts it: every gain below 1/4) whose dynamics drive that state out.
namespace flag {

constexpr double kH = 1e-3;
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}};
constexpr adrc::Coefficient kLargest{32767, 17};  // just below 1/4: the largest gain in format
constexpr adrc::Coefficient kNone{0, 32};         // zero

template <int N>
AdrcDesign design() {
  return N == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}

const Q15 kPlusOne = Q15::from_raw(32767), kMinusOne = Q15::from_raw(-32768), kZero{};

/// Configures c with d, checks the flag is clear, runs `ticks` ticks of
/// (r, y, u_ff) and returns saturated(); then checks clear_saturation().
template <typename Ctrl, typename Design>
bool saturates(Ctrl& c, const Design& d, Q15 r, Q15 y, Q15 u_ff = Q15{}, int ticks = 3) {
  EXPECT_EQ(c.configure(d), Status::kOk);
  EXPECT_FALSE(c.saturated());
  for (int k = 0; k < ticks; ++k) (void)c.step(r, y, u_ff);
  const bool s = c.saturated();
  c.clear_saturation();
  EXPECT_FALSE(c.saturated());
  return s;
}

/// The ADRC's clamps, on the ADRC's own set (`Set::coefficients` of the
/// ADRC, or the exact PID's `.adrc`): `part` picks it out of a design.
template <typename Ctrl, int N, typename Design, typename Part>
void adrc_paths(const Design& base, Part part) {
  Ctrl c;
  EXPECT_FALSE(saturates(c, base, kPlusOne, kMinusOne, kZero, 2000)) << "a full-scale error alone";
  // w integrates the error: with x1 held at 0 (l1 = 0, no model input) at a
  // full-scale error it reaches its clamp.
  auto d = base;
  part(d).l1 = kNone;
  part(d).lw = kLargest;
  if constexpr (N == 1) {
    part(d).c1 = kNone;
  } else {
    part(d).c2 = kNone;
    part(d).l2 = kNone;
  }
  EXPECT_TRUE(saturates(c, d, kZero, kPlusOne, kZero, 40)) << "w";
  // x1 integrates the model's input: with w held (lw = 0), no correction
  // (l1 = 0), a law that ignores x1 (kr = 0), u_ff = -1/4 and limits that
  // keep the command at +1/4 or more, the observer's input u_applied - u_ff
  // stays a quarter of full scale above w and x1 drifts to its clamp.
  d = base;
  part(d).l1 = kNone;
  part(d).lw = kNone;
  part(d).kr = kNone;
  if constexpr (N == 1) {
    part(d).c1 = kLargest;
  } else {
    part(d).l2 = kNone;
    part(d).kv = kNone;
  }
  const adrc::Q15Limits quarter{8192, 16384, 0};
  d.coefficients.limits = quarter;
  part(d).limits = quarter;
  EXPECT_TRUE(saturates(c, d, kZero, kZero, Q15::from_raw(-8192), 4000)) << "x1";
  // configure() clears the flag.
  ASSERT_EQ(c.configure(base), Status::kOk);
  EXPECT_FALSE(c.saturated());
}

template <typename Ctrl, typename Design, typename Part>
void adrc_order2_paths(const Design& base, Part part) {
  Ctrl c;
  auto d = base;
  part(d).l1 = kNone;
  part(d).l2 = kLargest;  // x2 = x2 + c2 q + l2 e
  part(d).lw = kNone;
  part(d).a12 = kNone;  // x1 held at 0: e = y
  EXPECT_TRUE(saturates(c, d, kZero, kPlusOne, kZero, 40)) << "x2";
}

TEST(Q15SaturationFlag, EveryAdrcPathSetsIt) {
  const auto own = [](auto& d) -> auto& { return d.coefficients; };
  adrc_paths<adrc::Q15Adrc<1>, 1>(adrc::design_q15_adrc<1>(design<1>(), adrc::Seconds{kH}, kScaling), own);
  const auto o2 = adrc::design_q15_adrc<2>(design<2>(), adrc::Seconds{kH}, kScaling);
  adrc_paths<adrc::Q15Adrc<2>, 2>(o2, own);
  adrc_order2_paths<adrc::Q15Adrc<2>>(o2, own);
}

template <int N>
void pidf_paths() {
  const auto base = adrc::design_q15_pidf<N>(design<N>(), adrc::Seconds{kH}, kScaling);
  adrc::Q15Pidf<N> c;
  EXPECT_FALSE(saturates(c, base, kPlusOne, kMinusOne, kZero, 100)) << "a full-scale error alone";
  auto d = base;
  if constexpr (N == 2) {
    d.coefficients.b1 = kLargest;  // v = v + (a11 - 1) v + b1 e, with no decay
    d.coefficients.a11m1 = kNone;
    d.coefficients.a01 = kNone;
    EXPECT_TRUE(saturates(c, d, kZero, kPlusOne, kZero, 40)) << "v";
    d = base;
    d.coefficients.a01 = kLargest;  // yf = yf + a01 (v + fb e): v grows, yf follows it past 2 Y
    d.coefficients.b1 = kLargest;
    d.coefficients.a11m1 = kNone;
    EXPECT_TRUE(saturates(c, d, kZero, kPlusOne, kZero, 100)) << "yf";
  }
  // The integrator without tracking winds up to its clamp.
  d = base;
  d.coefficients.anti_windup = adrc::AntiWindup::kNone;
  d.coefficients.ki_h = kLargest;
  EXPECT_TRUE(saturates(c, d, kPlusOne, kMinusOne, kZero, 40)) << "integrator";
  EXPECT_EQ(c.integral(), (1 << 30) - 1);
  ASSERT_EQ(c.configure(base), Status::kOk);
  EXPECT_FALSE(c.saturated());
}

TEST(Q15SaturationFlag, EveryPidfPathSetsIt) {
  pidf_paths<1>();
  pidf_paths<2>();
}

// The exact PID runs the ADRC's observer and law: the same clamps.
TEST(Q15SaturationFlag, EveryExactPidPathSetsIt) {
  const auto adrc_part = [](auto& d) -> auto& { return d.coefficients.adrc; };
  adrc_paths<adrc::Q15PidfExact<1>, 1>(adrc::design_q15_pidf_exact<1>(design<1>(), adrc::Seconds{kH}, kScaling),
                                       adrc_part);
  const auto o2 = adrc::design_q15_pidf_exact<2>(design<2>(), adrc::Seconds{kH}, kScaling);
  adrc_paths<adrc::Q15PidfExact<2>, 2>(o2, adrc_part);
  adrc_order2_paths<adrc::Q15PidfExact<2>>(o2, adrc_part);
}

// The exact PID's feed v = u_a - u_ff - fb is the reference feedthrough
// minus what the limits removed: a full-scale step of y held at the limits
// takes it far outside the command format (before it was 32 bits wide and
// saturated within 17 ticks; the exact PID then left the ADRC it equals).
// Open loop: both see the same (r, y); their commands stay within 2 LSB of u
// for order 1 and 20 LSB for order 2, whose command falls by 2000 LSB per
// tick once y leaves the rail (the two forms round differently: 14 LSB
// measured; before the fix 71 LSB for order 1 and 16384 LSB for order 2).
template <int N>
void exact_pid_follows_adrc_through_a_held_error() {
  const adrc::OutputLimits<double> limits{-2.0, 2.0};
  adrc::Q15Adrc<N> a;
  adrc::Q15PidfExact<N> e;
  ASSERT_EQ(a.configure(adrc::design_q15_adrc<N>(design<N>(), adrc::Seconds{kH}, kScaling, limits)), Status::kOk);
  ASSERT_EQ(e.configure(adrc::design_q15_pidf_exact<N>(design<N>(), adrc::Seconds{kH}, kScaling, limits)), Status::kOk);
  int worst = 0;
  for (int k = 0; k < 3000; ++k) {
    const Q15 r = Q15::from_raw(16000);
    // y held at the lower rail for 0.3 s, then back to r along an exponential.
    const Q15 y = k < 300 ? kMinusOne : Q15::from_double(0.49 * (1.0 - 1.5 * std::exp(-(k - 300) * kH / 0.2)));
    const Q15 ua = a.step(r, y), ue = e.step(r, y);
    worst = std::max(worst, std::abs(ua.raw() - ue.raw()));
  }
  std::printf("order %d, y held at the rail: max |u_adrc - u_exact| = %d LSB of u\n", N, worst);
  EXPECT_LE(worst, N == 1 ? 2 : 20);
  EXPECT_FALSE(a.saturated());
  EXPECT_FALSE(e.saturated());
}

TEST(Q15Saturation, ExactPidFollowsAdrcThroughAHeldError) {
  exact_pid_follows_adrc_through_a_held_error<1>();
  exact_pid_follows_adrc_through_a_held_error<2>();
}

// The command limits acting is normal operation: a loop held at a tight
// limit for seconds, with KP r / b0 far beyond the command's full scale,
// leaves the flag clear (also checked by every test above through compare()).
TEST(Q15SaturationFlag, CommandLimitsDoNotSetIt) {
  adrc::Q15Adrc<2> a;
  adrc::Q15Pidf<2> p;
  adrc::Q15PidfExact<2> e;
  const adrc::OutputLimits<double> tight{-0.5, 0.5};
  EXPECT_FALSE(saturates(a, adrc::design_q15_adrc<2>(design<2>(), adrc::Seconds{kH}, kScaling, tight), kPlusOne,
                         kMinusOne, kZero, 5000));
  EXPECT_FALSE(saturates(p, adrc::design_q15_pidf<2>(design<2>(), adrc::Seconds{kH}, kScaling, tight), kPlusOne,
                         kMinusOne, kZero, 5000));
  EXPECT_FALSE(saturates(e, adrc::design_q15_pidf_exact<2>(design<2>(), adrc::Seconds{kH}, kScaling, tight), kPlusOne,
                         kMinusOne, kZero, 5000));
}

}  // namespace flag

}  // namespace
