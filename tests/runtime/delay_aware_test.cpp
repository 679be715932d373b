// The delay-aware ADRC (DelayAwareAdrc<T, N, C>: the observer driven by the
// command of d ticks ago) against its definitions, over random designs:
// - d = 0 is the plain ADRC, bit for bit, in every mode (limits, rate
//   limit, feed-forward, manual, set_applied_command, apply);
// - double is the linear model of the delayed-input observer
//   (adrc_sim::adrc_discrete_observer_form with d delay states), told the
//   applied command less u_ff, with limits active;
// - on a model plant whose dead time is d samples the observer's estimate
//   is the plant's state (the estimation error no longer depends on u);
// - float follows double in closed loops with dead time, through manual
//   mode and an apply() to another d;
// - refusals change nothing; apply() is bumpless across a change of d; the
//   reported applied command reaches the observer d + 1 ticks later;
// - Q15 (Q15DelayAwareAdrc<N, C>): d = 0 is the Q15Adrc bit for bit; in
//   closed loops with dead time (y quantised to Q15) its loop follows the
//   loop of the double delay-aware ADRC of the same design within 5 LSB of
//   Y (measured 0.55 / 3.8 for orders 1 / 2), no state leaving its format
//   and every limit kept; a compile-time set
//   (Q15Fixed, a ring of exactly d) gives the run-time controller's bits;
//   the same refusals, bumpless apply, manual and reported command.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <deque>
#include <limits>
#include <random>

#include "adrc/adrc.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/discretize.hpp"
#include "adrc_sim/margins.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::DelayCompensation;
using adrc::Seconds;
using adrc::Status;

constexpr double kInf = std::numeric_limits<double>::infinity();

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

struct Draw {
  AdrcDesign design;
  double h = 1e-3;
  int d = 0;
  double limit = kInf;      // symmetric magnitude limit
  double rate = kInf;       // rate limit, units of u per s
  bool feed_forward = false;
  double plant_gain = 1.0;  // K of K / (T s + 1)^n, T = 1 s: slower and faster than the model
};

/// A design with b0 of either sign, h from 1 us to 10 ms (within the
/// observer's bound), d from 0 to capacity, limits off / loose / tight
/// (with a rate limit on some), feed-forward on half.
Draw draw(std::mt19937_64& rng, int order, int capacity) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Draw c;
  const double sign = u01(rng) < 0.5 ? -1.0 : 1.0;
  const double b0 = sign * log_uniform(rng, 0.1, 10.0);
  const double g = log_uniform(rng, 2.0, 20.0);
  c.h = log_uniform(rng, 1e-6, 1e-2);
  // Tset from 30 to 3000 samples (wo h = g (4 or 6) h / Tset well inside 10).
  const double tset = c.h * log_uniform(rng, 30.0, 3000.0) * g / 4.0;
  c.design = {order, Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{b0}};
  c.d = static_cast<int>(u01(rng) * (capacity + 1));
  const int kind = static_cast<int>(u01(rng) * 3.0);
  c.limit = kind == 0 ? kInf : kind == 1 ? 20.0 / std::fabs(b0) : 1.2 / std::fabs(b0);
  if (kind != 0 && u01(rng) < 0.5) c.rate = 4.0 * c.limit / tset;
  c.feed_forward = u01(rng) < 0.5;
  c.plant_gain = sign * std::fabs(b0) * log_uniform(rng, 0.5, 2.0);
  return c;
}

template <typename T>
adrc::OutputLimits<T> limits_of(const Draw& c) {
  return {static_cast<T>(-c.limit), static_cast<T>(c.limit), adrc::PerSecond{c.rate}};
}

/// A plant K / (T s + 1)^n (T = 1 s, or the model's integrator chain) with a
/// dead time of whole samples, ZOH, stepped tick by tick.
class DelayedPlant {
 public:
  DelayedPlant(const adrc_sim::StateSpace& continuous, double h, int dead_samples)
      : p_(adrc_sim::zoh(continuous, h)), x_(Eigen::VectorXd::Zero(p_.states())), line_(static_cast<std::size_t>(dead_samples), 0.0) {}
  double output() const { return (p_.c * x_)(0); }
  void advance(double u, double load = 0.0) {
    line_.push_back(u);
    const double u_in = line_.front() + load;
    line_.pop_front();
    x_ = p_.a * x_ + p_.b * u_in;
  }
  const Eigen::VectorXd& state() const { return x_; }

 private:
  adrc_sim::StateSpace p_;
  Eigen::VectorXd x_;
  std::deque<double> line_;
};

// ---- d = 0 is the plain ADRC ------------------------------------------------

template <typename T, int N>
void check_zero_delay_is_plain(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    const Draw c = draw(rng, N, 0);
    adrc::Adrc<T, N> plain;
    adrc::DelayAwareAdrc<T, N, 8> aware;
    ASSERT_EQ(plain.configure(c.design, Seconds{c.h}, limits_of<T>(c)), Status::kOk);
    ASSERT_EQ(aware.configure(decltype(aware)::design(c.design, Seconds{c.h}, limits_of<T>(c))), Status::kOk);
    double r = 0.0;
    const int ticks = 600;
    for (int k = 0; k < ticks; ++k) {
      if (k % 97 == 0) r = noise(rng) / std::fabs(c.design.b0);
      const T y = static_cast<T>(0.5 * noise(rng));
      const T ff = c.feed_forward ? static_cast<T>(0.1 * noise(rng)) : T(0);
      if (k == 200) {
        plain.set_manual(T(0.3));
        aware.set_manual(T(0.3));
      }
      if (k == 230) {
        plain.set_automatic();
        aware.set_automatic();
      }
      if (k == 400) {
        const AdrcDesign re{N, Seconds{c.design.settling_time_s * 0.8}, adrc::ObserverFactor{c.design.observer_factor},
                            adrc::InputGain{c.design.b0 * 1.1}};
        ASSERT_EQ(plain.retune(re, Seconds{c.h}), Status::kOk);
        ASSERT_EQ(aware.retune(re, Seconds{c.h}), Status::kOk);
      }
      const T a = plain.step(static_cast<T>(r), y, ff);
      const T b = aware.step(static_cast<T>(r), y, ff);
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "draw " << i << " tick " << k << ": " << a << " vs " << b;
      if (k % 13 == 5) {
        const T clamp = static_cast<T>(0.9) * a;
        plain.set_applied_command(clamp);
        aware.set_applied_command(clamp);
      }
    }
  }
}

