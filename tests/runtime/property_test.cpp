// Property tests over random designs: for each controller family
// (ADRC, PIDF, exact PIDF) 1000 random closed loops, each run in double, in
// float and in Q15 on the same plant, compared with the double controller of
// the same family; the ADRC's double run is also compared with its exact
// PIDF, tick for tick. The draws cover orders 1 and 2, b0 of both signs,
// h from 10 us to 10 ms, plants 5 x faster to 5 x slower than the design and
// with a high-frequency gain off by up to 2 x, limits off, loose (with a
// rate limit) and tight (1.05-1.6 x the steady-state command), feed-forward
// on (a constant plus a sinusoid) and off, a second reference step, a
// manual interval (limited loops) and a re-tune to a second design mid-run
// (ADRC and PIDF: every arithmetic gets the same events at the same tick),
// and for the PIDF every anti-windup mode: tracking with its default time
// or a drawn one, clamping, none (drawn from a stream of their own, so the
// other draws are those of before).
// Deterministic: seeded per family, so a failure names the draw to rerun.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"

namespace {

constexpr int kDrawsPerFamily = 1000;
/// Float against double: max |y_float - y_double| in units of max(|r|, |y|)
/// (measured worst over these draws: 2.2e-6 ADRC, 8.2e-6 PIDF, a clamping
/// draw with tight limits, 9.7e-7 before the anti-windup draws; 5.4e-5
/// before the deviation form and the compensated sums). A wrong feature (feed-forward,
/// limits, rate, signs) gives errors of order 1.
constexpr double kFloatTolerance = 2e-5;
/// Q15 against double: max |y_q15 - y_double| in LSB of y: the promise, 2,
/// plus twice what the rounding of the Q15 interfaces alone does to this loop
/// (the double controller fed y, r, u_ff rounded to Q15 and its command
/// rounded to Q15: some loops, rate-limited or slow, move by more than an LSB
/// from that rounding alone, whatever the controller's arithmetic).
constexpr double kQ15ToleranceLsb = 2.0;
/// No run may exceed that bound (no allowance for outliers).
/// ADRC against its exact PIDF in double, relative to the largest command.
constexpr double kExactTolerance = 1e-9;

enum class Family { kAdrc, kPidf, kPidfExact };
const char* name_of(Family f) { return f == Family::kAdrc ? "adrc" : f == Family::kPidf ? "pidf" : "pidf-exact"; }

struct Draw {
  int index = 0;
  adrc::AdrcDesign design;
  double h = 1e-3;
  double plant_gain = 1.0, plant_time_s = 1.0, plant_damping = 1.0;
  double r = 1.0;
  int limit_kind = 0;  // 0 off, 1 loose with a rate limit, 2 tight
  adrc::OutputLimits<double> limits;
  bool feed_forward = false;
  double ff_offset = 0.0, ff_amplitude = 0.0, ff_w_rad_s = 0.0;
  std::size_t ticks = 0;
  bool manual = false;  // manual mode over [manual_from, manual_to) with u_manual
  std::size_t manual_from = 0, manual_to = 0;
  double u_manual = 0.0;  // on the Q15 grid of u_full_scale(), so every arithmetic applies the same value
  bool retune = false;  // re-tune to design2 at retune_tick
  std::size_t retune_tick = 0;
  adrc::AdrcDesign design2;
  adrc::AntiWindup anti_windup = adrc::AntiWindup::kTracking;  // the PIDF family's
  double tracking_time_s = 0.0;  // kTracking: 0 for the default, else >= h

