// `adrc identify`: a first- or second-order model with dead time from a step
// or bump test, and a suggested design.
#include "adrc_tools/identify.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "adrc_tools/usage_error.hpp"

namespace adrc::tools {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kMinRows = 20;
constexpr std::size_t kMinAfterChange = 10;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\r')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  return out;
}

/// Unit-gain response g(k) of 1 / (T s + 1)^n to w(k) held over each tick
/// and delayed by L = m h + theta h: over [kh, kh + theta h) the input is
/// w(k - m - 1), then w(k - m). Zero initial state.
std::vector<double> model_response(const std::vector<double>& w, double h, int order, double tc, double delay) {
  const double samples = delay / h;
  const auto m = static_cast<std::size_t>(std::floor(samples + 1e-12));
  const double theta = std::max(0.0, samples - static_cast<double>(m));
  std::vector<double> g(w.size(), 0.0);
  double x1 = 0.0, x2 = 0.0;
  auto advance = [&](double v, double tau) {
    if (tau <= 0.0) return;
    const double a = std::exp(-tau / tc);
    const double e1 = x1 - v, e2 = x2 - v;
    x1 = v + e1 * a;
    x2 = v + e2 * a + e1 * (tau / tc) * a;
  };
  for (std::size_t k = 0; k < w.size(); ++k) {
    g[k] = order == 1 ? x1 : x2;
    const double early = k >= m + 1 ? w[k - m - 1] : 0.0;
    const double late = k >= m ? w[k - m] : 0.0;
    advance(early, theta * h);
    advance(late, (1.0 - theta) * h);
  }
  return g;
}

struct Fit {
  double sse = std::numeric_limits<double>::infinity();
  double gain = 0.0, y0 = 0.0, tc = 1.0, delay = 0.0;
};

/// K and y0 by linear least squares for a given T and L.
Fit fit_at(const StepTest& d, const std::vector<double>& w, double h, int order, double tc, double delay) {
  const std::vector<double> g = model_response(w, h, order, tc, delay);
  const double n = static_cast<double>(g.size());
  double sg = 0, sy = 0, sgg = 0, sgy = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    sg += g[k];
    sy += d.y[k];
    sgg += g[k] * g[k];
    sgy += g[k] * d.y[k];
  }
  Fit f;
  f.tc = tc;
  f.delay = delay;
  const double det = n * sgg - sg * sg;
  if (!(std::fabs(det) > 0.0)) return f;
  f.gain = (n * sgy - sg * sy) / det;
  f.y0 = (sy - f.gain * sg) / n;
  double sse = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double e = d.y[k] - f.y0 - f.gain * g[k];
    sse += e * e;
  }
  f.sse = sse;
  return f;
}

/// To 4 significant digits: the b0 to type (the fit is not better than that).
double four_digits(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return std::strtod(buf, nullptr);
}

/// Up to 3 significant digits, rounded up: a number to type.
double rounded_up(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", t);
  const double r = std::strtod(buf, nullptr);
  if (r >= t) return r;
  const double scale = std::pow(10.0, std::floor(std::log10(t)) - 2.0);
  std::snprintf(buf, sizeof buf, "%.3g", r + scale);
  return std::strtod(buf, nullptr);
}

/// The fastest settling time (bisection in log Tset) for which the loop on
/// the identified model keeps GM >= 2, PM >= 45 deg, Ms <= 1.7 and stays
/// stable with twice the dead time plus two samples.
CheckRequest suggest(const Identified& m, double g) {
  CheckRequest r;
  r.plant = {m.order, m.gain, m.time_constant_s, 1.0};
  r.delay_s = m.delay_s;
  r.controller = ControllerKind::kAdrc;
  const double span = m.order * m.time_constant_s + m.delay_s;
  auto request_for = [&](double tset) {
    CheckRequest q = r;
    q.design = {m.order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{four_digits(m.b0)}};
    q.sample_period_s = std::min(m.sample_period_s, tset / 100.0);
    return q;
  };
  auto good = [&](double tset) {
    const CheckRequest q = request_for(tset);
    const auto ctrl = discrete_controller(q.controller, q.design, q.sample_period_s);
    const auto plant = make_plant(q.plant);
    const double wc = adrc_gains(q.design).wc_rad_s;
    const adrc_sim::LoopMargins lm = adrc_sim::loop_margins(ctrl, plant, q.delay_s, wc, false);
    if (!lm.stable || lm.gain_margin < 2.0 || lm.gain_margin_low > 0.5 || lm.phase_margin_deg < 45.0 || lm.ms > 1.7) {
      return false;
    }
    return adrc_sim::closed_loop_stable(ctrl, plant, 2.0 * q.delay_s + 2.0 * q.sample_period_s);
  };
  // No faster than a fifth of the open-loop settling time (about 4 T for
  // order 1, 5.8 T for order 2, plus the dead time): the command's first
  // peak stays within about five times its final value.
  const double open_loop = (m.order == 1 ? 4.0 : 5.83) * m.time_constant_s + m.delay_s;
  double lo = std::log(open_loop / 5.0), hi = std::log(50.0 * span);
  if (good(std::exp(lo))) return request_for(rounded_up(std::exp(lo)));
  if (!good(std::exp(hi))) return request_for(rounded_up(std::exp(hi)));
  for (int i = 0; i < 10; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (good(std::exp(mid))) hi = mid; else lo = mid;
  }
  return request_for(rounded_up(std::exp(hi)));
}

}  // namespace

