// Process models with dead time, their sampled responses and their closed
// loops with a discrete controller (adrc_tools/process_model.hpp).
#include "adrc_tools/process_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "adrc_sim/discretize.hpp"
#include "adrc_sim/plants.hpp"

namespace adrc::tools {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The exact update of the lag chain over a time tau with the input held at v.
struct LagStep {
  double a1 = 1.0, a2 = 1.0, c = 0.0, tau = 0.0;
  LagStep(const ProcessModel& m, double tau_s) : tau(tau_s) {
    if (m.kind == ModelKind::kIpdt || tau_s <= 0.0) return;
    a1 = std::exp(-tau_s / m.t1_s);
    if (m.kind == ModelKind::kSopdt) {
      a2 = std::exp(-tau_s / m.t2_s);
      const double d = m.t1_s - m.t2_s;
      c = std::fabs(d) > 1e-7 * m.t1_s ? m.t1_s / d * (a1 - a2) : tau_s / m.t1_s * a1;
    }
  }
  void apply(const ProcessModel& m, double v, double& x1, double& x2) const {
    if (tau <= 0.0) return;
    if (m.kind == ModelKind::kIpdt) {
      x1 += v * tau;
      return;
    }
    const double e1 = x1 - v, e2 = x2 - v;
    x1 = v + e1 * a1;
    if (m.kind == ModelKind::kSopdt) x2 = v + e2 * a2 + e1 * c;
  }
};

Eigen::MatrixXd row(std::initializer_list<double> v) {
  Eigen::MatrixXd m(1, static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) m(0, i++) = x;
  return m;
}

/// Peak of |u|, the IAE of y - r (rectangle rule), from tick `from`.
double iae_from(const adrc_sim::Trajectory& t, double h, std::size_t from = 0) {
  double s = 0.0;
  for (std::size_t k = from; k < t.y.size(); ++k) s += std::fabs(t.y[k] - t.r[k]) * h;
  return s;
}

}  // namespace

const char* name_of(ModelKind kind) {
  return kind == ModelKind::kFopdt ? "fopdt" : kind == ModelKind::kSopdt ? "sopdt" : "ipdt";
}

PlantSpec plant_spec_of(const ProcessModel& m) {
  PlantSpec p;
  p.gain = m.gain;
  if (m.kind == ModelKind::kIpdt) {
    p.order = 1;
    p.integrating = true;
    p.time_constant_s = 1.0;
  } else if (m.kind == ModelKind::kFopdt) {
    p.order = 1;
    p.time_constant_s = m.t1_s;
  } else {
    p.order = 2;
    p.time_constant_s = std::sqrt(m.t1_s * m.t2_s);
    p.damping = (m.t1_s + m.t2_s) / (2.0 * p.time_constant_s);
  }
  return p;
}

adrc_sim::StateSpace continuous_plant(const ProcessModel& m) {
  if (m.kind == ModelKind::kIpdt) return adrc_sim::integrator_chain(1, m.gain);
  if (m.kind == ModelKind::kFopdt) return adrc_sim::first_order_plant(m.gain, m.t1_s);
  // The cascade (T1 s + 1)^-1 then (T2 s + 1)^-1: well conditioned for T1 >> T2.
  adrc_sim::StateSpace p;
  p.a.resize(2, 2);
  p.a << -1.0 / m.t1_s, 0.0, 1.0 / m.t2_s, -1.0 / m.t2_s;
  p.b.resize(2, 1);
  p.b << m.gain / m.t1_s, 0.0;
  p.c = row({0.0, 1.0});
  p.d = Eigen::MatrixXd::Zero(1, 1);
  return p;
}

std::vector<double> unit_response(const ProcessModel& m, const std::vector<double>& w, double h) {
  const double samples = m.delay_s / h;
  const auto whole = static_cast<std::size_t>(std::floor(samples + 1e-9));
  const double theta = std::max(0.0, samples - static_cast<double>(whole));
  const LagStep early(m, theta * h), late(m, (1.0 - theta) * h);
  std::vector<double> g(w.size(), 0.0);
  double x1 = 0.0, x2 = 0.0;
  const bool two = m.kind == ModelKind::kSopdt;
  for (std::size_t k = 0; k < w.size(); ++k) {
    g[k] = two ? x2 : x1;
    early.apply(m, k >= whole + 1 ? w[k - whole - 1] : 0.0, x1, x2);
    late.apply(m, k >= whole ? w[k - whole] : 0.0, x1, x2);
  }
  return g;
}