  /// The Q15 full scale of u: twice the limit's bound, or of the command
  /// (known after the double run: `largest`), and of u_ff.
  [[nodiscard]] double u_full_scale(double largest) const {
    double u_big = limit_kind != 0 ? limits.u_max : largest;
    if (feed_forward) u_big = std::fmax(u_big, std::fabs(ff_offset) + ff_amplitude);
    return 2.0 * u_big;
  }
  [[nodiscard]] double reference(std::size_t k) const { return k < ticks * 6 / 10 ? r : -0.5 * r; }
  [[nodiscard]] double u_ff(std::size_t k) const {
    if (!feed_forward) return 0.0;
    return ff_offset + ff_amplitude * std::sin(ff_w_rad_s * h * static_cast<double>(k));
  }
  [[nodiscard]] std::string describe() const {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "draw %d: order %d Tset %.4g g %.3g b0 %.4g h %.3g | plant K %.4g T %.4g D %.3g | r %.3g | limits "
                  "%d [%.4g, %.4g] rate %.4g | ff %d (%.3g + %.3g sin) | ticks %zu | manual %d (%.4g) | retune %d "
                  "(Tset %.4g g %.3g b0 %.4g) | anti-windup %d Tt %.3g",
                  index, design.order, design.settling_time_s, design.observer_factor, design.b0, h, plant_gain,
                  plant_time_s, plant_damping, r, limit_kind, limits.u_min, limits.u_max, limits.rate_per_s,
                  feed_forward ? 1 : 0, ff_offset, ff_amplitude, ticks, manual ? 1 : 0, u_manual, retune ? 1 : 0,
                  design2.settling_time_s, design2.observer_factor, design2.b0, static_cast<int>(anti_windup),
                  tracking_time_s);
    return buf;
  }
};

Draw draw(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u01(rng)); };
  Draw d;
  d.index = index;
  const int order = index % 2 == 0 ? 1 : 2;
  d.h = log_uniform(1e-5, 1e-2);
  const double wc_h = log_uniform(2e-3, 0.1);
  const double g = log_uniform(3.0, 20.0);
  const double wc = wc_h / d.h;
  const double b0 = (u01(rng) < 0.5 ? -1.0 : 1.0) * log_uniform(0.1, 1000.0);
  d.design = {order, adrc::Seconds{(order == 1 ? 4.0 : 6.0) / wc}, adrc::ObserverFactor{g}, adrc::InputGain{b0}};
  // The plant K / (T s + 1) or K / (T^2 s^2 + 2 D T s + 1): T from 5 x faster
  // to 5 x slower than 1 / wc, its high-frequency gain K / T^n within 2 x of b0.
  d.plant_time_s = log_uniform(0.2, 5.0) / wc;
  d.plant_damping = 0.7 + 0.8 * u01(rng);
  d.plant_gain = b0 * std::pow(d.plant_time_s, order) * log_uniform(0.5, 2.0);
  d.r = (u01(rng) < 0.5 ? -1.0 : 1.0) * (0.2 + 1.8 * u01(rng));
  const double u_ss = std::fabs(d.r / d.plant_gain);  // steady-state command magnitude
  d.limit_kind = static_cast<int>(u01(rng) * 3.0);
  if (d.limit_kind == 1) {
    const double bound = (3.0 + 3.0 * u01(rng)) * u_ss;
    d.limits = {-bound, bound, adrc::PerSecond{20.0 * u_ss * wc}};
  } else if (d.limit_kind == 2) {
    const double bound = (1.05 + 0.55 * u01(rng)) * u_ss;
    d.limits = {-bound, bound};
  }
  d.feed_forward = u01(rng) < 0.5;
  d.ff_offset = (u01(rng) - 0.5) * u_ss;
  d.ff_amplitude = 0.2 * u_ss * u01(rng);
  d.ff_w_rad_s = wc / 3.0;
  d.ticks = static_cast<std::size_t>(std::lround(2.5 * d.design.settling_time_s / d.h)) + 1;
  d.manual = d.limit_kind != 0 && u01(rng) < 0.5;
  d.manual_from = d.ticks / 5;
  d.manual_to = d.ticks * 3 / 10;
  const double fs = d.u_full_scale(0.0);  // known in advance where there are limits (manual draws only)
  const double sign = d.r / d.plant_gain > 0 ? 1.0 : -1.0;
  const double share = 0.5 + 0.5 * u01(rng);
  d.u_manual = d.manual ? std::round(share * sign * u_ss / fs * 32768.0) / 32768.0 * fs : 0.0;
  d.retune = u01(rng) < 0.5;
  d.retune_tick = d.ticks * 2 / 5;
  d.design2 = d.design;
  d.design2.settling_time_s *= log_uniform(0.7, 1.4);
  d.design2.observer_factor *= log_uniform(0.8, 1.25);
  d.design2.b0 *= log_uniform(0.8, 1.25);
  // The PIDF's anti-windup: half the draws the default, the rest a drawn
  // tracking time (0.1 to 10 x the settling time), clamping or none.
  std::mt19937_64 aw_rng(0x5eedULL + static_cast<unsigned long long>(index));
  std::uniform_real_distribution<double> aw01(0.0, 1.0);
  const double pick = aw01(aw_rng);
  if (pick >= 0.5 && pick < 0.7) {
    d.tracking_time_s = std::fmax(d.h, d.design.settling_time_s * std::pow(10.0, 2.0 * aw01(aw_rng) - 1.0));
  } else if (pick >= 0.7) {
    d.anti_windup = pick < 0.85 ? adrc::AntiWindup::kClamping : adrc::AntiWindup::kNone;
  }
  return d;
}