TEST(DelayAwareAdrc, ZeroDelayIsThePlainAdrcBitForBit) {
  std::mt19937_64 rng(32001);
  check_zero_delay_is_plain<float, 1>(rng);
  check_zero_delay_is_plain<float, 2>(rng);
  check_zero_delay_is_plain<double, 1>(rng);
  check_zero_delay_is_plain<double, 2>(rng);
}

// ---- double is the delayed-input observer's linear model -------------------

template <int N>
double model_gap_worst(std::mt19937_64& rng, int draws) {
  std::normal_distribution<double> noise(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < draws; ++i) {
    const Draw c = draw(rng, N, 64);
    adrc::DelayAwareAdrc<double, N, 64> ctrl;
    const auto set = decltype(ctrl)::design(c.design, Seconds{c.h}, limits_of<double>(c), DelayCompensation{c.d});
    EXPECT_EQ(set.status, Status::kOk);
    EXPECT_EQ(ctrl.configure(set), Status::kOk);
    EXPECT_EQ(ctrl.delay_samples(), c.d);
    adrc_sim::LinearController model(adrc_sim::adrc_discrete_observer_form(c.design, c.h, c.d));
    double r = 0.0, gap = 0.0, scale = 1e-300;
    for (int k = 0; k < 800; ++k) {
      if (k % 150 == 0) r = noise(rng) / std::fabs(c.design.b0);
      const double y = 0.3 * noise(rng);
      const double ff = c.feed_forward ? 0.2 * noise(rng) : 0.0;
      const double u = ctrl.step(r, y, ff);
      const double u_model = model.step(r, y) + ff;
      // Where no limit acts, the command is the model's; the observer of
      // both is then told the applied command less u_ff.
      if (!ctrl.limited()) {
        gap = std::fmax(gap, std::fabs(u - u_model));
        scale = std::fmax(scale, std::fabs(u_model));
      }
      model.applied(u - ff);
    }
    worst = std::fmax(worst, gap / scale);
    EXPECT_LT(gap / scale, 1e-9) << "order " << N << " draw " << i << " d " << c.d << " h " << c.h;
  }
  return worst;
}

TEST(DelayAwareAdrc, DoubleIsTheDelayedInputObserverModel) {
  std::mt19937_64 rng(32002);
  const double w1 = model_gap_worst<1>(rng, 60);
  const double w2 = model_gap_worst<2>(rng, 60);
  std::printf("delay-aware double vs its linear model (120 draws, d 0..64, limits, u_ff): worst %.2e / %.2e\n", w1, w2);
}

// ---- the PIDF form: the exact discrete PIDF plus a filter of u(k) - u(k-d) --

/// The correction of docs/theory.md, "Delay-aware ADRC": with
/// M = I - L C, dp(k+1) = Phi M dp(k) + Gam (u_a(k-d) - u_a(k)) and
/// c(k) = -K M dp(k) / b0, all poles at beta. Built from the observer's
/// definition (the ZOH chain, L of adrc::discrete_observer), not from the
/// controller.
class DelayCorrection {
 public:
  DelayCorrection(const AdrcDesign& design, double h, int d) : line_(static_cast<std::size_t>(d), 0.0) {
    const adrc_sim::AdrcParts p = adrc_sim::adrc_parts(design);
    const adrc::DiscreteObserver obs = adrc::discrete_observer(design, h);
    const Eigen::Index n = p.a.rows();
    Eigen::VectorXd l(n);
    for (Eigen::Index i = 0; i < n; ++i) l(i) = obs.observer_gains[static_cast<std::size_t>(i)];
    const adrc_sim::ZohMatrices z = adrc_sim::zoh_matrices(p.a, p.b, h);
    m_ = Eigen::MatrixXd::Identity(n, n) - l * p.c;
    phi_m_ = z.phi * m_;
    gam_ = z.gam;
    k_ = p.k / p.b0;
    dp_ = Eigen::VectorXd::Zero(n);
  }
  double output() const { return -(k_ * m_ * dp_)(0); }
  /// After the tick: the applied command u_a(k).
  void advance(double u_applied) {
    double u_old = u_applied;  // d = 0: no correction
    if (!line_.empty()) {
      line_.push_back(u_applied);
      u_old = line_.front();
      line_.pop_front();
    }
    dp_ = phi_m_ * dp_ + gam_ * (u_old - u_applied);
  }

 private:
  std::deque<double> line_;
  Eigen::MatrixXd m_, phi_m_, gam_;
  Eigen::RowVectorXd k_;
  Eigen::VectorXd dp_;
};

template <int N>
double pidf_form_gap_worst(std::mt19937_64& rng, int draws) {
  std::normal_distribution<double> noise(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < draws; ++i) {
    Draw c = draw(rng, N, 64);
    c.feed_forward = false;
    adrc::DelayAwareAdrc<double, N, 64> aware;
    EXPECT_EQ(aware.configure(decltype(aware)::design(c.design, Seconds{c.h}, limits_of<double>(c),
                                                      DelayCompensation{c.d})),
              Status::kOk);
    adrc::PidfExact<double, N> pidf;  // unlimited: told the applied command
    EXPECT_EQ(pidf.configure(c.design, Seconds{c.h}), Status::kOk);
    DelayCorrection corr(c.design, c.h, c.d);
    double r = 0.0, gap = 0.0, scale = 1e-300;
    for (int k = 0; k < 1500; ++k) {
      if (k % 300 == 0) r = noise(rng) / std::fabs(c.design.b0);
      const double y = 0.3 * noise(rng);
      const double u = aware.step(r, y);
      const double u_form = pidf.step(r, y) + corr.output();
      if (!aware.limited()) {
        gap = std::fmax(gap, std::fabs(u - u_form));
        scale = std::fmax(scale, std::fabs(u_form));
      }
      pidf.set_applied_command(u);
      corr.advance(u);
    }
    worst = std::fmax(worst, gap / scale);
    EXPECT_LT(gap / scale, 1e-9) << "order " << N << " draw " << i << " d " << c.d << " h " << c.h;
  }
  return worst;
}

