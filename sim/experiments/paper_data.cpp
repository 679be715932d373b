// paper_data: the data of every figure of the paper (docs/theory.md section 7,
// docs/paper-reproduction.md), written as CSV into a directory for
// sim/experiments/plot_paper.py, plus metrics.csv and summary.txt (overshoot,
// 2 % settling time, integrated absolute error per controller and arithmetic).
//
//   paper_data <data-dir>
//
// Curves from the runtime controllers (adrc::Adrc<float, N>, adrc::Pidf<float, N>
// and their Q15 versions, through adrc::tools::run_closed_loop at h = 1 ms; the
// comparison controllers ZOH-discretised in double) and from the continuous
// reference models of adrc_sim (ADRC from its observer, the PIDF equivalent,
// the suggested PI/PID). Bode plots: the continuous models, and the float
// runtime controllers measured by their response to a differenced impulse.
#include <cmath>
#include <cstddef>
#include <complex>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc_sim/closed_loop.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "adrc_sim/state_space.hpp"
#include "adrc_tools/closed_loop_run.hpp"
#include "adrc_tools/usage_error.hpp"

namespace {

using adrc::tools::Arithmetic;
using adrc::tools::ControllerKind;
using adrc_sim::Complex;
using adrc_sim::StateSpace;
using adrc_sim::Trajectory;

constexpr double kSamplePeriod_s = 1e-3;
constexpr double kPi = 3.14159265358979323846;

/// One order of the paper: design, nominal plant, time grid, swept values.
struct Paper {
  int order;
  adrc::AdrcDesign design;
  double duration_s;
  std::vector<double> values;
  std::size_t stride;  ///< ticks between the rows written for plotting
  double w_min_rad_s, w_max_rad_s;
};

const Paper kPapers[] = {
    {1, {1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 2.0,
     {0.1, 0.2, 0.5, 1, 2, 5, 10}, 2, 1e-2, 1e4},
    {2, {2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 15.0,
     {0.1, 0.2, 0.5, 1, 2, 5}, 15, 1e-3, 1e3},
};

/// A sweep: the text's plants (K/(T s + 1), K/(T^2 s^2 + 2 T s + 1)) or the
/// paper's scripts' K/(s + T), with K or T swept and the other one at 1.
struct Sweep {
  const Paper* paper;
  char parameter;  ///< 'K' or 'T'
  bool scripts_plant;
  [[nodiscard]] std::string name() const {
    return "o" + std::to_string(paper->order) + "_" + parameter + (scripts_plant ? "_scripts" : "");
  }
  [[nodiscard]] StateSpace plant(double value) const {
    const double k = parameter == 'K' ? value : 1.0;
    const double t = parameter == 'T' ? value : 1.0;
    if (scripts_plant) return adrc_sim::transfer_function({k}, {1.0, t});
    return paper->order == 1 ? adrc_sim::first_order_plant(k, t) : adrc_sim::second_order_plant(k, t, 1.0);
  }
  [[nodiscard]] std::string plant_text() const {
    if (scripts_plant) return parameter == 'K' ? "K/(s + 1)" : "1/(s + T)";
    if (paper->order == 1) return parameter == 'K' ? "K/(s + 1)" : "1/(T s + 1)";
    return parameter == 'K' ? "K/(s^2 + 2 s + 1)" : "1/(T^2 s^2 + 2 T s + 1)";
  }
};

const char* kControllers[] = {"adrc", "pidf", "suggested"};

ControllerKind kind_of(const std::string& c) {
  return c == "adrc" ? ControllerKind::kAdrc : c == "pidf" ? ControllerKind::kPidf : ControllerKind::kSuggested;
}

StateSpace continuous_controller(const std::string& c, const adrc::AdrcDesign& d) {
  if (c == "adrc") return adrc_sim::adrc_continuous(d);
  if (c == "pidf") return adrc_sim::pidf_equivalent(d);
  return d.order == 1 ? adrc_sim::suggested_pi() : adrc_sim::suggested_pid();
}

/// The continuous closed-loop eigenvalue with the largest real part.
Complex rightmost_eigenvalue(const StateSpace& controller, const StateSpace& plant) {
  const StateSpace cl = adrc_sim::close_loop(controller, plant);
  const Eigen::VectorXcd ev = adrc_sim::eigenvalues(cl.a);
  Complex m(-std::numeric_limits<double>::infinity(), 0.0);
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    const Complex e = ev(i);
    if (e.real() > m.real() || (e.real() == m.real() && e.imag() > m.imag())) m = e;
  }
  return m;
}

class CsvFile {
 public:
  CsvFile(const std::string& path, const char* header) : path_(path), f_(std::fopen(path.c_str(), "w")) {
    if (f_ == nullptr) throw std::runtime_error("cannot write " + path);
    std::fprintf(f_, "%s\n", header);
  }
  ~CsvFile() { std::fclose(f_); }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  [[nodiscard]] std::FILE* get() const { return f_; }

 private:
  std::string path_;
  std::FILE* f_;
};

struct MetricsRow {
  std::string experiment, controller, source;
  double value;
  double max_real;
  bool available;
  adrc::tools::StepMetrics m;
};

void write_steps(std::FILE* f, const std::string& controller, const std::string& source, double value,
                 const Trajectory& t, std::size_t stride) {
  for (std::size_t k = 0; k < t.t.size(); k += stride) {
    std::fprintf(f, "%s,%s,%g,%.9g,%.9g,%.9g\n", controller.c_str(), source.c_str(), value, t.t[k], t.y[k], t.u[k]);
  }
}

/// One sweep: runtime float, Q15 (stable loops only), the suggested controller
/// in double, the continuous references; rows for plotting and metrics.
void run_sweep(const Sweep& s, const std::string& dir, std::vector<MetricsRow>& metrics) {
  const Paper& p = *s.paper;
  CsvFile f(dir + "/step_" + s.name() + ".csv", "controller,source,value,t,y,u");
  CsvFile st(dir + "/stability_" + s.name() + ".csv", "controller,value,max_real_part,imag_part");
  // The continuous references at 300 times, a third of them in the first
  // 5 % of the run where the command moves fastest.
  std::vector<double> times;
  for (int i = 0; i < 100; ++i) times.push_back(0.05 * p.duration_s * i / 100.0);
  for (int i = 0; i <= 200; ++i) times.push_back(p.duration_s * (0.05 + 0.95 * i / 200.0));
  for (double v : p.values) {
    const StateSpace plant = s.plant(v);
    for (const std::string c : kControllers) {
      const StateSpace cc = continuous_controller(c, p.design);
      const Complex rightmost = rightmost_eigenvalue(cc, plant);
      const double max_real = rightmost.real();
      const bool stable = max_real < 0.0;
      std::fprintf(st.get(), "%s,%g,%.6g,%.6g\n", c.c_str(), v, max_real, std::fabs(rightmost.imag()));
      // The continuous reference, sampled at the plotted times.
      const Trajectory ref = adrc_sim::simulate_continuous_step(adrc_sim::close_loop(cc, plant), times, 1.0);
      write_steps(f.get(), c, "continuous", v, ref, 1);
      const std::vector<Arithmetic> ariths =
          c == "suggested" ? std::vector<Arithmetic>{Arithmetic::kDouble}
                           : std::vector<Arithmetic>{Arithmetic::kFloat, Arithmetic::kQ15};
      for (Arithmetic a : ariths) {
        const std::string source = a == Arithmetic::kDouble ? "double" : a == Arithmetic::kFloat ? "float" : "q15";
        MetricsRow row{s.name(), c, source, v, max_real, false, {}};
        if (a != Arithmetic::kQ15 || stable) {
          adrc::tools::RunSpec spec;
          spec.design = p.design;
          spec.sample_period_s = kSamplePeriod_s;
          spec.plant = plant;
          spec.r = 1.0;
          spec.duration_s = p.duration_s;
          spec.controller = kind_of(c);
          spec.arithmetic = a;
          try {
            const Trajectory t = adrc::tools::run_closed_loop(spec).trajectory;
            write_steps(f.get(), c, source, v, t, p.stride);
            row.available = true;
            row.m = adrc::tools::step_metrics(t, kSamplePeriod_s);
          } catch (const adrc::tools::UsageError& e) {
            std::fprintf(stderr, "paper_data: %s %s %s %g: %s\n", s.name().c_str(), c.c_str(), source.c_str(), v,
                         e.what());
          }
        }
        metrics.push_back(row);
      }
    }
  }
}

/// C(e^{jwh}) of a runtime controller channel, from its response g(k) to the
/// differenced impulse d = [1, -1, 0, ...] on that channel (the other at 0):
/// G(z) = (1 - z^-1) C(z) has no pole at z = 1, so C = G / (1 - e^{-jwh}).
template <typename Ctrl, typename T>
std::vector<Complex> measured_response(Ctrl ctrl, T amplitude, bool reference_channel, const std::vector<double>& w,
                                       std::size_t ticks) {
  std::vector<double> g(ticks);
  for (std::size_t k = 0; k < ticks; ++k) {
    const T d = k == 0 ? amplitude : (k == 1 ? -amplitude : T(0));
    g[k] = static_cast<double>(reference_channel ? ctrl.step(d, T(0)) : ctrl.step(T(0), d)) /
           static_cast<double>(amplitude);
  }
  std::vector<Complex> out;
  for (double wk : w) {
    const double theta = wk * kSamplePeriod_s;
    const Complex rot = std::polar(1.0, -theta);
    Complex z(1.0, 0.0), sum(0.0, 0.0);
    for (std::size_t k = 0; k < ticks; ++k) {
      sum += g[k] * z;
      if ((k & 1023u) == 1023u) z = std::polar(1.0, -theta * static_cast<double>(k + 1));  // no drift
      else z *= rot;
    }
    out.push_back(sum / (1.0 - rot));
  }
  return out;
}

void write_bode_row(std::FILE* f, const char* controller, const char* source, double w, Complex cr, Complex cy) {
  // The feedback path is written as C = -Cy (the paper's sign).
  const Complex c = -cy;
  std::fprintf(f, "%s,%s,%.9g,%.9g,%.9g,%.9g,%.9g\n", controller, source, w, std::abs(cr),
               std::arg(cr) * 180.0 / kPi, std::abs(c), std::arg(c) * 180.0 / kPi);
}

/// The runtime ADRC and PIDF in arithmetic T, measured at the frequencies w:
/// {ADRC Cr, ADRC Cy, PIDF Cr, PIDF Cy}.
template <int N, typename T>
std::vector<std::vector<Complex>> measure_runtime(const Paper& p, const std::vector<double>& w, std::size_t ticks,
                                                  double amplitude = 1.0) {
  adrc::Adrc<T, N> a;
  adrc::Pidf<T, N> pf;
  if (a.configure(p.design, adrc::Seconds{kSamplePeriod_s}) != adrc::Status::kOk ||
      pf.configure(p.design, adrc::Seconds{kSamplePeriod_s}) != adrc::Status::kOk) {
    throw std::runtime_error("paper design rejected");
  }
  const T amp = static_cast<T>(amplitude);
  return {measured_response(a, amp, true, w, ticks), measured_response(a, amp, false, w, ticks),
          measured_response(pf, amp, true, w, ticks), measured_response(pf, amp, false, w, ticks)};
}

/// Largest |x / ref - 1| over the entries i with w[i] in [lo, hi).
double max_relative(const std::vector<Complex>& x, const std::vector<Complex>& ref, const std::vector<double>& w,
                    double lo, double hi) {
  double m = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] >= lo && w[i] < hi) m = std::fmax(m, std::abs(x[i] / ref[i] - 1.0));
  }
  return m;
}