struct Run {
  std::vector<double> y, u;
  /// Q15 runs: ticks whose output left the limits in force, or (automatic
  /// ticks with a rate limit) moved by more than its step from the last
  /// output: the limits are limits, never exceeded.
  int magnitude_violations = 0, rate_violations = 0;
  int rate_limited_ticks = 0;  // automatic ticks with a rate limit in force
};

/// The closed loop with the plant in double (exact ZOH) and a controller
/// seen through step(r, y, u_ff) -> applied command in units of u.
/// Events before the tick's step: manual mode on and off, the re-tune.
struct Event {
  bool manual_on, manual_off, retune;
};
Event event_at(const Draw& d, std::size_t k) {
  return {d.manual && k == d.manual_from, d.manual && k == d.manual_to, d.retune && k == d.retune_tick};
}

template <typename Step, typename Events>
Run closed_loop(const Draw& d, Step step, Events events) {
  const adrc_sim::StateSpace continuous = d.design.order == 1
                                              ? adrc_sim::first_order_plant(d.plant_gain, d.plant_time_s)
                                              : adrc_sim::second_order_plant(d.plant_gain, d.plant_time_s,
                                                                             d.plant_damping);
  const adrc_sim::StateSpace p = adrc_sim::internal::discrete_plant(continuous, d.h);
  const auto n = static_cast<std::size_t>(p.states());
  std::array<std::array<double, 2>, 2> a{};
  std::array<double, 2> b{}, c{}, x{};
  for (std::size_t i = 0; i < n; ++i) {
    b[i] = p.b(static_cast<Eigen::Index>(i), 0);
    c[i] = p.c(0, static_cast<Eigen::Index>(i));
    for (std::size_t j = 0; j < n; ++j) a[i][j] = p.a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }
  Run out;
  out.y.reserve(d.ticks);
  out.u.reserve(d.ticks);
  for (std::size_t k = 0; k < d.ticks; ++k) {
    const double y = c[0] * x[0] + c[1] * x[1];
    events(event_at(d, k));
    const double u = step(d.reference(k), y, d.u_ff(k));
    out.y.push_back(y);
    out.u.push_back(u);
    x = {a[0][0] * x[0] + a[0][1] * x[1] + b[0] * u, a[1][0] * x[0] + a[1][1] * x[1] + b[1] * u};
  }
  return out;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double e : v) m = std::fmax(m, std::fabs(e));
  return m;
}
double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::fmax(m, std::fabs(a[i] - b[i]));
  return m;
}