double load_step_size(const ProcessModel& m, double h) {
  return m.self_regulating() ? 1.0 / std::fabs(m.gain) : 1.0 / std::fabs(m.gain * (m.delay_s + h));
}

LoopRun run_loop(const adrc_sim::StateSpace& controller, const ProcessModel& model, double duration_s, bool load) {
  const double h = controller.sample_period_s;
  const adrc_sim::DelayedPlant p = adrc_sim::discretize_with_delay(continuous_plant(model), h, model.delay_s);
  const auto m = static_cast<std::size_t>(p.whole_samples);
  const std::size_t n = tick_count(duration_s, h);
  auto run = [&](double r, double v_load) {
    adrc_sim::Trajectory out;
    out.t.resize(n);
    out.r.assign(n, r);
    out.y.resize(n);
    out.u.resize(n);
    Eigen::VectorXd xc = Eigen::VectorXd::Zero(controller.states());
    Eigen::VectorXd xp = Eigen::VectorXd::Zero(p.fraction.states());
    Eigen::Vector2d in;
    std::vector<double> plant_input(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const double y = (p.fraction.c * xp)(0);
      in << r, y;
      const double u = (controller.c * xc + controller.d * in)(0);
      xc = controller.a * xc + controller.b * in;
      out.t[k] = static_cast<double>(k) * h;
      out.y[k] = y;
      out.u[k] = u;
      // The load acts at the plant input, before the dead time.
      plant_input[k] = u + v_load;
      const double v = k >= m ? plant_input[k - m] : 0.0;
      xp = p.fraction.a * xp + p.fraction.b.col(0) * v;
      if (!std::isfinite(y) || std::fabs(y) > 1e12) {
        out.t.resize(k + 1);
        out.r.resize(k + 1);
        out.y.resize(k + 1);
        out.u.resize(k + 1);
        break;
      }
    }
    return out;
  };
  LoopRun out;
  out.step = run(1.0, 0.0);
  if (load) out.load = run(0.0, load_step_size(model, h));
  return out;
}

bool loop_stable(const adrc_sim::StateSpace& controller, const ProcessModel& model) {
  return adrc_sim::closed_loop_stable(controller, continuous_plant(model), model.delay_s);
}

LoopFigures loop_figures(const adrc_sim::StateSpace& controller, const ProcessModel& model, double wc_rad_s,
                         double duration_s, double tset_s, bool quick) {
  const double h = controller.sample_period_s;
  LoopFigures f;
  const adrc_sim::LoopMargins lm =
      adrc_sim::loop_margins(controller, continuous_plant(model), model.delay_s, wc_rad_s, false, !quick);
  f.ms = lm.ms;
  f.gain_margin = lm.gain_margin;
  f.phase_margin_deg = lm.phase_margin_deg;
  const LoopRun run = run_loop(controller, model, duration_s, true);
  const std::size_t n = tick_count(duration_s, h);
  const bool bounded = run.step.y.size() == n && run.load.y.size() == n;
  const StepMetrics sm = step_metrics(run.step, h);
  f.overshoot_pct = sm.overshoot_pct;
  f.settling_time_s = bounded ? sm.settling_time_s : kNaN;
  for (double u : run.step.u) f.u_peak = std::max(f.u_peak, std::fabs(u));
  f.u_steady = model.self_regulating() ? 1.0 / std::fabs(model.gain) : 0.0;
  f.u_peak_ratio = f.u_peak / (model.self_regulating() ? f.u_steady : 1.0 / std::fabs(model.gain * tset_s));
  f.load_iae = bounded ? iae_from(run.load, h) : std::numeric_limits<double>::infinity();
  if (quick) {
    // Settled in the 2 % band and the load response back near zero: a stable loop.
    const double tail = run.load.y.empty() ? kNaN : std::fabs(run.load.y.back());
    f.stable = bounded && std::isfinite(f.settling_time_s) && tail < 0.05;
  } else {
    f.stable = lm.stable;
  }
  return f;
}