TEST(DelayAwareAdrc, IsTheExactPidfPlusAFilterOfTheCommandsInFlight) {
  std::mt19937_64 rng(32005);
  const double w1 = pidf_form_gap_worst<1>(rng, 40);
  const double w2 = pidf_form_gap_worst<2>(rng, 40);
  std::printf("delay-aware double vs PidfExact + the filter of u(k) - u(k-d) (80 draws, d 0..64, limits): worst "
              "%.2e / %.2e\n", w1, w2);
}

// ---- the observer is exact on the model plant with d samples of dead time ---

template <int N>
void check_exact_observer(std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    Draw c = draw(rng, N, 40);
    c.d = 1 + c.d;  // at least one sample
    adrc::DelayAwareAdrc<double, N, 41> aware;
    adrc::Adrc<double, N> plain;
    ASSERT_EQ(aware.configure(decltype(aware)::design(c.design, Seconds{c.h}, {}, DelayCompensation{c.d})), Status::kOk);
    ASSERT_EQ(plain.configure(c.design, Seconds{c.h}), Status::kOk);
    DelayedPlant pa(adrc_sim::integrator_chain(N, c.design.b0), c.h, c.d);
    DelayedPlant pp(adrc_sim::integrator_chain(N, c.design.b0), c.h, c.d);
    double err_aware = 0.0, err_plain = 0.0, scale = 1e-300;
    const int ticks = 400;
    for (int k = 0; k < ticks; ++k) {
      const double r = (k / 100) % 2 == 0 ? 1.0 : -0.5;
      const double ua = aware.step(r, pa.output());
      const double up = plain.step(r, pp.output());
      // The estimate of y (and y') after the correction is the plant's
      // state at this tick: the estimation error started at 0 and stays 0.
      const auto xa = aware.state();
      const auto xp = plain.state();
      for (int j = 0; j < N; ++j) {
        const auto slot = static_cast<std::size_t>(j);
        err_aware = std::fmax(err_aware, std::fabs(xa[slot] - pa.state()(j)));
        err_plain = std::fmax(err_plain, std::fabs(xp[slot] - pp.state()(j)));
        scale = std::fmax(scale, std::fabs(pa.state()(j)));
      }
      err_aware = std::fmax(err_aware, std::fabs(xa[static_cast<std::size_t>(N)]));  // no disturbance: f = 0
      pa.advance(ua);
      pp.advance(up);
    }
    EXPECT_LT(err_aware / scale, 1e-9) << "order " << N << " d " << c.d;
    EXPECT_GT(err_plain / scale, 1e3 * err_aware / scale) << "the plain observer is not exact on the delayed plant";
  }
}

TEST(DelayAwareAdrc, ObserverIsExactOnTheModelPlantWithItsDeadTime) {
  std::mt19937_64 rng(32003);
  check_exact_observer<1>(rng);
  check_exact_observer<2>(rng);
}

// ---- float follows double in closed loops with dead time --------------------

template <int N>
double float_gap_worst(std::mt19937_64& rng, int draws, int& skipped) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < draws; ++i) {
    Draw c = draw(rng, N, 32);
    // Slow the design to the dead time (the delay-aware rule of docs/tuning.md
    // needs Tset above about 15 (order 2) to 6 (order 1) dead times).
    const double dead_s = c.d * c.h;
    c.design.settling_time_s = std::fmax(c.design.settling_time_s, (N == 1 ? 8.0 : 20.0) * (dead_s + c.h));
    // The plant: the ADRC's time scale (T = Tset / 4), true dead time d h,
    // or off by one sample.
    const int plant_dead = std::max(0, c.d + static_cast<int>(u01(rng) * 3.0) - 1);
    const double t_plant = c.design.settling_time_s / 4.0;
    const adrc_sim::StateSpace plant =
        N == 1 ? adrc_sim::first_order_plant(c.plant_gain * t_plant, t_plant)
               : adrc_sim::second_order_plant(c.plant_gain * t_plant * t_plant, t_plant, 1.0);
    // A loop the draw made unstable or poorly damped (plant off the model,
    // dead time off by a sample) amplifies any rounding: skipped and counted.
    const auto m = adrc_sim::loop_margins(adrc_sim::adrc_discrete(c.design, c.h, c.d), plant, plant_dead * c.h,
                                          adrc::adrc_gains(c.design).wc_rad_s, false);
    if (!m.stable || m.ms > 2.5) {
      ++skipped;
      continue;
    }
    adrc::DelayAwareAdrc<double, N, 32> dbl;
    adrc::DelayAwareAdrc<float, N, 32> flt;
    EXPECT_EQ(dbl.configure(decltype(dbl)::design(c.design, Seconds{c.h}, limits_of<double>(c), DelayCompensation{c.d})),
              Status::kOk);
    EXPECT_EQ(flt.configure(decltype(flt)::design(c.design, Seconds{c.h}, limits_of<float>(c), DelayCompensation{c.d})),
              Status::kOk);
    DelayedPlant pd(plant, c.h, plant_dead), pf(plant, c.h, plant_dead);
    const int ticks = static_cast<int>(3.0 * c.design.settling_time_s / c.h);
    const int manual_from = ticks / 3, manual_to = manual_from + 1 + static_cast<int>(u01(rng) * 2 * c.d);
    const int reapply = 2 * ticks / 3;
    const int d_new = static_cast<int>(u01(rng) * 33);
    double gap = 0.0, scale = 1e-300;
    const double r = 1.0 / std::fabs(c.plant_gain) * 0.5;
    for (int k = 0; k < ticks; ++k) {
      const double ff = c.feed_forward ? 0.05 * std::sin(0.01 * k) : 0.0;
      const double load = k > ticks / 2 ? 0.3 / std::fabs(c.design.b0) : 0.0;
      if (k == manual_from) {
        dbl.set_manual(dbl.applied_command());
        flt.set_manual(flt.applied_command());
      }
      if (k == manual_to) {
        dbl.set_automatic();
        flt.set_automatic();
      }
      if (k == reapply) {
        EXPECT_EQ(dbl.apply(decltype(dbl)::design(c.design, Seconds{c.h}, limits_of<double>(c), DelayCompensation{d_new})),
                  Status::kOk);
        EXPECT_EQ(flt.apply(decltype(flt)::design(c.design, Seconds{c.h}, limits_of<float>(c), DelayCompensation{d_new})),
                  Status::kOk);
      }
      const double yd = pd.output(), yf = pf.output();
      const double ud = dbl.step(r, yd, ff);
      const double uf = static_cast<double>(flt.step(static_cast<float>(r), static_cast<float>(yf), static_cast<float>(ff)));
      EXPECT_TRUE(std::isfinite(uf));
      if (c.limit < kInf) {
        EXPECT_LE(std::fabs(uf), static_cast<float>(c.limit));
      }
      gap = std::fmax(gap, std::fabs(yd - yf));
      scale = std::fmax(scale, std::fmax(std::fabs(r), std::fabs(yd)));
      pd.advance(ud, load);
      pf.advance(uf, load);
    }
    worst = std::fmax(worst, gap / scale);
    EXPECT_LT(gap / scale, 2e-5) << "order " << N << " draw " << i << " d " << c.d << " h " << c.h;
  }
  return worst;
}