/// The Q15 interfaces' rounding around a double controller: the grid of
/// the scaling, moved by `offset` LSB (0: the Q15 grid itself; another
/// offset gives another realisation of the same rounding, whose errors have
/// the same bound and distribution).
struct Grid {
  adrc::Q15Scaling scaling;
  double offset = 0.0;
};

/// x rounded to the grid of full scale fs moved by offset LSB (offset 0: as
/// Q15::from_double, back in units).
double on_q15_grid(double x, double fs, double offset = 0.0) {
  const double shift = offset * fs / 32768.0;
  return adrc::Q15::from_double((x + shift) / fs).to_double() * fs - shift;
}

/// `retune(ctrl)` performs the draw's re-tune (the family's own call). With
/// `grid`, the controller sees r, y and u_ff rounded to Q15 and its command
/// is rounded to Q15 before the plant (the interfaces of a Q15 controller),
/// and so is the manual command.
template <typename Ctrl, typename T, typename Retune>
Run run_floating(const Draw& d, Ctrl& c, Retune retune, const Grid* grid = nullptr) {
  return closed_loop(
      d,
      [&](double r, double y, double ff) {
        if (grid != nullptr) {
          r = on_q15_grid(r, grid->scaling.y_full_scale, grid->offset);
          y = on_q15_grid(y, grid->scaling.y_full_scale, grid->offset);
          ff = on_q15_grid(ff, grid->scaling.u_full_scale, grid->offset);
        }
        const T rt = static_cast<T>(r), yt = static_cast<T>(y), ft = static_cast<T>(ff);
        const auto u = static_cast<double>(d.feed_forward ? c.step(rt, yt, ft) : c.step(rt, yt));
        return grid != nullptr ? on_q15_grid(u, grid->scaling.u_full_scale, grid->offset) : u;
      },
      [&](const Event& e) {
        // The manual command too is on the Q15 grid behind the interfaces:
        // the first automatic tick continues from it.
        const double u_manual = grid != nullptr ? on_q15_grid(d.u_manual, grid->scaling.u_full_scale) : d.u_manual;
        if (e.manual_on) c.set_manual(static_cast<T>(u_manual));
        if (e.manual_off) c.set_automatic();
        if (e.retune) {
          EXPECT_EQ(retune(c), adrc::Status::kOk) << d.describe();
        }
      });
}

template <typename Ctrl, typename Retune>
Run run_q15(const Draw& d, Ctrl& c, const adrc::Q15Scaling& s, Retune retune) {
  int magnitude = 0, rate = 0, rated = 0;
  int last = c.applied_command().raw();
  Run run = closed_loop(
      d,
      [&](double r, double y, double ff) {
        const adrc::Q15 rq = adrc::Q15::from_double(r / s.y_full_scale);
        const adrc::Q15 yq = adrc::Q15::from_double(y / s.y_full_scale);
        const adrc::Q15 fq = adrc::Q15::from_double(ff / s.u_full_scale);
        const bool automatic = c.mode() == adrc::Mode::kAutomatic;
        const adrc::Q15 u = d.feed_forward ? c.step(rq, yq, fq) : c.step(rq, yq);
        const adrc::Q15Limits l = c.limits();
        magnitude += (u.raw() < l.u_min || u.raw() > l.u_max) ? 1 : 0;
        if (automatic && l.max_step != 0) {
          ++rated;
          rate += std::abs(u.raw() - last) > l.max_step ? 1 : 0;
        }
        last = u.raw();
        return u.to_double() * s.u_full_scale;
      },
      [&](const Event& e) {
        if (e.manual_on) c.set_manual(adrc::Q15::from_double(d.u_manual / s.u_full_scale));
        if (e.manual_off) c.set_automatic();
        if (e.retune) {
          EXPECT_EQ(retune(c), adrc::Status::kOk) << d.describe();
        }
      });
  run.magnitude_violations = magnitude;
  run.rate_violations = rate;
  run.rate_limited_ticks = rated;
  return run;
}