/// Bode data; returns the lines of summary.txt that compare the float
/// runtime with the double runtime (same template, same measurement).
template <int N>
std::vector<std::string> run_bode(const Paper& p, const std::string& dir) {
  CsvFile f(dir + "/bode_o" + std::to_string(N) + ".csv", "controller,source,w,cr_mag,cr_phase_deg,c_mag,c_phase_deg");
  const std::vector<double> w = adrc_sim::logspace(p.w_min_rad_s, p.w_max_rad_s, 400);
  for (const std::string c : kControllers) {
    const StateSpace cc = continuous_controller(c, p.design);
    for (double wk : w) {
      const adrc_sim::ControllerResponse r = adrc_sim::controller_response(cc, wk);
      write_bode_row(f.get(), c.c_str(), "continuous", wk, r.cr, r.cy);
    }
  }
  // Discrete: up to the Nyquist frequency pi / h. 5 s of response: the
  // slowest controller pole besides z = 1 (-19 rad/s for order 2) has
  // decayed to 1e-40 by then.
  const double w_nyquist = kPi / kSamplePeriod_s;
  const std::vector<double> wd = adrc_sim::logspace(p.w_min_rad_s, 0.999 * w_nyquist, 160);
  const std::size_t ticks = static_cast<std::size_t>(std::lround(5.0 / kSamplePeriod_s));
  const auto dbl = measure_runtime<N, double>(p, wd, ticks);
  const auto flt = measure_runtime<N, float>(p, wd, ticks);
  const StateSpace sd = adrc::tools::suggested_discrete(N, kSamplePeriod_s);
  for (std::size_t i = 0; i < wd.size(); ++i) {
    write_bode_row(f.get(), "adrc", "double", wd[i], dbl[0][i], dbl[1][i]);
    write_bode_row(f.get(), "pidf", "double", wd[i], dbl[2][i], dbl[3][i]);
    write_bode_row(f.get(), "adrc", "float", wd[i], flt[0][i], flt[1][i]);
    write_bode_row(f.get(), "pidf", "float", wd[i], flt[2][i], flt[3][i]);
    const adrc_sim::ControllerResponse r = adrc_sim::controller_response(sd, wd[i]);
    write_bode_row(f.get(), "suggested", "double", wd[i], r.cr, r.cy);
  }
  // The float measurement against the double one, below and above wc / 10,
  // and with impulses of 1e-3 and 1e3 (rounding noise depends on the size).
  const double wc = adrc::adrc_gains(p.design).wc_rad_s;
  const auto small = measure_runtime<N, float>(p, wd, ticks, 1e-3);
  const auto large = measure_runtime<N, float>(p, wd, ticks, 1e3);
  const char* names[] = {"ADRC Cr", "ADRC Cy", "PIDF Cr", "PIDF Cy"};
  std::vector<std::string> lines;
  {  // The measurement itself, checked on the double runtime ADRC against its discrete model.
    const StateSpace model = adrc_sim::adrc_discrete(p.design, kSamplePeriod_s);
    std::vector<Complex> cr, cy;
    for (double wk : wd) {
      const adrc_sim::ControllerResponse r = adrc_sim::controller_response(model, wk);
      cr.push_back(r.cr);
      cy.push_back(r.cy);
    }
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "  order %d: the measured double runtime ADRC against adrc_sim::adrc_discrete: Cr %.2e, Cy %.2e", N,
                  max_relative(dbl[0], cr, wd, 0.0, 1e300), max_relative(dbl[1], cy, wd, 0.0, 1e300));
    lines.emplace_back(buf);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  order %d %-8s  w < wc/10: %.2e (impulse 1e-3: %.2e, 1e3: %.2e)   w >= wc/10: %.2e",
                  N, names[i], max_relative(flt[i], dbl[i], wd, 0.0, wc / 10), max_relative(small[i], dbl[i], wd, 0.0, wc / 10),
                  max_relative(large[i], dbl[i], wd, 0.0, wc / 10), max_relative(flt[i], dbl[i], wd, wc / 10, 1e300));
    lines.emplace_back(buf);
  }
  return lines;
}

