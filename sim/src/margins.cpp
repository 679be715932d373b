// Stability margins of a sampled loop with dead time (adrc_sim/margins.hpp).
#include "adrc_sim/margins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "adrc/discretization.hpp"
#include "adrc/tuning.hpp"
#include "adrc_sim/closed_loop.hpp"
#include "adrc_sim/discretize.hpp"

namespace adrc_sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kLogPoints = 1500;
/// Largest number of delay states for which stability comes from the
/// eigenvalues; beyond, from the delay margin of the loop without the whole samples.
constexpr int kMaxDelayStates = 1200;

double wrap_pi(double a) {  // into (-pi, pi]
  a = std::fmod(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

/// Column j of the frequency response of a small discrete system at
/// z = exp(j w h) (compiled here with -O2: the scans evaluate it a few
/// hundred thousand times).
Complex respond(const StateSpace& sys, double w, Eigen::Index input) {
  const Complex z = std::polar(1.0, w * sys.sample_period_s);
  Eigen::MatrixXcd m = -sys.a.cast<Complex>();
  m.diagonal().array() += z;
  const Eigen::VectorXcd x = m.partialPivLu().solve(sys.b.col(input).cast<Complex>());
  return (sys.c.row(0).cast<Complex>() * x)(0) + sys.d(0, input);
}

/// The loop gain L = -Cy P on the grid and at any frequency.
class Loop {
 public:
  Loop(const StateSpace& controller, DelayedPlant plant) : controller_(controller), plant_(std::move(plant)) {}
  [[nodiscard]] Complex cy(double w) const { return respond(controller_, w, 1); }
  [[nodiscard]] Complex at(double w) const { return -cy(w) * response(plant_, w); }
  [[nodiscard]] double h() const { return plant_.sample_period_s; }
  [[nodiscard]] const DelayedPlant& plant() const { return plant_; }

 private:
  const StateSpace& controller_;
  DelayedPlant plant_;
};

std::vector<double> log_grid(double w_low, double w_nyquist) {
  std::vector<double> w = logspace(w_low, w_nyquist, kLogPoints);
  w.back() = w_nyquist;
  return w;
}

/// Bisection of a sign change of f on [a, b] (f(a), f(b) of opposite signs), in log w.
template <class F>
double bisect_log(F f, double a, double b) {
  const bool fa_positive = f(a) > 0.0;
  double la = std::log(a), lb = std::log(b);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (la + lb);
    if ((f(std::exp(mid)) > 0.0) == fa_positive) la = mid; else lb = mid;
  }
  return std::exp(0.5 * (la + lb));
}

/// The gain crossovers |L| = 1 (they do not depend on the whole samples of delay).
std::vector<double> crossovers(const Loop& loop, const std::vector<double>& grid) {
  auto f = [&](double w) { return std::log(std::abs(loop.at(w))); };
  std::vector<double> out;
  double prev = f(grid[0]);
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double cur = f(grid[i]);
    if ((prev > 0.0) != (cur > 0.0) && std::isfinite(prev) && std::isfinite(cur)) {
      out.push_back(bisect_log(f, grid[i - 1], grid[i]));
    }
    prev = cur;
  }
  return out;
}

/// The extra phase lag, in [0, 2 pi), that brings L(w) to -1 at a crossover.
double phase_to_go(const Loop& loop, double w) {
  double a = wrap_pi(std::arg(loop.at(w)) + kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a;
}

/// Smallest extra delay in samples, over the crossovers, that closes the
/// phase; +inf without crossovers.
double samples_to_go(const Loop& loop, const std::vector<double>& grid) {
  double best = kInf;
  for (double w : crossovers(loop, grid)) best = std::min(best, phase_to_go(loop, w) / (w * loop.h()));
  return best;
}

/// Peak of f over the grid, refined by golden-section search around the best point.
template <class F>
double peak(F f, const std::vector<double>& grid) {
  std::size_t best = 0;
  double best_value = -kInf;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double v = f(grid[i]);
    if (v > best_value) { best_value = v; best = i; }
  }
  double a = grid[best == 0 ? 0 : best - 1];
  double b = grid[std::min(best + 1, grid.size() - 1)];
  constexpr double kGolden = 0.6180339887498949;
  for (int i = 0; i < 60 && b > a; ++i) {
    const double c = b - kGolden * (b - a), d = a + kGolden * (b - a);
    if (f(c) > f(d)) b = d; else a = c;
  }
  return std::max(best_value, f(0.5 * (a + b)));
}