TEST(DelayAwareAdrc, FloatFollowsDoubleInClosedLoopsWithDeadTime) {
  std::mt19937_64 rng(32004);
  int skipped1 = 0, skipped2 = 0;
  const double w1 = float_gap_worst<1>(rng, 30, skipped1);
  const double w2 = float_gap_worst<2>(rng, 30, skipped2);
  std::printf("delay-aware float vs double, closed loops with dead time (2 x 30 draws, %d / %d skipped: unstable or "
              "Ms > 2.5): worst |y_f - y_d| / max(|r|, |y|) %.2e / %.2e\n", skipped1, skipped2, w1, w2);
  EXPECT_LE(skipped1 + skipped2, 15);
}

// ---- refusals, the set, bumpless apply, manual, the reported command --------

constexpr AdrcDesign kDesign{1, Seconds{1.0}, adrc::ObserverFactor{5.0}, adrc::InputGain{2.0}};
constexpr Seconds kH{1e-3};

TEST(DelayAwareAdrc, RefusesADelayBeyondItsCapacityAndChangesNothing) {
  EXPECT_EQ(adrc::Adrc1f::design(kDesign, kH, {}, DelayCompensation{1}).status, Status::kInvalidDelayCompensation);
  using C8 = adrc::DelayAwareAdrc<float, 1, 8>;
  using C16 = adrc::DelayAwareAdrc<float, 1, 16>;
  EXPECT_EQ(C8::design(kDesign, kH, {}, DelayCompensation{9}).status, Status::kInvalidDelayCompensation);
  EXPECT_EQ(C8::design(kDesign, kH, {}, DelayCompensation{-1}).status, Status::kInvalidDelayCompensation);
  EXPECT_EQ(C8::design(kDesign, kH, {}, DelayCompensation{8}).status, Status::kOk);
  // A set of a larger capacity moves to a smaller one only when its d fits.
  const auto set12 = C16::design(kDesign, kH, {}, DelayCompensation{12});
  ASSERT_EQ(set12.status, Status::kOk);
  C8 c;
  ASSERT_EQ(c.configure(C8::design(kDesign, kH, {}, DelayCompensation{3})), Status::kOk);
  for (int k = 0; k < 50; ++k) (void)c.step(1.0f, 0.01f * static_cast<float>(k));
  const C8 before = c;
  EXPECT_EQ(c.configure(set12), Status::kInvalidDelayCompensation);
  EXPECT_EQ(c.apply(set12), Status::kInvalidDelayCompensation);
  EXPECT_EQ(std::memcmp(&before, &c, sizeof c), 0);
  const auto set6 = C16::design(kDesign, kH, {}, DelayCompensation{6});
  EXPECT_EQ(c.apply(set6), Status::kOk);
  EXPECT_EQ(c.delay_samples(), 6);
  EXPECT_EQ(adrc::to_string(Status::kInvalidDelayCompensation),
            std::string("invalid delay compensation (must be 0 .. the controller's delay capacity samples; 0 for the "
                        "plain ADRC)"));
}

TEST(DelayAwareAdrc, CoefficientsRoundTripAndSize) {
  using C = adrc::DelayAwareAdrc<float, 2, 10>;
  C c;
  const AdrcDesign d2{2, Seconds{2.0}, adrc::ObserverFactor{5.0}, adrc::InputGain{1.0}};
  const auto set = C::design(d2, kH, {-1.0f, 1.0f}, DelayCompensation{7});
  ASSERT_EQ(c.configure(set), Status::kOk);
  const auto back = c.coefficients();
  EXPECT_EQ(back.delay_samples, 7);
  EXPECT_EQ(std::memcmp(&back.adrc.law, &set.coefficients.adrc.law, sizeof back.adrc.law), 0);
  for (int k = 0; k < 30; ++k) (void)c.step(1.0f, 0.02f * static_cast<float>(k));
  const C before = c;
  const float u_next_before = C(before).step(1.0f, 0.6f);
  ASSERT_EQ(c.apply({Status::kOk, back}), Status::kOk);
  EXPECT_EQ(c.step(1.0f, 0.6f), u_next_before) << "apply() of the set in force changes nothing";
  // The history: 11 floats and two 16-bit indexes, nothing else.
  EXPECT_EQ(sizeof(C), sizeof(adrc::Adrc<float, 2>) + 11 * sizeof(float) + 4);
  EXPECT_EQ(sizeof(adrc::DelayAwareAdrc<float, 1, 0>), sizeof(adrc::Adrc<float, 1>));
}