std::string label_of(const std::string& controller, int order);

double max_abs_of(const std::vector<Complex>& v) {
  double m = 0.0;
  for (const Complex& x : v) m = std::fmax(m, std::abs(x));
  return m;
}

/// Gang of seven data; returns summary lines with its peaks per controller.
std::vector<std::string> run_gang(const Paper& p, const std::string& dir) {
  CsvFile f(dir + "/gang_o" + std::to_string(p.order) + ".csv", "controller,w,S,PS,CS,T,SF,CSF,TF");
  const std::vector<double> w = adrc_sim::logspace(p.w_min_rad_s, p.w_max_rad_s, 400);
  const Sweep nominal{&p, 'K', false};
  std::vector<std::string> lines;
  std::vector<Complex> tf_adrc;
  for (const std::string c : kControllers) {
    const adrc_sim::GangOfSeven g = adrc_sim::gang_of_seven(nominal.plant(1.0), continuous_controller(c, p.design), w);
    for (std::size_t i = 0; i < w.size(); ++i) {
      std::fprintf(f.get(), "%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", c.c_str(), w[i], std::abs(g.s[i]),
                   std::abs(g.ps[i]), std::abs(g.cs[i]), std::abs(g.t[i]), std::abs(g.sf[i]), std::abs(g.csf[i]),
                   std::abs(g.tf[i]));
    }
    if (c == "adrc") tf_adrc = g.tf;
    double tf_gap = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) tf_gap = std::fmax(tf_gap, std::fabs(std::abs(g.tf[i]) - std::abs(tf_adrc[i])));
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "  order %d %-10s max|S| %.3f  max|T| %.3f  |S(%g)| %.3g  max|PS| %.3g  max|CS| %.3g  |CS(%g)| %.3g"
                  "  max|CSF| %.3g  max| |TF| - |TF_adrc| | %.3g",
                  p.order, label_of(c, p.order).c_str(), max_abs_of(g.s), max_abs_of(g.t), w.front(),
                  std::abs(g.s.front()), max_abs_of(g.ps), max_abs_of(g.cs), w.back(), std::abs(g.cs.back()),
                  max_abs_of(g.csf), tf_gap);
    lines.emplace_back(buf);
  }
  return lines;
}