/// One family's controllers for one order, in each arithmetic.
template <int N>
struct Controllers {
  static Run run(Family f, const Draw& d, bool single, const Grid* grid = nullptr) {
    const auto by_design = [&](auto& c) { return c.retune(d.design2, adrc::Seconds{d.h}); };
    const auto none = [](auto&) { return adrc::Status::kOk; };  // PidfExact has no retune: no draw asks it
    if (f == Family::kAdrc) {
      if (single) {
        adrc::Adrc<float, N> c;
        EXPECT_EQ(c.configure(d.design, adrc::Seconds{d.h}, float_limits(d)), adrc::Status::kOk) << d.describe();
        return run_floating<decltype(c), float>(d, c, by_design);
      }
      adrc::Adrc<double, N> c;
      EXPECT_EQ(c.configure(d.design, adrc::Seconds{d.h}, d.limits), adrc::Status::kOk) << d.describe();
      return run_floating<decltype(c), double>(d, c, by_design, grid);
    }
    if (f == Family::kPidfExact) {
      if (single) {
        adrc::PidfExact<float, N> c;
        EXPECT_EQ(c.configure(d.design, adrc::Seconds{d.h}, float_limits(d)), adrc::Status::kOk) << d.describe();
        return run_floating<decltype(c), float>(d, c, none);
      }
      adrc::PidfExact<double, N> c;
      EXPECT_EQ(c.configure(d.design, adrc::Seconds{d.h}, d.limits), adrc::Status::kOk) << d.describe();
      return run_floating<decltype(c), double>(d, c, none, grid);
    }
    if (single) {
      adrc::Pidf<float, N> c;
      adrc::PidfOptions<float> o;
      o.limits = float_limits(d);
      o.anti_windup = d.anti_windup;
      o.tracking_time_s = adrc::Seconds{d.tracking_time_s};
      EXPECT_EQ(c.configure(d.design, adrc::Seconds{d.h}, o), adrc::Status::kOk) << d.describe();
      return run_floating<decltype(c), float>(d, c, by_design);
    }
    adrc::Pidf<double, N> c;
    adrc::PidfOptions<double> o;
    o.limits = d.limits;
    o.anti_windup = d.anti_windup;
    o.tracking_time_s = adrc::Seconds{d.tracking_time_s};
    EXPECT_EQ(c.configure(d.design, adrc::Seconds{d.h}, o), adrc::Status::kOk) << d.describe();
    return run_floating<decltype(c), double>(d, c, by_design, grid);
  }

  /// The Q15 run, or the design's refusal status. Each set runs on the
  /// controller of the precision it needs (the extended one takes every set:
  /// a retune to a set of the other precision runs on it).
  template <template <int, adrc::Q15Precision> class Ctrl, typename Set, typename Retune>
  static adrc::Status run_q15_with(const Draw& d, const adrc::Q15Scaling& s, const Set& q, const Set& q2,
                                   Retune retune, Run& out) {
    if (q.status != adrc::Status::kOk) return q.status;
    if (d.retune && q2.status != adrc::Status::kOk) return q2.status;
    const bool extended = q.coefficients.precision == adrc::Q15Precision::kExtended ||
                          (d.retune && q2.coefficients.precision == adrc::Q15Precision::kExtended);
    adrc::with_q15_precision(extended ? adrc::Q15Precision::kExtended : adrc::Q15Precision::kStandard,
                             [&](auto p) {
                               Ctrl<N, p.value> c;
                               EXPECT_EQ(c.configure(q), adrc::Status::kOk);
                               out = run_q15(d, c, s, [&](auto& ctrl) { return retune(ctrl); });
                             });
    return adrc::Status::kOk;
  }
  static adrc::Status run_q15_of(Family f, const Draw& d, const adrc::Q15Scaling& s, Run& out) {
    if (f == Family::kAdrc) {
      const auto q = adrc::design_q15_adrc<N>(d.design, adrc::Seconds{d.h}, s, d.limits);
      const auto q2 = adrc::design_q15_adrc<N>(d.design2, adrc::Seconds{d.h}, s, d.limits);
      return run_q15_with<adrc::Q15Adrc>(d, s, q, q2, [&](auto& ctrl) { return ctrl.retune(q2); }, out);
    }
    if (f == Family::kPidf) {
      const adrc::Seconds tt{d.tracking_time_s};
      const auto q = adrc::design_q15_pidf<N>(d.design, adrc::Seconds{d.h}, s, d.limits, d.anti_windup, tt);
      const auto q2 = adrc::design_q15_pidf<N>(d.design2, adrc::Seconds{d.h}, s, d.limits, d.anti_windup, tt);
      return run_q15_with<adrc::Q15Pidf>(d, s, q, q2, [&](auto& ctrl) { return ctrl.retune(q2); }, out);
    }
    const auto q = adrc::design_q15_pidf_exact<N>(d.design, adrc::Seconds{d.h}, s, d.limits);
    Draw no_retune = d;
    no_retune.retune = false;
    return run_q15_with<adrc::Q15PidfExact>(no_retune, s, q, q, [](auto&) { return adrc::Status::kOk; }, out);
  }