/// A similar matrix D^-1 A D with D diagonal of powers of two, rows and
/// columns of comparable norms (Parlett and Reinsch): the eigenvalues of a
/// loop with gains of 1/h^2 next to entries of h are accurate only after it.
Eigen::MatrixXd balanced(Eigen::MatrixXd a) {
  const Eigen::Index n = a.rows();
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::fabs(a(j, i));
        r += std::fabs(a(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      const double total = c + r;
      while (c < r / 2.0) { c *= 2.0; r /= 2.0; f *= 2.0; }
      while (c >= r * 2.0) { c /= 2.0; r *= 2.0; f /= 2.0; }
      if (c + r < 0.95 * total) {
        converged = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
  return a;
}

}  // namespace

DelayedPlant discretize_with_delay(const StateSpace& continuous_plant, double sample_period_s, double delay_s) {
  check_dimensions(continuous_plant);
  if (continuous_plant.is_discrete() || continuous_plant.inputs() != 1 || continuous_plant.outputs() != 1 ||
      continuous_plant.d(0, 0) != 0.0) {
    throw std::invalid_argument("discretize_with_delay: needs a continuous, strictly proper SISO plant");
  }
  if (!std::isfinite(sample_period_s) || !(sample_period_s > 0.0)) {
    throw std::invalid_argument("discretize_with_delay: sample period must be finite and > 0");
  }
  if (!std::isfinite(delay_s) || delay_s < 0.0) throw std::invalid_argument("discretize_with_delay: delay must be >= 0");
  const double h = sample_period_s;
  const double samples = delay_s / h;
  double whole = std::floor(samples + 1e-9);
  double theta = samples - whole;
  if (theta < 0.0) theta = 0.0;
  if (whole > 1e7) throw std::invalid_argument("discretize_with_delay: delay longer than 1e7 samples");
  const Eigen::Index n = continuous_plant.states();
  const ZohMatrices full = zoh_matrices(continuous_plant.a, continuous_plant.b, h);
  const ZohMatrices early = zoh_matrices(continuous_plant.a, continuous_plant.b, theta * h);     // v(k-1) part
  const ZohMatrices late = zoh_matrices(continuous_plant.a, continuous_plant.b, (1.0 - theta) * h);  // v(k) part
  DelayedPlant p;
  p.sample_period_s = h;
  p.whole_samples = static_cast<int>(whole);
  StateSpace& f = p.fraction;
  f.sample_period_s = h;
  f.a = Eigen::MatrixXd::Zero(n + 1, n + 1);
  f.a.topLeftCorner(n, n) = full.phi;
  f.a.topRightCorner(n, 1) = late.phi * early.gam;
  f.b = Eigen::MatrixXd::Zero(n + 1, 1);
  f.b.topRows(n) = late.gam;
  f.b(n, 0) = 1.0;
  f.c = Eigen::MatrixXd::Zero(1, n + 1);
  f.c.leftCols(n) = continuous_plant.c;
  f.d = Eigen::MatrixXd::Zero(1, 1);
  return p;
}

StateSpace as_state_space(const DelayedPlant& plant) {
  const StateSpace& f = plant.fraction;
  const Eigen::Index nf = f.states();
  const Eigen::Index m = plant.whole_samples;
  StateSpace s;
  s.sample_period_s = plant.sample_period_s;
  // States [fraction; d_1 .. d_m], d_1(k+1) = u(k), d_i(k+1) = d_(i-1)(k), the fraction's input d_m.
  s.a = Eigen::MatrixXd::Zero(nf + m, nf + m);
  s.a.topLeftCorner(nf, nf) = f.a;
  s.b = Eigen::MatrixXd::Zero(nf + m, 1);
  if (m == 0) {
    s.b.topRows(nf) = f.b;
  } else {
    s.a.block(0, nf + m - 1, nf, 1) = f.b;
    s.b(nf, 0) = 1.0;
    for (Eigen::Index i = 1; i < m; ++i) s.a(nf + i, nf + i - 1) = 1.0;
  }
  s.c = Eigen::MatrixXd::Zero(1, nf + m);
  s.c.leftCols(nf) = f.c;
  s.d = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

Complex response(const DelayedPlant& plant, double w_rad_s) {
  const double phase = -w_rad_s * plant.sample_period_s * static_cast<double>(plant.whole_samples);
  return std::polar(1.0, phase) * respond(plant.fraction, w_rad_s, 0);
}

bool closed_loop_stable(const StateSpace& controller, const StateSpace& plant, double delay_s, double gain) {
  StateSpace scaled = plant;
  scaled.c *= gain;
  const DelayedPlant p = discretize_with_delay(scaled, controller.sample_period_s, delay_s);
  if (p.whole_samples > kMaxDelayStates) {
    // The loop with the fraction of a sample only, and its delay margin.
    const double fraction_s = delay_s - p.whole_samples * controller.sample_period_s;
    StateSpace unit = plant;
    unit.c *= gain;
    const double wc = 1e-3 / controller.sample_period_s;
    const LoopMargins m = loop_margins(controller, unit, std::max(0.0, fraction_s), wc);
    return m.stable && m.delay_margin_s > p.whole_samples * controller.sample_period_s;
  }
  const StateSpace cl = close_loop(controller, as_state_space(p));
  const Eigen::VectorXcd ev = eigenvalues(balanced(cl.a));
  double radius = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) radius = std::max(radius, std::abs(ev(i)));
  return radius < 1.0;
}

LoopMargins loop_margins(const StateSpace& controller, const StateSpace& plant, double delay_s, double wc_rad_s,
                         bool with_delay_margin, bool with_stability) {
  check_dimensions(controller);
  if (!controller.is_discrete() || controller.inputs() != 2 || controller.outputs() != 1) {
    throw std::invalid_argument("loop_margins: needs a discrete controller [r, y] -> u");
  }
  const double h = controller.sample_period_s;
  const double w_nyquist = kPi / h;
  const double w_low_rad_s = 1e-3 * wc_rad_s;
  if (!(w_low_rad_s > 0.0) || !(w_low_rad_s < w_nyquist)) {
    throw std::invalid_argument("loop_margins: the design bandwidth must be in (0, 1000 pi / h)");
  }
  const Loop loop(controller, discretize_with_delay(plant, h, delay_s));
  const std::vector<double> grid = log_grid(w_low_rad_s, w_nyquist);
  // The dense grid adds linear spacing fine enough for the phase of the whole samples.
  std::vector<double> dense = grid;
  const int linear = 16 * (loop.plant().whole_samples + 2) + 200;
  for (int i = 1; i < linear; ++i) dense.push_back(w_nyquist * i / linear);
  std::sort(dense.begin(), dense.end());
  dense.erase(std::remove_if(dense.begin(), dense.end(), [&](double w) { return w < w_low_rad_s; }), dense.end());

  LoopMargins m;
  m.ms = peak([&](double w) { return 1.0 / std::abs(1.0 + loop.at(w)); }, dense);
  m.mt = peak([&](double w) { const Complex l = loop.at(w); return std::abs(l / (1.0 + l)); }, dense);
  std::vector<double> above_wc;
  for (double w : grid) {
    if (w >= wc_rad_s) above_wc.push_back(w);
  }
  if (above_wc.empty() || above_wc.front() > wc_rad_s) above_wc.insert(above_wc.begin(), std::min(wc_rad_s, w_nyquist));
  m.noise_gain = peak([&](double w) { return std::abs(loop.cy(w)); }, above_wc);
  m.stable = with_stability && closed_loop_stable(controller, plant, delay_s);

  // Gain margins: crossings of the negative real axis (and z = -1).
  m.gain_margin = kInf;
  m.gain_margin_low = 0.0;
  auto critical = [&](Complex l, double w) {
    if (!(l.real() < 0.0)) return;
    const double k = -1.0 / l.real();
    if (k > 1.0 && k < m.gain_margin) {
      m.gain_margin = k;
      m.gain_margin_rad_s = w;
    }
    if (k < 1.0) m.gain_margin_low = std::max(m.gain_margin_low, k);
  };
  auto im = [&](double w) { return loop.at(w).imag(); };
  double prev = im(dense[0]);
  for (std::size_t i = 1; i < dense.size(); ++i) {
    const double cur = im(dense[i]);
    if ((prev > 0.0) != (cur > 0.0)) {
      const double w = bisect_log(im, dense[i - 1], dense[i]);
      critical(loop.at(w), w);
    }
    prev = cur;
  }
  critical(Complex(loop.at(w_nyquist).real(), 0.0), w_nyquist);

  // Phase margin at the crossovers.
  m.phase_margin_deg = kInf;
  for (double w : crossovers(loop, grid)) {
    const double pm = wrap_pi(std::arg(loop.at(w)) + kPi) * 180.0 / kPi;
    if (pm < m.phase_margin_deg) { m.phase_margin_deg = pm; m.crossover_rad_s = w; }
  }

  // Delay margin: n whole samples and a fraction theta with F(theta) = n,
  // F(theta) = the samples still to go from the plant delayed by delay + theta h.
  auto samples_at = [&](double theta) {
    const Loop shifted(controller, discretize_with_delay(plant, h, delay_s + theta * h));
    return samples_to_go(shifted, grid);
  };
  if (!with_delay_margin || !m.stable) return m;
  const double f0 = samples_at(0.0);
  if (!std::isfinite(f0)) {
    m.delay_margin_s = kInf;
    return m;
  }
  // F falls by one sample over theta in [0, 1] (F(1) = F(0) - 1); where it
  // would fall below 0 the phase wraps by 2 pi and F jumps up by 2 pi / (w h)
  // >= 2 samples: a value above F(0) + 1/2 is past the crossing too.
  const double n = std::floor(f0);
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double f = samples_at(mid);
    if (f >= n && f <= f0 + 0.5) lo = mid; else hi = mid;
  }
  m.delay_margin_s = (n + 0.5 * (lo + hi)) * h;
  return m;
}

StateSpace pidf_discrete(const adrc::AdrcDesign& design, double sample_period_s) {
  if (adrc::validate(design) != adrc::Status::kOk || !std::isfinite(sample_period_s) || !(sample_period_s > 0.0)) {
    throw std::invalid_argument("pidf_discrete: design or sample period rejected");
  }
  const adrc::PidfGains g = adrc::pidf_equivalent(design);
  const double h = sample_period_s;
  const Eigen::Index nf = design.order;
  Eigen::MatrixXd ad(nf, nf);
  Eigen::VectorXd bd(nf);
  if (nf == 1) {
    const adrc::FirstOrderFilter f = adrc::discretize_first_order(g.tf_s, h);
    ad(0, 0) = f.a;
    bd(0) = f.b;
  } else {
    const adrc::SecondOrderFilter f = adrc::discretize_second_order(g.tf_s, g.d, h);
    ad << f.ad[0][0], f.ad[0][1], f.ad[1][0], f.ad[1][1];
    bd << f.bd[0], f.bd[1];
  }
  // Each quantity of the tick as a row over [s; r; y], s = [xf; I; e_prev].
  const Eigen::Index ns = nf + 2, cols = ns + 2;
  const Eigen::Index ir = ns, iy = ns + 1;
  Eigen::MatrixXd xf = Eigen::MatrixXd::Zero(nf, cols);
  xf.leftCols(nf) = ad;
  xf.col(iy) = bd;
  Eigen::RowVectorXd e = -xf.row(0);
  e(ir) += 1.0;
  Eigen::RowVectorXd integ = Eigen::RowVectorXd::Zero(cols);
  integ(nf) = 1.0;
  integ += g.ki * h / 2.0 * e;
  integ(nf + 1) += g.ki * h / 2.0;
  Eigen::RowVectorXd u = integ - g.kp * xf.row(0);
  u(ir) += g.kp * g.b;
  if (nf == 2) u -= g.kd * xf.row(1);
  Eigen::MatrixXd next(ns, cols);
  next.topRows(nf) = xf;
  next.row(nf) = integ;
  next.row(nf + 1) = e;
  StateSpace s;
  s.sample_period_s = h;
  s.a = next.leftCols(ns);
  s.b = next.rightCols(2);
  s.c = u.leftCols(ns);
  s.d = u.rightCols(2);
  return s;
}

}  // namespace adrc_sim