TEST(DelayAwareAdrc, ApplyToAnotherDelayIsBumpless) {
  using C = adrc::DelayAwareAdrc<double, 1, 20>;
  for (int d_old : {0, 3, 20}) {
    for (int d_new : {0, 1, 7, 20}) {
      C c;
      ASSERT_EQ(c.configure(C::design(kDesign, kH, {}, DelayCompensation{d_old})), Status::kOk);
      DelayedPlant p(adrc_sim::first_order_plant(1.0, 0.3), kH.value(), 5);
      double u = 0.0;
      for (int k = 0; k < 300; ++k) {
        u = c.step(1.0, p.output());
        p.advance(u);
      }
      ASSERT_EQ(c.apply(C::design(kDesign, kH, {}, DelayCompensation{d_new})), Status::kOk);
      // At the same reference and (nearly) the same measurement the next
      // command continues from the last one.
      const double u_next = c.step(1.0, p.output());
      EXPECT_NEAR(u_next, u, 0.02 * std::fabs(u) + 1e-3) << "d " << d_old << " -> " << d_new;
    }
  }
}

TEST(DelayAwareAdrc, ManualThenAutomaticStartsFromTheManualCommand) {
  using C = adrc::DelayAwareAdrc<float, 2, 16>;
  const AdrcDesign d2{2, Seconds{2.0}, adrc::ObserverFactor{5.0}, adrc::InputGain{1.0}};
  for (int manual_ticks : {1, 5, 16, 40}) {
    C c;
    ASSERT_EQ(c.configure(C::design(d2, kH, {}, DelayCompensation{12})), Status::kOk);
    for (int k = 0; k < 100; ++k) (void)c.step(1.0f, 0.001f * static_cast<float>(k));
    c.set_manual(0.25f);
    for (int k = 0; k < manual_ticks; ++k) EXPECT_EQ(c.step(1.0f, 0.2f), 0.25f);
    c.set_automatic();
    EXPECT_EQ(c.step(0.7f, 0.2f), 0.25f) << manual_ticks << " manual ticks";
    EXPECT_FALSE(c.fault());
  }
}

TEST(DelayAwareAdrc, TheReportedCommandReachesTheObserverDPlusOneTicksLater) {
  using C = adrc::DelayAwareAdrc<double, 1, 16>;
  constexpr int kD = 6;
  C a, b;
  ASSERT_EQ(a.configure(C::design(kDesign, kH, {}, DelayCompensation{kD})), Status::kOk);
  ASSERT_EQ(b.configure(C::design(kDesign, kH, {}, DelayCompensation{kD})), Status::kOk);
  for (int k = 0; k < 20; ++k) {
    (void)a.step(1.0, 0.0);
    (void)b.step(1.0, 0.0);
  }
  b.set_applied_command(b.applied_command() - 0.5);  // a clamp outside changed b's last command
  for (int k = 1; k <= kD + 2; ++k) {
    const double ua = a.step(1.0, 0.0), ub = b.step(1.0, 0.0);
    if (k <= kD) {
      EXPECT_EQ(ua, ub) << "tick " << k << ": the clamped command is still in flight";
    } else {
      EXPECT_NE(ua, ub) << "tick " << k << ": the observer has seen it";
    }
  }
}

TEST(DelayAwareAdrc, ANonFiniteSampleChangesNothing) {
  using C = adrc::DelayAwareAdrc<float, 1, 8>;
  C c;
  ASSERT_EQ(c.configure(C::design(kDesign, kH, {}, DelayCompensation{4})), Status::kOk);
  for (int k = 0; k < 10; ++k) (void)c.step(1.0f, 0.1f);
  C copy = c;
  const float held = c.step(1.0f, std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(c.fault());
  EXPECT_EQ(held, copy.applied_command());
  c.clear_fault();
  EXPECT_EQ(c.step(1.0f, 0.1f), copy.step(1.0f, 0.1f)) << "the history did not advance";
}

TEST(DelayAwareAdrc, DelaySamplesFor) {
  EXPECT_EQ(adrc::delay_samples_for(Seconds{0.02}, Seconds{0.001}), 20);
  EXPECT_EQ(adrc::delay_samples_for(Seconds{0.0237}, Seconds{0.001}), 23);
  EXPECT_EQ(adrc::delay_samples_for(Seconds{0.0}, Seconds{0.001}, 1), 1);
  EXPECT_EQ(adrc::delay_samples_for(Seconds{-1.0}, Seconds{0.001}), -1);
  EXPECT_EQ(adrc::delay_samples_for(Seconds{std::numeric_limits<double>::quiet_NaN()}, Seconds{0.001}), -1);
  static_assert(adrc::delay_samples_for(Seconds{0.3}, Seconds{0.1}) == 3, "0.3 / 0.1 is 3 samples, not 2");
}

// ---- Q15: Q15DelayAwareAdrc<N, C> -------------------------------------------

/// A random draw in Q15 terms: the design's Y = 1 (r = 0.5), the plant's DC
/// gain giving the steady command u_ss, U four times the command's reach,
/// limits off (the full scale) / loose (0.8 U) / tight (1.6 u_ss, with a rate
/// limit on some).
struct Q15Draw {
  Draw c;
  adrc_sim::StateSpace plant;
  int plant_dead = 0;
  double u_ss = 0.0;
  adrc::Q15Scaling scaling;
  adrc::OutputLimits<double> limits;
};
Q15Draw q15_draw(std::mt19937_64& rng, int order, int capacity) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Q15Draw q;
  q.c = draw(rng, order, capacity);
  const double dead_s = q.c.d * q.c.h;
  q.c.design.settling_time_s = std::fmax(q.c.design.settling_time_s, (order == 1 ? 8.0 : 20.0) * (dead_s + q.c.h));
  q.plant_dead = std::max(0, q.c.d + static_cast<int>(u01(rng) * 3.0) - 1);
  const double t_plant = q.c.design.settling_time_s / 4.0;
  q.plant = order == 1 ? adrc_sim::first_order_plant(q.c.plant_gain * t_plant, t_plant)
                       : adrc_sim::second_order_plant(q.c.plant_gain * t_plant * t_plant, t_plant, 1.0);
  const double dc = -(q.plant.c * q.plant.a.inverse() * q.plant.b)(0, 0);
  q.u_ss = 0.5 / dc;
  const double reach = 1.35 * std::fabs(q.u_ss);  // u_ss, the load (0.3 u_ss) and the feed-forward (0.05 u_ss)
  q.scaling = adrc::Q15Scaling{adrc::YFullScale{1.0}, adrc::UFullScale{4.0 * reach}};
  const int kind = static_cast<int>(u01(rng) * 3.0);
  const double limit = kind == 1 ? 3.2 * reach : 1.6 * std::fabs(q.u_ss);
  q.limits = {};
  if (kind != 0) {
    q.limits = {-limit, limit, adrc::PerSecond{u01(rng) < 0.5 ? 4.0 * limit / q.c.design.settling_time_s : kInf}};
  }
  return q;
}