  static adrc::OutputLimits<float> float_limits(const Draw& d) {
    adrc::OutputLimits<float> out{static_cast<float>(d.limits.u_min), static_cast<float>(d.limits.u_max)};
    out.rate_per_s = static_cast<float>(d.limits.rate_per_s);
    return out;
  }
};

struct Summary {
  int runs = 0, unstable = 0, q15_refused = 0, q15_runs = 0;
  int float_failures = 0, q15_failures = 0, exact_failures = 0;
  int sensitive = 0;  // loops that the interfaces' rounding alone moves by more than 1 LSB
  int beyond_pidf_bound = 0;  // PIDF draws beyond the PIDF's own sample-period bound (skipped)
  int q15_exceeding = 0;  // Q15 runs beyond the bound (at most kQ15Exceeding, by at most kQ15ExcessLsb)
  double worst_float = 0.0, worst_q15_lsb = 0.0, worst_exact = 0.0;
  std::map<adrc::Status, int> refusals;  // the Q15 designs' refusal statuses
  int limit_violations = 0;               // Q15 ticks beyond the magnitude or the rate limit
  long rate_limited_ticks = 0;            // Q15 automatic ticks with a rate limit in force
};

/// The rate limit a Q15 design of the draw applies: its per-tick step in
/// the command format, back in units of u per second.
template <int N>
double q15_rate_per_s(Family f, const Draw& d, const adrc::Q15Scaling& s) {
  if (!std::isfinite(d.limits.rate_per_s)) return d.limits.rate_per_s;
  adrc::Q15Limits lim{};
  if (f == Family::kAdrc) {
    lim = adrc::design_q15_adrc<N>(d.design, adrc::Seconds{d.h}, s, d.limits).coefficients.limits;
  } else if (f == Family::kPidf) {
    lim = adrc::design_q15_pidf<N>(d.design, adrc::Seconds{d.h}, s, d.limits).coefficients.limits;
  } else {
    lim = adrc::design_q15_pidf_exact<N>(d.design, adrc::Seconds{d.h}, s, d.limits).coefficients.limits;
  }
  if (lim.max_step == 0) return HUGE_VAL;
  return static_cast<double>(lim.max_step) / 32768.0 * s.u_full_scale / d.h;  // whole LSB per tick
}