LoopScan::LoopScan(const ProcessModel& model, double h, double w_low) : h_(h) {
  constexpr double kPi = 3.14159265358979323846;
  const double w_nyquist = kPi / h;
  const adrc_sim::DelayedPlant p = adrc_sim::discretize_with_delay(continuous_plant(model), h, model.delay_s);
  const int log_points = 700;
  for (int i = 0; i < log_points; ++i) w_.push_back(w_low * std::pow(w_nyquist / w_low, i / (log_points - 1.0)));
  const int linear = 8 * (p.whole_samples + 2) + 100;
  for (int i = 1; i < linear; ++i) {
    const double w = w_nyquist * i / linear;
    if (w > w_low) w_.push_back(w);
  }
  std::sort(w_.begin(), w_.end());
  for (double w : w_) plant_.push_back(adrc_sim::response(p, w));
}

namespace {

/// The loop's frequency response -C(z) P at each point; MaxStates bounds the
/// controller's states (Eigen::Dynamic: any, on the heap; a delay-aware
/// controller carries its command history as states).
template <int MaxStates>
void loop_response_at(const adrc_sim::StateSpace& ctrl, double h, const std::vector<double>& w,
                      const std::vector<adrc_sim::Complex>& plant, std::vector<adrc_sim::Complex>& loop) {
  using Cmat = Eigen::Matrix<adrc_sim::Complex, Eigen::Dynamic, Eigen::Dynamic, 0, MaxStates, MaxStates>;
  using Cvec = Eigen::Matrix<adrc_sim::Complex, Eigen::Dynamic, 1, 0, MaxStates, 1>;
  const Eigen::Index n = ctrl.states();
  const Cmat a = ctrl.a.cast<adrc_sim::Complex>();
  const Cvec b = ctrl.b.col(1).cast<adrc_sim::Complex>();
  const Eigen::Matrix<adrc_sim::Complex, 1, Eigen::Dynamic, Eigen::RowMajor, 1, MaxStates> c =
      ctrl.c.cast<adrc_sim::Complex>();
  const double dy = ctrl.d(0, 1);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const adrc_sim::Complex z = std::polar(1.0, w[i] * h);
    Cmat m = -a;
    for (Eigen::Index k = 0; k < n; ++k) m(k, k) += z;
    const Cvec x = m.partialPivLu().solve(b);
    const adrc_sim::Complex cy = (c * x)(0) + dy;
    loop[i] = -cy * plant[i];
  }
}

}  // namespace

LoopScan::Margins LoopScan::margins(const adrc_sim::StateSpace& ctrl) const {
  constexpr int kFixedStates = 6;  // the plain controllers: on the stack
  std::vector<adrc_sim::Complex> loop(w_.size());
  if (ctrl.states() <= kFixedStates) {
    loop_response_at<kFixedStates>(ctrl, h_, w_, plant_, loop);
  } else {
    loop_response_at<Eigen::Dynamic>(ctrl, h_, w_, plant_, loop);
  }
  Margins out;
  out.gain_margin = std::numeric_limits<double>::infinity();
  out.phase_margin_deg = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    out.ms = std::max(out.ms, 1.0 / std::abs(1.0 + loop[i]));
    if (i == 0) continue;
    const adrc_sim::Complex l0 = loop[i - 1], l1 = loop[i];
    if ((l0.imag() > 0.0) != (l1.imag() > 0.0)) {
      const double f = l0.imag() / (l0.imag() - l1.imag());
      const double re = l0.real() + f * (l1.real() - l0.real());
      if (re < 0.0) {
        const double k = -1.0 / re;
        if (k > 1.0) out.gain_margin = std::min(out.gain_margin, k);
        if (k < 1.0) out.gain_margin_low = std::max(out.gain_margin_low, k);
      }
    }
    const double m0 = std::abs(l0), m1 = std::abs(l1);
    if ((m0 > 1.0) != (m1 > 1.0)) {
      const double f = (m0 - 1.0) / (m0 - m1);
      const adrc_sim::Complex l = l0 + f * (l1 - l0);
      const double pm = std::arg(-l) * 180.0 / 3.14159265358979323846;
      out.phase_margin_deg = std::min(out.phase_margin_deg, pm);
    }
  }
  if (loop.back().real() < 0.0) {
    const double k = -1.0 / loop.back().real();
    if (k > 1.0) out.gain_margin = std::min(out.gain_margin, k);
  }
  return out;
}