double to_q15_units(double v, double full_scale) {
  const double x = std::nearbyint(v / full_scale * 32768.0);
  return std::fmin(32767.0, std::fmax(-32768.0, x));
}

/// Two closed loops on the same plant with dead time: a Q15 delay-aware
/// ADRC (of the precision its set needs) and the double delay-aware ADRC of
/// the same design and the Q15 set's limits, each on its own plant, through
/// manual mode, a set_applied_command() and an apply() to another d: the
/// worst |y_q15 - y_double| in LSB of Y; -1 when the Q15 design is refused
/// (below the Q15 floor).
template <int N>
double q15_gap_lsb(std::mt19937_64& rng, const Q15Draw& q, int d_new, bool& limit_kept) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  using Wide = adrc::Q15DelayAwareAdrc<N, 32, adrc::Q15Precision::kExtended>;
  const auto set = Wide::design(q.c.design, Seconds{q.c.h}, q.scaling, q.limits, DelayCompensation{q.c.d});
  if (set.status != Status::kOk) return -1.0;
  const auto reset = Wide::design(q.c.design, Seconds{q.c.h}, q.scaling, q.limits, DelayCompensation{d_new});
  if (reset.status != Status::kOk) return -1.0;
  const double y_fs = q.scaling.y_full_scale, u_fs = q.scaling.u_full_scale;
  // The double controller gets the Q15 set's limits: its bounds on the Q15
  // grid, its rate limit as the whole LSB per tick it rounds to.
  const adrc::Q15Limits& ql = set.coefficients.limits;
  const adrc::OutputLimits<double> dl{ql.u_min * u_fs / 32768.0, ql.u_max * u_fs / 32768.0,
                                      adrc::PerSecond{ql.max_step != 0 ? ql.max_step * u_fs / 32768.0 / q.c.h : kInf}};
  return adrc::with_q15_precision(set.coefficients.precision, [&](auto precision) {
    adrc::Q15DelayAwareAdrc<N, 32, precision.value> ctrl;
    adrc::DelayAwareAdrc<double, N, 32> dbl;
    EXPECT_EQ(ctrl.configure(set), Status::kOk);
    EXPECT_EQ(dbl.configure(decltype(dbl)::design(q.c.design, Seconds{q.c.h}, dl, DelayCompensation{q.c.d})),
              Status::kOk);
    DelayedPlant pq(q.plant, q.c.h, q.plant_dead), pd(q.plant, q.c.h, q.plant_dead);
    const int ticks = static_cast<int>(3.0 * q.c.design.settling_time_s / q.c.h);
    const int manual_from = ticks / 3, manual_to = manual_from + 1 + static_cast<int>(u01(rng) * 2 * q.c.d);
    const int reapply = 2 * ticks / 3, reported = ticks / 4;
    const double r = 0.5;
    double gap = 0.0;
    for (int k = 0; k < ticks; ++k) {
      const double ff = q.c.feed_forward ? 0.05 * q.u_ss * std::sin(0.01 * k) : 0.0;
      const double load = k > ticks / 2 ? 0.3 * q.u_ss : 0.0;
      if (k == manual_from) {
        ctrl.set_manual(ctrl.applied_command());
        dbl.set_manual(dbl.applied_command());
      }
      if (k == manual_to) {
        ctrl.set_automatic();
        dbl.set_automatic();
      }
      if (k == reapply) {
        EXPECT_EQ(ctrl.apply(reset), Status::kOk);
        EXPECT_EQ(dbl.apply(decltype(dbl)::design(q.c.design, Seconds{q.c.h}, dl, DelayCompensation{d_new})),
                  Status::kOk);
      }
      const double yq = to_q15_units(pq.output(), y_fs), ffq = to_q15_units(ff, u_fs);
      const adrc::Q15 uq = ctrl.step(adrc::Q15::from_double(r), adrc::Q15::from_raw(static_cast<std::int16_t>(yq)),
                                     adrc::Q15::from_raw(static_cast<std::int16_t>(ffq)));
      double ud = dbl.step(r * y_fs, pd.output(), ffq / 32768.0 * u_fs);
      double u_plant = uq.to_double() * u_fs;
      if (q.limits.u_max < kInf && std::fabs(u_plant) > q.limits.u_max * (1.0 + 1e-12) + u_fs / 32768.0) limit_kept = false;
      if (k == reported) {  // a clamp outside: 90 % of the command reached the plant
        const adrc::Q15 held = adrc::Q15::from_raw(static_cast<std::int16_t>(uq.raw() * 9 / 10));
        ctrl.set_applied_command(held);
        u_plant = held.to_double() * u_fs;
        ud *= 0.9;
        dbl.set_applied_command(ud);
      }
      gap = std::fmax(gap, std::fabs(pq.output() - pd.output()) / y_fs * 32768.0);
      pq.advance(u_plant, load);
      pd.advance(ud, load);
    }
    EXPECT_FALSE(ctrl.saturated()) << "a state left its format";
    return gap;
  });
}