StepTest read_step_test(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("--csv", "cannot read '" + path + "'; allowed: a readable CSV file with the header t,u,y");
  std::string line;
  if (!std::getline(in, line)) throw UsageError("--csv", "'" + path + "' is empty; allowed: a header t,u,y and rows");
  const std::vector<std::string> header = split(line);
  int it = -1, iu = -1, iy = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "t") it = static_cast<int>(i);
    if (header[i] == "u") iu = static_cast<int>(i);
    if (header[i] == "y") iy = static_cast<int>(i);
  }
  if (it < 0 || iu < 0 || iy < 0) {
    throw UsageError("--csv", "the header '" + line + "' lacks a column t, u or y; allowed: a header naming t, u and y");
  }
  StepTest d;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split(line);
    double v[3] = {0, 0, 0};
    const int cols[3] = {it, iu, iy};
    const char* names[3] = {"t", "u", "y"};
    for (int c = 0; c < 3; ++c) {
      const auto col = static_cast<std::size_t>(cols[c]);
      char* end = nullptr;
      const std::string& cell = col < cells.size() ? cells[col] : std::string();
      v[c] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v[c])) {
        throw UsageError("--csv", "line " + std::to_string(number) + ": " + names[c] + " = '" + cell +
                                      "' is not a finite number; allowed: finite numbers only (no NaN)");
      }
    }
    d.t.push_back(v[0]);
    d.u.push_back(v[1]);
    d.y.push_back(v[2]);
  }
  if (d.t.size() < kMinRows) {
    throw UsageError("--csv", "too short: " + std::to_string(d.t.size()) + " rows; allowed: at least " +
                                  std::to_string(kMinRows) + " samples");
  }
  const double h = (d.t.back() - d.t.front()) / static_cast<double>(d.t.size() - 1);
  for (std::size_t k = 1; k < d.t.size(); ++k) {
    const double dt = d.t[k] - d.t[k - 1];
    if (!(dt > 0.0) || std::fabs(dt - h) > 0.01 * h) {
      throw UsageError("--csv", "the times are not evenly spaced and increasing (line " + std::to_string(k + 2) +
                                    "); allowed: one sample period throughout, within 1 %");
    }
  }
  return d;
}

