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
//   reported applied command reaches the observer d + 1 ticks later.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <deque>
#include <limits>
#include <random>

#include "adrc/adrc.hpp"
#include "adrc/pidf_exact.hpp"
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

const AdrcDesign kDesign{1, Seconds{1.0}, adrc::ObserverFactor{5.0}, adrc::InputGain{2.0}};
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

}  // namespace