TEST(Q15DelayAwareAdrc, FollowsDoubleOfTheSameSetInClosedLoopsWithDeadTime) {
  std::mt19937_64 rng(32015);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int order : {1, 2}) {
    double worst = 0.0;
    int run = 0, refused = 0, unstable = 0;
    for (int i = 0; i < 30; ++i) {
      const Q15Draw q = q15_draw(rng, order, 32);
      const auto m = adrc_sim::loop_margins(adrc_sim::adrc_discrete(q.c.design, q.c.h, q.c.d), q.plant,
                                            q.plant_dead * q.c.h, adrc::adrc_gains(q.c.design).wc_rad_s, false);
      if (!m.stable || m.ms > 2.5) {
        ++unstable;
        continue;
      }
      bool limit_kept = true;
      const int d_new = static_cast<int>(u01(rng) * 33);
      const double gap = order == 1 ? q15_gap_lsb<1>(rng, q, d_new, limit_kept) : q15_gap_lsb<2>(rng, q, d_new, limit_kept);
      if (gap < 0.0) {
        ++refused;
        continue;
      }
      ++run;
      worst = std::fmax(worst, gap);
      EXPECT_TRUE(limit_kept) << "order " << order << " draw " << i;
      EXPECT_LE(gap, 5.0) << "order " << order << " draw " << i << " d " << q.c.d << " h " << q.c.h;
    }
    std::printf("Q15 delay-aware vs double of the same set, order %d: %d loops (%d below the Q15 floor, %d unstable "
                "or Ms > 2.5 skipped): worst |y_q15 - y_double| %.2f LSB of Y\n", order, run, refused, unstable, worst);
    EXPECT_GE(run, 12);
  }
}

TEST(Q15DelayAwareAdrc, ZeroDelayIsTheQ15AdrcBitForBit) {
  std::mt19937_64 rng(32016);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int order : {1, 2}) {
    for (int i = 0; i < 30; ++i) {
      Q15Draw q = q15_draw(rng, order, 0);
      const auto run = [&](auto plain, auto aware) {
        using Plain = decltype(plain);
        using Aware = decltype(aware);
        const auto set = Plain::design(q.c.design, Seconds{q.c.h}, q.scaling, q.limits);
        if (set.status != Status::kOk || set.coefficients.precision != adrc::Q15Precision::kStandard) return;
        ASSERT_EQ(plain.configure(set), Status::kOk);
        ASSERT_EQ(aware.configure(Aware::design(q.c.design, Seconds{q.c.h}, q.scaling, q.limits)), Status::kOk);
        for (int k = 0; k < 500; ++k) {
          const auto y = adrc::Q15::from_double(std::fmax(-0.99, std::fmin(0.99, 0.4 * noise(rng))));
          const auto r = adrc::Q15::from_double(0.5);
          const auto ff = adrc::Q15::from_double(q.c.feed_forward ? 0.05 : 0.0);
          if (k == 150) {
            plain.set_manual(adrc::Q15::from_double(0.2));
            aware.set_manual(adrc::Q15::from_double(0.2));
          }
          if (k == 180) {
            plain.set_automatic();
            aware.set_automatic();
          }
          if (k == 300) {
            ASSERT_EQ(plain.apply(set), Status::kOk);
            ASSERT_EQ(aware.apply(set), Status::kOk);
          }
          const auto a = plain.step(r, y, ff);
          const auto b = aware.step(r, y, ff);
          ASSERT_EQ(a.raw(), b.raw()) << "order " << order << " draw " << i << " tick " << k;
          ASSERT_EQ(plain.w(), aware.w());
          ASSERT_EQ(plain.model_command(), aware.model_command());
          if (k % 17 == 3) {
            const auto held = adrc::Q15::from_raw(static_cast<std::int16_t>(a.raw() * 9 / 10));
            plain.set_applied_command(held);
            aware.set_applied_command(held);
          }
        }
      };
      if (order == 1) {
        run(adrc::Q15Adrc<1>{}, adrc::Q15DelayAwareAdrc<1, 8>{});
      } else {
        run(adrc::Q15Adrc<2>{}, adrc::Q15DelayAwareAdrc<2, 8>{});
      }
    }
  }
}

constexpr adrc::Q15Scaling kQ15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{4.0}};
constexpr auto kQ15DelaySet =
    adrc::Q15DelayAwareAdrc<1, 16>::design(kDesign, kH, kQ15Scaling, {}, DelayCompensation{12});

TEST(Q15DelayAwareAdrc, ACompileTimeSetRunsTheSameBitsWithARingOfExactlyD) {
  static_assert(kQ15DelaySet.status == Status::kOk, "the set is accepted");
  adrc::Q15Fixed<kQ15DelaySet> fixed;
  adrc::Q15DelayAwareAdrc<1, 16> runtime;
  ASSERT_EQ(runtime.configure(kQ15DelaySet), Status::kOk);
  EXPECT_EQ(fixed.delay_samples(), 12);
  DelayedPlant pf(adrc_sim::first_order_plant(2.0, 0.5), kH.value(), 12), pr(adrc_sim::first_order_plant(2.0, 0.5),
                                                                             kH.value(), 12);
  for (int k = 0; k < 3000; ++k) {
    const auto r = adrc::Q15::from_double(k < 1500 ? 0.4 : -0.2);
    const auto yf = adrc::Q15::from_double(pf.output() / 2.0), yr = adrc::Q15::from_double(pr.output() / 2.0);
    ASSERT_EQ(yf.raw(), yr.raw());
    const auto uf = fixed.step(r, yf), ur = runtime.step(r, yr);
    ASSERT_EQ(uf.raw(), ur.raw()) << "tick " << k;
    pf.advance(uf.to_double() * 4.0);
    pr.advance(ur.to_double() * 4.0);
  }
  // The ring holds d + 1 commands: 13 words beside the plain controller's states.
  EXPECT_EQ(sizeof(fixed), sizeof(adrc::Q15Fixed<kQ15DelaySet>));
  EXPECT_EQ(sizeof(adrc::Q15DelayAwareAdrc<1, 16>), sizeof(adrc::Q15Adrc<1>) + 17 * 4 + 4);
}