/// Nominal plant, full resolution: double, float and Q15 runs of ADRC and the
/// PIDF against the continuous loop, with the Q15 LSBs for the deviations.
/// Returns summary lines with the largest deviations.
std::vector<std::string> run_arithmetic(const Paper& p, const std::string& dir) {
  CsvFile f(dir + "/arith_o" + std::to_string(p.order) + ".csv",
            "controller,t,y_continuous,y_double,y_float,y_q15,u_double,u_float,u_q15,y_lsb,u_lsb");
  const Sweep nominal{&p, 'K', false};
  const StateSpace plant = nominal.plant(1.0);
  std::vector<std::string> lines;
  for (const std::string c : {"adrc", "pidf"}) {
    adrc::tools::RunSpec spec;
    spec.design = p.design;
    spec.sample_period_s = kSamplePeriod_s;
    spec.plant = plant;
    spec.r = 1.0;
    spec.duration_s = p.duration_s;
    spec.controller = kind_of(c);
    Trajectory t[3];
    adrc::Q15Scaling scaling{};
    const Arithmetic ariths[] = {Arithmetic::kDouble, Arithmetic::kFloat, Arithmetic::kQ15};
    for (int i = 0; i < 3; ++i) {
      spec.arithmetic = ariths[i];
      const adrc::tools::RunResult r = adrc::tools::run_closed_loop(spec);
      t[i] = r.trajectory;
      if (r.scaling) scaling = *r.scaling;
    }
    const double y_lsb = scaling.y_full_scale / 32768.0, u_lsb = scaling.u_full_scale / 32768.0;
    const std::size_t stride = p.order == 1 ? 1 : 5;
    std::vector<double> times;
    for (std::size_t k = 0; k < t[0].t.size(); k += stride) times.push_back(t[0].t[k]);
    const Trajectory ref =
        adrc_sim::simulate_continuous_step(adrc_sim::close_loop(continuous_controller(c, p.design), plant), times, 1.0);
    double dy_q15 = 0, dy_float = 0, du_q15 = 0, du_float = 0, dy_discrete = 0;
    for (std::size_t i = 0, k = 0; k < t[0].t.size(); k += stride, ++i) {
      std::fprintf(f.get(), "%s,%.9g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.9g,%.9g\n", c.c_str(), t[0].t[k],
                   ref.y[i], t[0].y[k], t[1].y[k], t[2].y[k], t[0].u[k], t[1].u[k], t[2].u[k], y_lsb, u_lsb);
      dy_discrete = std::fmax(dy_discrete, std::fabs(t[0].y[k] - ref.y[i]));
    }
    for (std::size_t k = 0; k < t[0].t.size(); ++k) {
      dy_q15 = std::fmax(dy_q15, std::fabs(t[2].y[k] - t[0].y[k]));
      dy_float = std::fmax(dy_float, std::fabs(t[1].y[k] - t[0].y[k]));
      du_q15 = std::fmax(du_q15, std::fabs(t[2].u[k] - t[0].u[k]));
      du_float = std::fmax(du_float, std::fabs(t[1].u[k] - t[0].u[k]));
    }
    char buf[260];
    std::snprintf(buf, sizeof buf,
                  "  order %d %-10s Y = %.4g, U = %.4g: max|y_q15 - y_double| %.3f LSB, max|y_float - y_double| %.2e"
                  " (%.3f LSB), max|y_double - y_continuous| %.2e (%.2f LSB); max|u_q15 - u_double| %.1f LSB,"
                  " max|u_float - u_double| %.2f LSB",
                  p.order, label_of(c, p.order).c_str(), scaling.y_full_scale, scaling.u_full_scale, dy_q15 / y_lsb,
                  dy_float, dy_float / y_lsb, dy_discrete, dy_discrete / y_lsb, du_q15 / u_lsb, du_float / u_lsb);
    lines.emplace_back(buf);
  }
  return lines;
}