template <int N>
void check_draw(Family f, Draw d, Summary& sum) {
  // The draws reach the ADRC's bound on h; the PIDF's own (docs/theory.md) is
  // lower at high g: such draws are not PIDF configurations (counted).
  if (f == Family::kPidf &&
      (adrc::validate_for_order(d.design, adrc::Seconds{d.h}, N, adrc::Family::kPidf) != adrc::Status::kOk ||
       (d.retune &&
        adrc::validate_for_order(d.design2, adrc::Seconds{d.h}, N, adrc::Family::kPidf) != adrc::Status::kOk))) {
    ++sum.beyond_pidf_bound;
    return;
  }
  if (f == Family::kPidfExact) d.retune = false;  // PidfExact has no retune (yet)
  const Run ref = Controllers<N>::run(f, d, false);
  const double y_scale = std::fmax(std::fabs(d.r), max_abs(ref.y));
  // A loop the draw made unstable (plant far from the model) says nothing
  // about the arithmetic: counted, and bounded below.
  if (!std::isfinite(y_scale) || y_scale > 20.0 * std::fabs(d.r)) {
    ++sum.unstable;
    return;
  }
  ++sum.runs;
  const Run single = Controllers<N>::run(f, d, true);
  const double e_float = max_abs_diff(single.y, ref.y) / y_scale;
  sum.worst_float = std::fmax(sum.worst_float, e_float);
  if (!(e_float <= kFloatTolerance) && ++sum.float_failures <= 3) {
    ADD_FAILURE() << name_of(f) << " float: " << e_float << " of |r| " << d.describe();
  }

  if (f == Family::kAdrc && !d.retune) {  // ADRC against its exact PIDF, both in double
    const Run exact = Controllers<N>::run(Family::kPidfExact, d, false);
    const double e_exact = max_abs_diff(exact.u, ref.u) / std::fmax(max_abs(ref.u), 1e-300);
    sum.worst_exact = std::fmax(sum.worst_exact, e_exact);
    if (!(e_exact <= kExactTolerance) && ++sum.exact_failures <= 3) {
      ADD_FAILURE() << "adrc vs pidf-exact: " << e_exact << " " << d.describe();
    }
  }

  // Q15 with the documented scaling rule: Y twice the largest |y| or |r|, U
  // twice the largest command (the limit's bound when limited) and u_ff.
  const adrc::Q15Scaling s{adrc::YFullScale{2.0 * y_scale}, adrc::UFullScale{d.u_full_scale(max_abs(ref.u))}};
  Run q;
  const adrc::Status st = Controllers<N>::run_q15_of(f, d, s, q);
  if (st != adrc::Status::kOk) {
    ++sum.q15_refused;
    ++sum.refusals[st];
    return;
  }
  ++sum.q15_runs;
  sum.limit_violations += q.magnitude_violations + q.rate_violations;
  sum.rate_limited_ticks += q.rate_limited_ticks;
  if (q.magnitude_violations + q.rate_violations != 0) {
    ADD_FAILURE() << name_of(f) << " q15 output beyond its limits: " << q.magnitude_violations << " ticks (magnitude), "
                  << q.rate_violations << " (rate) " << d.describe();
  }
  const double lsb = s.y_full_scale / 32768.0;
  const double e_q15 = max_abs_diff(q.y, ref.y) / lsb;
  sum.worst_q15_lsb = std::fmax(sum.worst_q15_lsb, e_q15);
  double bound = kQ15ToleranceLsb;
  if (!(e_q15 <= bound)) {
    // How much the Q15 interfaces' rounding alone moves this loop, and the
    // same with the rate limit the Q15 design holds (its per-tick step
    // rounded to the command format: a loop riding its rate limit for
    // several ticks adds that rounding up).
    // The interfaces' own effect: the largest of three realisations of
    // their rounding (the Q15 grid and the grid moved by 1/3 and 2/3 LSB: a
    // loop that amplifies rounding noise, high gain from y to u, moves by
    // amounts one realisation does not bound), and the same with the rate
    // limit the Q15 design holds (its per-tick step in whole LSB: a loop
    // riding its rate limit for several ticks adds that rounding up).
    double sensitivity = 0.0;
    for (double offset : {0.0, 1.0 / 3.0, 2.0 / 3.0}) {
      const Grid grid{s, offset};
      const Run rounded = Controllers<N>::run(f, d, false, &grid);
      sensitivity = std::fmax(sensitivity, max_abs_diff(rounded.y, ref.y) / lsb);
    }
    Draw dq = d;
    dq.limits.rate_per_s = q15_rate_per_s<N>(f, d, s);
    const Grid grid{s, 0.0};
    const Run rate_rounded = Controllers<N>::run(f, dq, false, &grid);
    sensitivity = std::fmax(sensitivity, max_abs_diff(rate_rounded.y, ref.y) / lsb);
    bound += 2.0 * sensitivity;
    if (sensitivity > 1.0) ++sum.sensitive;
  }
  if (!(e_q15 <= bound)) {
    ++sum.q15_exceeding;
    std::printf("%s q15 beyond the bound: %.3g LSB of y (bound %.3g) %s\n", name_of(f), e_q15, bound,
                d.describe().c_str());
    if (++sum.q15_failures <= 3) {
      ADD_FAILURE() << name_of(f) << " q15: " << e_q15 << " LSB of y (bound " << bound << ") " << d.describe();
    }
  }
}