Identified identify(const StepTest& d, int order) {
  if (order != 1 && order != 2) throw UsageError("--order", "allowed: 1 or 2");
  const std::size_t n = d.t.size();
  const double h = (d.t.back() - d.t.front()) / static_cast<double>(n - 1);
  Identified m;
  m.order = order;
  m.sample_period_s = h;
  m.u0 = d.u.front();
  double du = 0.0;
  for (double u : d.u) du = std::max(du, std::fabs(u - m.u0));
  if (!(du > 1e-12 * std::max(1.0, std::fabs(m.u0)))) {
    throw UsageError("--csv", "u never changes: no step or bump to identify from; allowed: a test in which u steps");
  }
  std::size_t change = 0;
  while (change < n && !(std::fabs(d.u[change] - m.u0) > 0.5 * du)) ++change;
  if (n - change < kMinAfterChange) {
    throw UsageError("--csv", "too short after the step: " + std::to_string(n - change) + " samples; allowed: at least " +
                                  std::to_string(kMinAfterChange) + " samples after u changes");
  }
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n; ++k) w[k] = d.u[k] - m.u0;
  const double after = d.t.back() - d.t[change];
  // Grid over T (log) and L, then a pattern search from the best point.
  Fit best;
  for (int i = 0; i < 32; ++i) {
    const double tc = 0.25 * h * std::pow(8.0 * after / (0.25 * h), i / 31.0);
    for (int j = 0; j < 32; ++j) {
      const double delay = 0.5 * after * j / 31.0;
      const Fit f = fit_at(d, w, h, order, tc, delay);
      if (f.sse < best.sse) best = f;
    }
  }
  double step_log_t = std::log(8.0 * after / (0.25 * h)) / 31.0, step_delay = 0.5 * after / 31.0;
  while (step_log_t > 1e-5 || step_delay > 1e-4 * h) {
    bool improved = false;
    for (const auto& [dl, dd] : {std::pair<double, double>{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const double tc = best.tc * std::exp(dl * step_log_t);
      const double delay = std::max(0.0, best.delay + dd * step_delay);
      const Fit f = fit_at(d, w, h, order, tc, delay);
      if (f.sse < best.sse) {
        best = f;
        improved = true;
      }
    }
    if (!improved) {
      step_log_t *= 0.5;
      step_delay *= 0.5;
    }
  }
  if (!(best.gain != 0.0) || !std::isfinite(best.gain)) {
    throw UsageError("--csv", "y does not respond to u; allowed: a test in which y follows the step");
  }
  m.gain = best.gain;
  m.time_constant_s = best.tc;
  m.delay_s = best.delay;
  m.y0 = best.y0;
  m.b0 = m.gain / std::pow(m.time_constant_s, order);
  m.fit_rms = std::sqrt(best.sse / static_cast<double>(n));
  // The suggestion: the fastest of g = 3, 5, 10 (the smaller g on a tie).
  CheckRequest chosen;
  double fastest = std::numeric_limits<double>::infinity();
  for (double g : {3.0, 5.0, 10.0}) {
    const CheckRequest q = suggest(m, g);
    if (q.design.settling_time_s < 0.98 * fastest) {
      fastest = q.design.settling_time_s;
      chosen = q;
    }
  }
  m.suggested = chosen;
  m.check = check_loop(chosen);
  return m;
}

Identified identify_csv(const std::string& path, int order) { return identify(read_step_test(path), order); }

Json identify_json(const Identified& m) {
  Json j;
  j["order"] = m.order;
  j["model"] = m.order == 1 ? "K / (T s + 1) e^(-s L)" : "K / (T s + 1)^2 e^(-s L)";
  j["K"] = m.gain;
  j["T"] = m.time_constant_s;
  j["delay_s"] = m.delay_s;
  j["b0"] = m.b0;
  j["y0"] = m.y0;
  j["u0"] = m.u0;
  j["fit_rms"] = m.fit_rms;
  j["h"] = m.sample_period_s;
  j["suggested"] = {{"tsettle", m.suggested.design.settling_time_s},
                    {"g", m.suggested.design.observer_factor},
                    {"b0", m.suggested.design.b0},
                    {"h", m.suggested.sample_period_s}};
  j["check"] = check_json(m.suggested, m.check);
  return j;
}

std::string identify_text(const Identified& m) {
  std::ostringstream o;
  o << "model: K / (T s + 1)" << (m.order == 2 ? "^2" : "") << " e^(-s L), fitted to " << "the test (h = "
    << format_number(m.sample_period_s) << " s)\n";
  o << "  K  = " << format_number(m.gain) << "\n";
  o << "  T  = " << format_number(m.time_constant_s) << " s\n";
  o << "  L  = " << format_number(m.delay_s) << " s (dead time)\n";
  o << "  b0 = K / T" << (m.order == 2 ? "^2" : "") << " = " << format_number(m.b0) << "\n";
  o << "  fit: rms(y - model) = " << format_number(m.fit_rms) << "\n";
  o << "suggested design: --order " << m.order << " --tsettle " << format_number(m.suggested.design.settling_time_s)
    << " --g " << format_number(m.suggested.design.observer_factor) << " --b0 "
    << format_number(m.suggested.design.b0) << " --h "
    << format_number(m.suggested.sample_period_s) << "\n";
  o << "its margins on the identified model (adrc check):\n" << check_text(m.suggested, m.check);
  return o.str();
}

}  // namespace adrc::tools