SimcDesign simc_design(const ProcessModel& m, double tau_c_s) {
  SimcDesign d;
  d.tau_c_s = tau_c_s;
  const double k = m.gain;
  if (m.kind == ModelKind::kIpdt) {
    d.kc = 1.0 / (k * (tau_c_s + m.delay_s));
    d.ti_s = 4.0 * (tau_c_s + m.delay_s);
    return d;
  }
  double t1 = m.t1_s, theta = m.delay_s;
  if (m.kind == ModelKind::kSopdt) {
    if (m.t2_s > 0.5 * m.delay_s) {
      d.td_s = m.t2_s;  // series PID: the second lag cancelled by the derivative
    } else {
      t1 += 0.5 * m.t2_s;  // the half rule
      theta += 0.5 * m.t2_s;
    }
  }
  d.kc = t1 / (k * (tau_c_s + theta));
  d.ti_s = std::min(t1, 4.0 * (tau_c_s + theta));
  return d;
}

adrc_sim::StateSpace simc_discrete(const SimcDesign& d, double sample_period_s) {
  adrc_sim::StateSpace c;
  if (!d.pid()) {
    // x' = e, u = Kc e + Kc / Ti x.
    c.a = Eigen::MatrixXd::Zero(1, 1);
    c.b = row({1.0, -1.0});
    c.c = row({d.kc / d.ti_s});
    c.d = row({d.kc, -d.kc});
  } else {
    // Kc (1 + 1/(Ti s)) (Td s + 1) / (a s + 1), a = Td / 10:
    // = Kc [1 + 1/(Ti s)] [Td/a + (1 - Td/a) / (a s + 1)]; states x1' = e (integral),
    // x2' = (e - x2) / a (the lag), x3' = (x1 - x3) / a (the lag of the integral).
    const double a = d.td_s / 10.0, r = d.td_s / a;
    c.a = Eigen::MatrixXd::Zero(3, 3);
    c.a(1, 1) = -1.0 / a;
    c.a(2, 0) = 1.0 / a;
    c.a(2, 2) = -1.0 / a;
    c.b = Eigen::MatrixXd::Zero(3, 2);
    c.b(0, 0) = 1.0;
    c.b(0, 1) = -1.0;
    c.b(1, 0) = 1.0 / a;
    c.b(1, 1) = -1.0 / a;
    // u = Kc [r e + (1 - r) x2 + (r x1 + (1 - r) x3) / Ti]
    c.c = Eigen::MatrixXd::Zero(1, 3);
    c.c(0, 0) = d.kc * r / d.ti_s;
    c.c(0, 1) = d.kc * (1.0 - r);
    c.c(0, 2) = d.kc * (1.0 - r) / d.ti_s;
    c.d = row({d.kc * r, -d.kc * r});
    if (d.derivative_on_measurement) {
      // v = r - D(s) y = r - [r y + (1 - r) x2] with x2' = (y - x2) / a (the lag of y);
      // x1' = v (integral), u = Kc (v + x1 / Ti).
      c.a = Eigen::MatrixXd::Zero(2, 2);
      c.a(0, 1) = -(1.0 - r);
      c.a(1, 1) = -1.0 / a;
      c.b = Eigen::MatrixXd::Zero(2, 2);
      c.b(0, 0) = 1.0;
      c.b(0, 1) = -r;
      c.b(1, 1) = 1.0 / a;
      c.c = row({d.kc / d.ti_s, -d.kc * (1.0 - r)});
      c.d = row({d.kc, -d.kc * r});
    }
  }
  return adrc_sim::zoh(c, sample_period_s);
}

SimcDesign simc_at_ms(const ProcessModel& m, double h, double ms_target) {
  const double base = std::max({m.delay_s, h, 1e-3 * (m.lag_s() > 0.0 ? m.lag_s() : 1.0)});
  auto ms_of = [&](double tau_c) {
    const SimcDesign d = simc_design(m, tau_c);
    const double wc = 1.0 / (tau_c + m.delay_s);
    const adrc_sim::LoopMargins lm =
        adrc_sim::loop_margins(simc_discrete(d, h), continuous_plant(m), m.delay_s, std::min(wc, 0.3 / h), false, false);
    return lm.ms;
  };
  // Ms falls as tau_c grows: bisection in log tau_c over [0.02, 50] L.
  double lo = std::log(0.02 * base), hi = std::log(50.0 * base);
  if (ms_of(std::exp(lo)) <= ms_target) return simc_design(m, std::exp(lo));
  if (ms_of(std::exp(hi)) > ms_target) return simc_design(m, std::exp(hi));
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (ms_of(std::exp(mid)) > ms_target) lo = mid; else hi = mid;
  }
  return simc_design(m, std::exp(hi));
}

}  // namespace adrc::tools