TEST(Q15DelayAwareAdrc, RefusalsChangeNothing) {
  using C8 = adrc::Q15DelayAwareAdrc<1, 8>;
  EXPECT_EQ(C8::design(kDesign, kH, kQ15Scaling, {}, DelayCompensation{9}).status, Status::kInvalidDelayCompensation);
  EXPECT_EQ(C8::design(kDesign, kH, kQ15Scaling, {}, DelayCompensation{-1}).status, Status::kInvalidDelayCompensation);
  EXPECT_EQ(adrc::design_q15_adrc<1>(kDesign, kH, kQ15Scaling, {}, DelayCompensation{256}).status,
            Status::kInvalidDelayCompensation);
  const auto set12 = adrc::design_q15_adrc<1>(kDesign, kH, kQ15Scaling, {}, DelayCompensation{12});
  ASSERT_EQ(set12.status, Status::kOk);
  // The plain Q15 ADRC refuses a set of d > 0; a ring of 8 one of d = 12.
  adrc::Q15Adrc<1> plain;
  ASSERT_EQ(plain.configure(adrc::Q15Adrc<1>::design(kDesign, kH, kQ15Scaling)), Status::kOk);
  C8 c;
  ASSERT_EQ(c.configure(C8::design(kDesign, kH, kQ15Scaling, {}, DelayCompensation{3})), Status::kOk);
  for (int k = 0; k < 50; ++k) {
    (void)plain.step(adrc::Q15::from_double(0.5), adrc::Q15::from_raw(static_cast<std::int16_t>(100 * k)));
    (void)c.step(adrc::Q15::from_double(0.5), adrc::Q15::from_raw(static_cast<std::int16_t>(100 * k)));
  }
  const adrc::Q15Adrc<1> plain_before = plain;
  const C8 before = c;
  EXPECT_EQ(plain.apply(set12), Status::kInvalidDelayCompensation);
  EXPECT_EQ(plain.configure(set12), Status::kInvalidDelayCompensation);
  EXPECT_EQ(c.apply(set12), Status::kInvalidDelayCompensation);
  EXPECT_EQ(c.configure(set12), Status::kInvalidDelayCompensation);
  EXPECT_EQ(std::memcmp(&plain_before, &plain, sizeof plain), 0);
  EXPECT_EQ(std::memcmp(&before, &c, sizeof c), 0);
  EXPECT_EQ(c.apply(C8::design(kDesign, kH, kQ15Scaling, {}, DelayCompensation{8})), Status::kOk);
  EXPECT_EQ(c.delay_samples(), 8);
  EXPECT_EQ(c.coefficients().delay_samples, 8);
}

TEST(Q15DelayAwareAdrc, ApplyToAnotherDelayIsBumplessAndManualResumes) {
  using C = adrc::Q15DelayAwareAdrc<1, 20>;
  for (int d_old : {0, 3, 20}) {
    for (int d_new : {0, 1, 7, 20}) {
      C c;
      ASSERT_EQ(c.configure(C::design(kDesign, kH, kQ15Scaling, {}, DelayCompensation{d_old})), Status::kOk);
      DelayedPlant p(adrc_sim::first_order_plant(1.0, 0.3), kH.value(), 5);
      adrc::Q15 u{};
      const auto r = adrc::Q15::from_double(0.25);
      for (int k = 0; k < 1500; ++k) {
        u = c.step(r, adrc::Q15::from_double(p.output() / 2.0));
        p.advance(u.to_double() * 4.0);
      }
      // Another design and d: the next command continues from the last one.
      const AdrcDesign faster{1, Seconds{0.7}, adrc::ObserverFactor{5.0}, adrc::InputGain{2.0}};
      ASSERT_EQ(c.apply(C::design(faster, kH, kQ15Scaling, {}, DelayCompensation{d_new})), Status::kOk);
      const adrc::Q15 u_next = c.step(r, adrc::Q15::from_double(p.output() / 2.0));
      EXPECT_LE(std::abs(u_next.raw() - u.raw()), 40) << "d " << d_old << " -> " << d_new;
      EXPECT_FALSE(c.saturated());
      // Manual for a few ticks, then automatic: the first automatic tick
      // gives the manual command.
      c.set_manual(adrc::Q15::from_double(0.1));
      for (int k = 0; k < d_new + 2; ++k) EXPECT_EQ(c.step(r, adrc::Q15::from_double(0.1)).raw(), 3277);
      c.set_automatic();
      EXPECT_EQ(c.step(r, adrc::Q15::from_double(0.1)).raw(), 3277);
    }
  }
}

TEST(Q15DelayAwareAdrc, TheReportedCommandReachesTheObserverDPlusOneTicksLater) {
  using C = adrc::Q15DelayAwareAdrc<1, 16>;
  constexpr int kD = 6;
  C a, b;
  const auto set = C::design(kDesign, kH, kQ15Scaling, {}, DelayCompensation{kD});
  ASSERT_EQ(a.configure(set), Status::kOk);
  ASSERT_EQ(b.configure(set), Status::kOk);
  const auto r = adrc::Q15::from_double(0.5), y = adrc::Q15::from_double(0.0);
  for (int k = 0; k < 20; ++k) {
    (void)a.step(r, y);
    (void)b.step(r, y);
  }
  b.set_applied_command(adrc::Q15::from_raw(static_cast<std::int16_t>(b.applied_command().raw() / 2)));
  for (int k = 1; k <= kD + 2; ++k) {
    const auto ua = a.step(r, y), ub = b.step(r, y);
    if (k <= kD) {
      EXPECT_EQ(ua.raw(), ub.raw()) << "tick " << k << ": the reported command is still in flight";
    } else {
      EXPECT_NE(ua.raw(), ub.raw()) << "tick " << k << ": the observer has seen it";
    }
  }
}

}  // namespace