/// ADRC_PROPERTY_SEED (an integer added to each family's seed) draws other
/// designs: the release checks run this test on seeds besides the default.
unsigned seed_offset() {
  const char* env = std::getenv("ADRC_PROPERTY_SEED");
  return env != nullptr ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 0U;
}

void check_family(Family f, unsigned seed) {
  std::mt19937_64 rng(seed + seed_offset());
  Summary sum;
  for (int i = 0; i < kDrawsPerFamily; ++i) {
    const Draw d = draw(rng, i);
    if (d.design.order == 1) check_draw<1>(f, d, sum);
    else check_draw<2>(f, d, sum);
  }
  std::printf("%s: %d draws, %d closed loops compared (%d unstable skipped, %d beyond the PIDF's bound); worst float "
              "%.3g of |r|; Q15 %d runs "
              "(%d designs refused), worst %.3g LSB of y (%d loops move > 1 LSB from the interfaces' rounding alone); "
              "ADRC vs exact PIDF %.3g; failures: float %d, Q15 %d, exact %d\n",
              name_of(f), kDrawsPerFamily, sum.runs, sum.unstable, sum.beyond_pidf_bound, sum.worst_float, sum.q15_runs,
              sum.q15_refused,
              sum.worst_q15_lsb, sum.sensitive, sum.worst_exact, sum.float_failures, sum.q15_failures,
              sum.exact_failures);
  for (const auto& [status, n] : sum.refusals) std::printf("  Q15 refused %d: %s\n", n, adrc::to_string(status));
  std::printf("  Q15 limits: %d ticks beyond them (%ld automatic ticks under a rate limit)\n", sum.limit_violations,
              sum.rate_limited_ticks);
  EXPECT_EQ(sum.limit_violations, 0) << "the limits are limits";
  EXPECT_GT(sum.rate_limited_ticks, 10000) << "the draws must exercise the rate limit";
  EXPECT_EQ(sum.float_failures + sum.q15_failures + sum.exact_failures, 0);
  EXPECT_EQ(sum.q15_exceeding, 0) << "Q15 runs beyond 2 LSB plus twice the interfaces' rounding";
  // The draws must exercise the arithmetic, not the stability bound.
  EXPECT_LE(sum.unstable, kDrawsPerFamily / 20) << "too many unstable draws";
  EXPECT_LE(sum.q15_refused, kDrawsPerFamily / 20) << "too many refused Q15 designs";
}

TEST(Property, AdrcFloatAndQ15FollowDoubleAndEqualTheExactPidfOverRandomDesigns) {
  check_family(Family::kAdrc, 16001);
}
TEST(Property, PidfFloatAndQ15FollowDoubleOverRandomDesigns) { check_family(Family::kPidf, 16002); }
TEST(Property, PidfExactFloatAndQ15FollowDoubleOverRandomDesigns) { check_family(Family::kPidfExact, 16003); }

}  // namespace