std::string label_of(const std::string& controller, int order) {
  if (controller == "adrc") return "ADRC";
  if (controller == "pidf") return order == 1 ? "PI equiv." : "PID equiv.";
  return order == 1 ? "sugg. PI" : "sugg. PID";
}

/// summary.txt: one table per sweep, rows = swept value, columns = controller
/// and arithmetic: overshoot %, 2 % settling time s, IAE.
struct ExtraSection {
  std::string title;
  std::vector<std::string> lines;
};

void write_summary(const std::vector<Sweep>& sweeps, const std::vector<MetricsRow>& rows,
                   const std::vector<ExtraSection>& extra, const std::string& dir) {
  CsvFile csv(dir + "/metrics.csv",
              "experiment,value,controller,arithmetic,max_real_part,available,overshoot_pct,settling_time_s,iae");
  for (const auto& r : rows) {
    std::fprintf(csv.get(), "%s,%g,%s,%s,%.6g,%d,%.6g,%.6g,%.6g\n", r.experiment.c_str(), r.value,
                 r.controller.c_str(), r.source.c_str(), r.max_real, r.available ? 1 : 0, r.m.overshoot_pct,
                 r.m.settling_time_s, r.m.iae);
  }
  std::FILE* f = std::fopen((dir + "/summary.txt").c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write summary.txt");
  std::fprintf(f, "Step r = 1 at t = 0, h = %g ms. OS = overshoot %%, Ts = 2 %% settling time (s; '>D' = not within\n"
                  "the run), IAE = sum |r - y| h. 'unstable': continuous closed loop has an eigenvalue with\n"
                  "real part >= 0 (the value in brackets).\n",
               kSamplePeriod_s * 1e3);
  for (const Sweep& s : sweeps) {
    const Paper& p = *s.paper;
    std::fprintf(f, "\n%s: order %d, Tset = %g s, g = %g, b0 = %g; plant %s, %c swept; %g s\n", s.name().c_str(),
                 p.order, p.design.settling_time_s, p.design.observer_factor, p.design.b0, s.plant_text().c_str(),
                 s.parameter, p.duration_s);
    std::vector<std::pair<std::string, std::string>> columns;
    for (const auto& r : rows) {
      if (r.experiment != s.name()) continue;
      const std::pair<std::string, std::string> key{r.controller, r.source};
      bool seen = false;
      for (const auto& c : columns) seen = seen || c == key;
      if (!seen) columns.push_back(key);
    }
    std::fprintf(f, "%6s", "");
    for (const auto& c : columns) {
      const std::string title = label_of(c.first, p.order) + " " + c.second;
      std::fprintf(f, " | %-19s", title.c_str());
    }
    std::fprintf(f, "\n%6c", s.parameter);
    for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(f, " | %5s %6s %6s", "OS%", "Ts", "IAE");
    std::fprintf(f, "\n");
    for (double v : p.values) {
      std::fprintf(f, "%6g", v);
      for (const auto& c : columns) {
        for (const auto& r : rows) {
          if (r.experiment != s.name() || r.value != v || r.controller != c.first || r.source != c.second) continue;
          if (r.max_real >= 0.0) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "unstable (%+.3g)", r.max_real);
            std::fprintf(f, " | %-19s", buf);
          } else if (!r.available) {
            std::fprintf(f, " | %-19s", "n/a");
          } else {
            char ts[16];
            if (std::isnan(r.m.settling_time_s)) std::snprintf(ts, sizeof ts, ">%g", p.duration_s);
            else std::snprintf(ts, sizeof ts, "%.3f", r.m.settling_time_s);
            std::fprintf(f, " | %5.1f %6s %6.4f", r.m.overshoot_pct, ts, r.m.iae);
          }
        }
      }
      std::fprintf(f, "\n");
    }
  }
  for (const ExtraSection& e : extra) {
    std::fprintf(f, "\n%s\n", e.title.c_str());
    for (const auto& line : e.lines) std::fprintf(f, "%s\n", line.c_str());
  }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: paper_data <data-dir>   (writes the CSV data of the paper's figures)\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    std::vector<Sweep> sweeps;
    for (const Paper& p : kPapers) {
      sweeps.push_back({&p, 'K', false});
      sweeps.push_back({&p, 'T', false});
    }
    // The paper's scripts simulated K/(s + T); for order 1 with K swept that
    // is the text's plant, so only the other three differ.
    sweeps.push_back({&kPapers[0], 'T', true});
    sweeps.push_back({&kPapers[1], 'K', true});
    sweeps.push_back({&kPapers[1], 'T', true});
    std::vector<MetricsRow> metrics;
    for (const Sweep& s : sweeps) run_sweep(s, dir, metrics);
    std::vector<ExtraSection> extra(3);
    extra[0].title = "Bode: runtime float against runtime double (both measured by a differenced unit impulse, h = 1 ms),\n"
                     "largest |C_float / C_double - 1|:";
    extra[0].lines = run_bode<1>(kPapers[0], dir);
    for (auto& line : run_bode<2>(kPapers[1], dir)) extra[0].lines.push_back(line);
    extra[1].title = "Gang of seven, continuous models, nominal plant (magnitudes):";
    extra[2].title = "Arithmetic, nominal plant, h = 1 ms (Q15 full scales Y, U: 2x the largest signal of the double run):";
    for (const Paper& p : kPapers) {
      for (auto& line : run_gang(p, dir)) extra[1].lines.push_back(line);
      for (auto& line : run_arithmetic(p, dir)) extra[2].lines.push_back(line);
    }
    write_summary(sweeps, metrics, extra, dir);
    std::printf("paper_data: wrote the data of %zu sweeps, Bode plots, gangs of seven and arithmetic runs to %s\n",
                sweeps.size(), dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paper_data: %s\n", e.what());
    return 1;
  }
  return 0;
}
