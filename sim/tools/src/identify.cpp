// `adrc identify`: FOPDT, SOPDT or IPDT with an optional baseline drift from
// a step or bump test, whether the record can carry it, and a suggested
// design (adrc_tools/identify.hpp).
#include "adrc_tools/identify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include <Eigen/Dense>

#include "adrc_tools/usage_error.hpp"

namespace adrc::tools {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kMinRows = 20;
constexpr std::size_t kMinAfterChange = 10;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// 97.5 % quantile of the normal distribution: 95 % two-sided intervals.
constexpr double kZ95 = 1.96;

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

/// A number to 4 significant digits, for text.
std::string g4(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

/// The data of one fit: deviations w of u from its first value, the times.
struct Problem {
  const StepTest* d = nullptr;
  std::vector<double> w, t;
  double h = 0.0;
};

/// A model of a kind with its nonlinear parameters (T1, T2, L) and the
/// linear ones (y0, drift, K) by least squares.
struct Fit {
  ModelKind kind = ModelKind::kFopdt;
  bool drift = false;
  ProcessModel model;
  double y0 = 0.0, drift_per_s = 0.0;
  double sse = kInf;
  std::vector<double> g;  ///< unit response
};

int linear_count(bool drift) { return drift ? 3 : 2; }
int nonlinear_count(ModelKind k) { return k == ModelKind::kSopdt ? 3 : k == ModelKind::kFopdt ? 2 : 1; }

/// y = y0 + drift t + K g by least squares for the model's T1, T2, L.
Fit fit_linear(const Problem& p, ModelKind kind, bool drift, const ProcessModel& shape) {
  Fit f;
  f.kind = kind;
  f.drift = drift;
  f.model = shape;
  f.model.kind = kind;
  f.g = unit_response(f.model, p.w, p.h);
  const int m = linear_count(drift);
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d aty = Eigen::Vector3d::Zero();
  const std::vector<double>& y = p.d->y;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double col[3] = {1.0, drift ? p.t[k] : f.g[k], f.g[k]};
    for (int i = 0; i < m; ++i) {
      aty(i) += col[i] * y[k];
      for (int j = 0; j < m; ++j) ata(i, j) += col[i] * col[j];
    }
  }
  const Eigen::MatrixXd a = ata.topLeftCorner(m, m);
  const Eigen::VectorXd rhs = aty.head(m);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
  if (ldlt.info() != Eigen::Success || !(std::fabs(ldlt.vectorD().minCoeff()) > 1e-12 * ldlt.vectorD().maxCoeff())) {
    return f;
  }
  const Eigen::VectorXd c = ldlt.solve(rhs);
  f.y0 = c(0);
  f.drift_per_s = drift ? c(1) : 0.0;
  f.model.gain = c(m - 1);
  double sse = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double e = y[k] - f.y0 - f.drift_per_s * p.t[k] - f.model.gain * f.g[k];
    sse += e * e;
  }
  f.sse = std::isfinite(sse) && std::isfinite(f.model.gain) ? sse : kInf;
  return f;
}

/// The nonlinear parameters as a vector: ln T1, ln (T2 / T1) <= 0, L.
std::vector<double> params_of(const ProcessModel& m) {
  if (m.kind == ModelKind::kIpdt) return {m.delay_s};
  if (m.kind == ModelKind::kFopdt) return {std::log(m.t1_s), m.delay_s};
  return {std::log(m.t1_s), std::log(m.t2_s / m.t1_s), m.delay_s};
}

ProcessModel model_of(ModelKind kind, const std::vector<double>& v) {
  ProcessModel m;
  m.kind = kind;
  if (kind == ModelKind::kIpdt) {
    m.delay_s = std::max(0.0, v[0]);
    return m;
  }
  m.t1_s = std::exp(v[0]);
  if (kind == ModelKind::kSopdt) m.t2_s = m.t1_s * std::exp(std::min(0.0, v[1]));
  m.delay_s = std::max(0.0, v.back());
  return m;
}

/// Grid over the nonlinear parameters, then a pattern search from the best point.
Fit fit_kind(const Problem& p, ModelKind kind, bool drift, double after) {
  const double h = p.h;
  const double t_lo = 0.25 * h, t_hi = 8.0 * after;
  const double l_hi = 0.6 * after;
  Fit best;
  const int nt = 28, nl = 28;
  const std::vector<double> ratios = kind == ModelKind::kSopdt ? std::vector<double>{1.0, 0.6, 0.35, 0.2, 0.1, 0.05, 0.02}
                                                                : std::vector<double>{1.0};
  for (int i = 0; i < (kind == ModelKind::kIpdt ? 1 : nt); ++i) {
    const double tc = t_lo * std::pow(t_hi / t_lo, i / (nt - 1.0));
    for (double r : ratios) {
      for (int j = 0; j < nl; ++j) {
        ProcessModel shape;
        shape.t1_s = tc;
        shape.t2_s = tc * r;
        shape.delay_s = l_hi * j / (nl - 1.0);
        const Fit f = fit_linear(p, kind, drift, shape);
        if (f.sse < best.sse) best = f;
      }
    }
  }
  if (!std::isfinite(best.sse)) return best;
  std::vector<double> x = params_of(best.model);
  const std::size_t n = x.size();
  std::vector<double> step(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool is_delay = i + 1 == n;
    step[i] = is_delay ? l_hi / (nl - 1.0) : (i == 0 ? std::log(t_hi / t_lo) / (nt - 1.0) : 0.5);
  }
  if (kind == ModelKind::kIpdt) step[0] = l_hi / (nl - 1.0);
  for (int iter = 0; iter < 2000; ++iter) {
    bool improved = false;
    for (std::size_t i = 0; i < n; ++i) {
      for (double dir : {1.0, -1.0}) {
        std::vector<double> y = x;
        y[i] += dir * step[i];
        if (i + 1 == n && y[i] < 0.0) y[i] = 0.0;
        if (kind == ModelKind::kSopdt && i == 1 && y[i] > 0.0) y[i] = 0.0;
        const Fit f = fit_linear(p, kind, drift, model_of(kind, y));
        if (f.sse < best.sse) {
          best = f;
          x = y;
          improved = true;
        }
      }
    }
    if (!improved) {
      bool small = true;
      for (std::size_t i = 0; i < n; ++i) {
        step[i] *= 0.5;
        const bool is_delay = i + 1 == n;
        if (step[i] > (is_delay ? 1e-4 * h : 1e-5)) small = false;
      }
      if (small) break;
    }
  }
  return best;
}

/// Number of parameters of a fit.
int parameter_count(const Fit& f) { return linear_count(f.drift) + nonlinear_count(f.kind); }

double bic_of(const Fit& f, std::size_t n) {
  const double nn = static_cast<double>(n);
  return nn * std::log(std::max(f.sse, 1e-300) / nn) + parameter_count(f) * std::log(nn);
}

/// The model's prediction.
std::vector<double> prediction(const Problem& p, const Fit& f, const ProcessModel& m, double y0, double drift) {
  const std::vector<double> g = unit_response(m, p.w, p.h);
  std::vector<double> out(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) out[k] = y0 + drift * p.t[k] + m.gain * g[k];
  (void)f;
  return out;
}

/// Covariance of [y0, (drift), K, T1, (T2), L] from the Jacobian of the
/// prediction (finite differences for T1, T2, L), sigma^2 = SSE / (n - p).
Eigen::MatrixXd covariance(const Problem& p, const Fit& f) {
  const std::size_t n = p.w.size();
  const int np = parameter_count(f);
  Eigen::MatrixXd j(static_cast<Eigen::Index>(n), np);
  int c = 0;
  for (std::size_t k = 0; k < n; ++k) j(static_cast<Eigen::Index>(k), c) = 1.0;
  ++c;
  if (f.drift) {
    for (std::size_t k = 0; k < n; ++k) j(static_cast<Eigen::Index>(k), c) = p.t[k];
    ++c;
  }
  for (std::size_t k = 0; k < n; ++k) j(static_cast<Eigen::Index>(k), c) = f.g[k];
  ++c;
  auto column = [&](auto perturb, double delta) {
    ProcessModel up = f.model, down = f.model;
    perturb(up, delta);
    perturb(down, -delta);
    const std::vector<double> a = prediction(p, f, up, f.y0, f.drift_per_s);
    const std::vector<double> b = prediction(p, f, down, f.y0, f.drift_per_s);
    for (std::size_t k = 0; k < n; ++k) j(static_cast<Eigen::Index>(k), c) = (a[k] - b[k]) / (2.0 * delta);
    ++c;
  };
  if (f.kind != ModelKind::kIpdt) {
    column([](ProcessModel& m, double dv) { m.t1_s += dv; }, 1e-4 * f.model.t1_s);
  }
  if (f.kind == ModelKind::kSopdt) {
    column([](ProcessModel& m, double dv) { m.t2_s += dv; }, 1e-4 * f.model.t2_s);
  }
  // The dead time: a central difference where L > delta, else one-sided.
  const double dl = 1e-3 * p.h;
  if (f.model.delay_s > dl) {
    column([](ProcessModel& m, double dv) { m.delay_s += dv; }, dl);
  } else {
    ProcessModel up = f.model;
    up.delay_s += dl;
    const std::vector<double> a = prediction(p, f, up, f.y0, f.drift_per_s);
    const std::vector<double> b = prediction(p, f, f.model, f.y0, f.drift_per_s);
    for (std::size_t k = 0; k < n; ++k) j(static_cast<Eigen::Index>(k), c) = (a[k] - b[k]) / dl;
  }
  const double sigma2 = f.sse / std::max(1.0, static_cast<double>(n) - np);
  // With the columns scaled to unit norm, cov = sigma^2 D^-1 V S^-2 V^T D^-1;
  // a direction the data does not determine (a singular value below 1e-9 of
  // the largest) gives the parameters in it an infinite variance.
  Eigen::VectorXd norms(np);
  for (int c2 = 0; c2 < np; ++c2) norms(c2) = std::max(j.col(c2).norm(), 1e-300);
  const Eigen::MatrixXd scaled = j * norms.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const Eigen::MatrixXd& v = svd.matrixV();
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(np, np);
  for (int k = 0; k < np; ++k) {
    if (sv(k) > 1e-9 * sv(0)) {
      cov += v.col(k) * v.col(k).transpose() / (sv(k) * sv(k));
    } else {
      for (int r = 0; r < np; ++r) {
        if (std::fabs(v(r, k)) > 1e-6) cov(r, r) = kInf;
      }
    }
  }
  return sigma2 * norms.cwiseInverse().asDiagonal() * cov * norms.cwiseInverse().asDiagonal();
}

Json estimate_json(const Estimate& e) {
  return {{"value", e.value}, {"ci95", {e.low, e.high}}};
}

std::string estimate_text(const Estimate& e, const char* unit) {
  return g4(e.value) + unit + " (95 % interval " + g4(e.low) + " .. " + g4(e.high) + unit + ")";
}

const char* formula_of(ModelKind k) {
  return k == ModelKind::kFopdt   ? "K e^(-s L) / (T1 s + 1)"
         : k == ModelKind::kSopdt ? "K e^(-s L) / ((T1 s + 1) (T2 s + 1))"
                                  : "K e^(-s L) / s";
}

Json figures_json(const LoopFigures& f) {
  auto number = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  return {{"stable", f.stable},
          {"ms", number(f.ms)},
          {"gain_margin", number(f.gain_margin)},
          {"phase_margin_deg", number(f.phase_margin_deg)},
          {"overshoot_pct", number(f.overshoot_pct)},
          {"settling_time_s", number(f.settling_time_s)},
          {"u_peak_ratio", number(f.u_peak_ratio)},
          {"load_iae", number(f.load_iae)}};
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

Identified identify(const StepTest& d, const IdentifyOptions& options) {
  const std::size_t n = d.t.size();
  const double h = (d.t.back() - d.t.front()) / static_cast<double>(n - 1);
  Identified out;
  out.data = d;
  out.sample_period_s = h;
  out.u0 = d.u.front();
  double du = 0.0;
  for (double u : d.u) du = std::max(du, std::fabs(u - out.u0));
  if (!(du > 1e-12 * std::max(1.0, std::fabs(out.u0)))) {
    throw UsageError("--csv", "u never changes: no step or bump to identify from; allowed: a test in which u steps");
  }
  std::size_t change = 0;
  while (change < n && !(std::fabs(d.u[change] - out.u0) > 0.5 * du)) ++change;
  if (n - change < kMinAfterChange) {
    throw UsageError("--csv", "too short after the step: " + std::to_string(n - change) + " samples; allowed: at least " +
                                  std::to_string(kMinAfterChange) + " samples after u changes");
  }
  Problem p;
  p.d = &d;
  p.h = h;
  p.w.resize(n);
  p.t.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.w[k] = d.u[k] - out.u0;
    p.t[k] = d.t[k] - d.t.front();
  }
  const double after = d.t.back() - d.t[change];
  out.record_after_step_s = after;

  // Every candidate (the kinds asked for, with and without drift), by BIC.
  std::vector<ModelKind> kinds = {ModelKind::kFopdt, ModelKind::kSopdt, ModelKind::kIpdt};
  if (options.model) kinds = {*options.model};
  std::vector<Fit> fits;
  for (ModelKind kind : kinds) {
    for (bool drift : {false, true}) fits.push_back(fit_kind(p, kind, drift, after));
  }
  std::vector<std::size_t> order(fits.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bic_of(fits[a], n) < bic_of(fits[b], n); });
  for (std::size_t i : order) {
    out.scores.push_back({fits[i].kind, fits[i].drift, bic_of(fits[i], n), std::sqrt(fits[i].sse / static_cast<double>(n))});
  }
  const Fit& best = fits[order.front()];
  if (!std::isfinite(best.sse) || !(best.model.gain != 0.0)) {
    throw UsageError("--csv", "y does not respond to u; allowed: a test in which y follows the step");
  }
  out.model = best.model;
  out.y0 = best.y0;
  out.drift_removed = best.drift;
  out.fit_rms = std::sqrt(best.sse / static_cast<double>(n));
  out.fitted = prediction(p, best, best.model, best.y0, best.drift_per_s);
  double mean = 0.0;
  for (double y : d.y) mean += y / static_cast<double>(n);
  double sst = 0.0;
  for (double y : d.y) sst += (y - mean) * (y - mean);
  out.explained = sst > 0.0 ? 1.0 - best.sse / sst : 0.0;

  // Confidence intervals: [y0, (drift), K, T1, (T2), L].
  const Eigen::MatrixXd cov = covariance(p, best);
  Eigen::Index i = 1;
  auto half = [&](Eigen::Index k) { return kZ95 * std::sqrt(std::max(0.0, cov(k, k))); };
  if (best.drift) {
    out.drift_per_s = Estimate::symmetric(best.drift_per_s, half(i));
    ++i;
  }
  const Eigen::Index ik = i++;
  out.gain = Estimate::symmetric(best.model.gain, half(ik));
  Eigen::Index it1 = -1, it2 = -1;
  if (best.kind != ModelKind::kIpdt) {
    it1 = i++;
    out.t1 = Estimate::symmetric(best.model.t1_s, half(it1));
  }
  if (best.kind == ModelKind::kSopdt) {
    it2 = i++;
    out.t2 = Estimate::symmetric(best.model.t2_s, half(it2));
  }
  out.delay = Estimate::symmetric(best.model.delay_s, half(i));
  // b0 = K / T1 (IPDT: K) and K / (T1 T2): their range over the box of the intervals.
  const ProcessModel& m = best.model;
  const double t_floor = 1e-6 * h;
  auto ratio_range = [&](double value, const std::vector<std::pair<double, double>>& denominators) {
    Estimate e{value, kInf, -kInf};
    const double ks[2] = {out.gain.low, out.gain.high};
    const std::size_t count = std::size_t{1} << denominators.size();
    for (double k : ks) {
      for (std::size_t mask = 0; mask < count; ++mask) {
        double denominator = 1.0;
        for (std::size_t j = 0; j < denominators.size(); ++j) {
          denominator *= std::max(t_floor, (mask >> j) & 1U ? denominators[j].second : denominators[j].first);
        }
        const double r = k / denominator;
        e.low = std::min(e.low, std::isfinite(r) ? r : -kInf);
        e.high = std::max(e.high, std::isfinite(r) ? r : kInf);
      }
    }
    if (std::isnan(e.low) || std::isnan(e.high)) e = {value, -kInf, kInf};
    return e;
  };
  if (best.kind == ModelKind::kIpdt) {
    out.b0 = out.gain;
  } else {
    out.b0 = ratio_range(m.gain / m.t1_s, {{out.t1.low, out.t1.high}});
  }
  if (best.kind == ModelKind::kSopdt) {
    out.b0_order2 = ratio_range(m.gain / (m.t1_s * m.t2_s), {{out.t1.low, out.t1.high}, {out.t2.low, out.t2.high}});
  }
  (void)it2;

  // Can the record carry the model?
  auto& refuse = out.refusals;
  auto& warn = out.warnings;
  if (m.self_regulating()) {
    out.record_needed_s = m.delay_s + 4.0 * m.lag_s();
    // What of the response to the last input is still to come at the end.
    double w_max = 0.0;
    for (double w : p.w) w_max = std::max(w_max, std::fabs(w));
    const std::vector<double> g = unit_response(m, p.w, h);
    // The response at the end is g(n-1); at rest it would be w(n-1 - L/h).
    const auto lag_samples = static_cast<std::size_t>(std::floor(m.delay_s / h));
    const double w_end = n > lag_samples + 1 ? p.w[n - 1 - lag_samples - 1] : 0.0;
    out.unsettled = std::fabs(w_end - g.back()) / w_max;
    if (after < m.delay_s + m.lag_s()) {
      refuse.push_back("the record after the step (" + g4(after) + " s) is shorter than the dead time plus the time constants (" +
                       g4(m.delay_s + m.lag_s()) + " s): it cannot carry the fitted dynamics; record at least " +
                       g4(out.record_needed_s) + " s after the step");
    } else if (out.unsettled > kMaxUnsettled) {
      refuse.push_back("the step response has not settled: " + g4(100.0 * out.unsettled) +
                       " % of it is still to come at the end of the record; record at least " + g4(out.record_needed_s) +
                       " s after the step");
    }
  } else {
    out.record_needed_s = std::max(3.0 * m.delay_s, 20.0 * h) + m.delay_s;
    if (after < out.record_needed_s) {
      refuse.push_back("the record after the step (" + g4(after) + " s) is too short to tell the integrating model's dead time and slope; record at least " +
                       g4(out.record_needed_s) + " s after the step");
    }
  }
  if (out.explained < kMinExplained) {
    refuse.push_back("the fit explains " + g4(100.0 * out.explained) + " % of the variance of y (at least " +
                     g4(100.0 * kMinExplained) + " % needed): y does not follow u as the model says");
  }
  if (out.b0.crosses_zero()) {
    refuse.push_back("the 95 % interval of b0 (" + g4(out.b0.low) + " .. " + g4(out.b0.high) +
                     ") contains 0: not even the sign of the input gain is known");
  }
  {
    std::string undetermined;
    auto note = [&](const char* name, const Estimate& e) {
      if (!std::isfinite(e.half_width())) undetermined += std::string(undetermined.empty() ? "" : ", ") + name;
    };
    note("K", out.gain);
    if (m.kind != ModelKind::kIpdt) note("T1", out.t1);
    if (m.kind == ModelKind::kSopdt) note("T2", out.t2);
    note("L", out.delay);
    if (!undetermined.empty()) {
      refuse.push_back("the data does not determine " + undetermined + " (the fit is as good over a whole range of it)");
    }
  }
  if (out.drift_removed) {
    warn.push_back("a linear baseline drift of " + g4(out.drift_per_s.value) + " per s was removed (BIC chose the fit with drift)");
  }
  auto wide = [&](const char* name, const Estimate& e) {
    if (e.half_width() > 0.25 * std::fabs(e.value) && e.value != 0.0) {
      warn.push_back(std::string(name) + " is poorly determined: 95 % interval +-" + g4(100.0 * e.half_width() / std::fabs(e.value)) + " %");
    }
  };
  wide("K", out.gain);
  if (m.kind != ModelKind::kIpdt) wide("T1", out.t1);
  if (m.kind == ModelKind::kSopdt) wide("T2", out.t2);
  if (m.delay_s > 2.0 * h) wide("L", out.delay);
  if (m.delay_s < h) warn.push_back("the dead time is below one sample: the record cannot resolve it");

  if (out.usable()) {
    out.suggestion = suggest_design(m, h, corners_of(out), options.targets);
    if (!out.suggestion.found) {
      refuse.push_back(out.suggestion.reason);
    } else {
      out.check = check_loop(out.suggestion.request);
      if (options.compare_simc) {
        SimcComparison c;
        const double hs = out.suggestion.request.sample_period_s;
        const double ts = out.suggestion.on_model.settling_time_s;
        c.adrc_figures = out.suggestion.on_model;
        c.simc = simc_design(m, std::max(m.delay_s, hs));
        c.simc_equal_ms = simc_at_ms(m, hs, out.suggestion.on_model.ms);
        auto figures = [&](const SimcDesign& s) {
          const double tau = s.tau_c_s + m.delay_s;
          const double duration = std::max(run_duration_s(m, ts), 3.0 * (8.0 * tau + m.lag_s()));
          return loop_figures(simc_discrete(s, hs), m, 1.0 / tau, duration, 4.0 * tau, false);
        };
        c.simc_figures = figures(c.simc);
        c.simc_equal_ms_figures = figures(c.simc_equal_ms);
        if (c.simc_equal_ms.pid()) {
          SimcDesign on_measurement = c.simc_equal_ms;
          on_measurement.derivative_on_measurement = true;
          c.simc_equal_ms_on_measurement_figures = figures(on_measurement);
        }
        out.comparison = c;
      }
    }
  }
  return out;
}

Identified identify_csv(const std::string& path, const IdentifyOptions& options) {
  return identify(read_step_test(path), options);
}

std::vector<ProcessModel> corners_of(const Identified& id) {
  const ProcessModel& m = id.model;
  std::vector<const Estimate*> e = {&id.gain, &id.delay};
  if (m.kind != ModelKind::kIpdt) e.push_back(&id.t1);
  if (m.kind == ModelKind::kSopdt) e.push_back(&id.t2);
  std::vector<ProcessModel> out;
  const std::size_t count = std::size_t{1} << e.size();
  for (std::size_t mask = 0; mask < count; ++mask) {
    std::vector<double> v(e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
      v[i] = (mask >> i) & 1U ? e[i]->high : e[i]->low;
    }
    ProcessModel c = m;
    c.gain = v[0];
    c.delay_s = std::max(0.0, v[1]);
    const double floor = 0.01 * id.sample_period_s;
    if (m.kind != ModelKind::kIpdt) c.t1_s = std::max(floor, v[2]);
    if (m.kind == ModelKind::kSopdt) {
      c.t2_s = std::max(floor, v[3]);
      if (c.t2_s > c.t1_s) std::swap(c.t1_s, c.t2_s);
    }
    if (c.gain * m.gain <= 0.0) continue;  // b0's interval excludes 0 before a design is sought
    out.push_back(c);
  }
  return out;
}

Json identify_json(const Identified& id) {
  const ProcessModel& m = id.model;
  Json j;
  j["model"] = name_of(m.kind);
  j["formula"] = formula_of(m.kind);
  j["criterion"] = "BIC = n ln(SSE / n) + p ln(n), lowest wins";
  Json c = Json::array();
  for (const ModelScore& s : id.scores) c.push_back({{"model", name_of(s.kind)}, {"drift", s.drift}, {"bic", s.bic}, {"rms", s.rms}});
  j["candidates"] = c;
  j["K"] = estimate_json(id.gain);
  if (m.kind != ModelKind::kIpdt) j["T1"] = estimate_json(id.t1);
  if (m.kind == ModelKind::kSopdt) j["T2"] = estimate_json(id.t2);
  j["delay_s"] = estimate_json(id.delay);
  j["b0"] = estimate_json(id.b0);
  if (m.kind == ModelKind::kSopdt) j["b0_order2"] = estimate_json(id.b0_order2);
  j["drift_per_s"] = id.drift_removed ? estimate_json(id.drift_per_s) : Json(nullptr);
  j["y0"] = id.y0;
  j["u0"] = id.u0;
  j["h"] = id.sample_period_s;
  j["fit_rms"] = id.fit_rms;
  j["explained"] = id.explained;
  j["record"] = {{"after_step_s", id.record_after_step_s}, {"needed_s", id.record_needed_s},
                 {"per_time_constants", m.lag_s() > 0.0 ? Json((id.record_after_step_s - m.delay_s) / m.lag_s()) : Json(nullptr)},
                 {"unsettled", id.unsettled}};
  j["warnings"] = id.warnings;
  j["usable"] = id.usable();
  j["refusals"] = id.refusals;
  if (id.usable() && id.suggestion.found) {
    const CheckRequest& q = id.suggestion.request;
    Json s = {{"order", q.design.order},
              {"tsettle", q.design.settling_time_s},
              {"g", q.design.observer_factor},
              {"b0", q.design.b0},
              {"h", q.sample_period_s},
              {"corners_checked", id.suggestion.corners_checked}};
    s["on_model"] = figures_json(id.suggestion.on_model);
    j["suggested"] = s;
    j["check"] = check_json(q, id.check);
  } else {
    j["suggested"] = nullptr;
    j["check"] = nullptr;
  }
  if (id.comparison) {
    const SimcComparison& k = *id.comparison;
    auto simc = [](const SimcDesign& s) {
      return Json{{"tau_c_s", s.tau_c_s}, {"kc", s.kc}, {"ti_s", s.ti_s}, {"td_s", s.td_s}};
    };
    Json a = simc(k.simc);
    a["on_model"] = figures_json(k.simc_figures);
    Json b = simc(k.simc_equal_ms);
    b["on_model"] = figures_json(k.simc_equal_ms_figures);
    j["compare"] = {{"simc", a}, {"simc_equal_ms", b}, {"adrc", figures_json(k.adrc_figures)}};
    if (k.simc_equal_ms_on_measurement_figures) {
      Json d = simc(k.simc_equal_ms);
      d["derivative_on_measurement"] = true;
      d["on_model"] = figures_json(*k.simc_equal_ms_on_measurement_figures);
      j["compare"]["simc_equal_ms_derivative_on_y"] = d;
    }
  }
  return j;
}

std::string identify_text(const Identified& id) {
  const ProcessModel& m = id.model;
  std::ostringstream o;
  o << "model: " << name_of(m.kind) << ", " << formula_of(m.kind) << " (h = " << g4(id.sample_period_s) << " s)\n";
  o << "  K  = " << estimate_text(id.gain, "") << "\n";
  if (m.kind != ModelKind::kIpdt) o << "  T1 = " << estimate_text(id.t1, " s") << "\n";
  if (m.kind == ModelKind::kSopdt) o << "  T2 = " << estimate_text(id.t2, " s") << "\n";
  o << "  L  = " << estimate_text(id.delay, " s") << " (dead time)\n";
  o << "  b0 = " << (m.kind == ModelKind::kIpdt ? "K" : "K / T1") << " = " << estimate_text(id.b0, "") << "\n";
  if (m.kind == ModelKind::kSopdt) o << "  b0 of order 2 = K / (T1 T2) = " << estimate_text(id.b0_order2, "") << "\n";
  if (id.drift_removed) o << "  baseline drift removed: " << estimate_text(id.drift_per_s, " per s") << "\n";
  o << "  fit: rms(y - model) = " << g4(id.fit_rms) << ", explains " << g4(100.0 * id.explained) << " % of the variance of y\n";
  o << "  record: " << g4(id.record_after_step_s) << " s after the step, " << g4(id.record_needed_s) << " s needed";
  if (m.lag_s() > 0.0) o << " (L + " << g4((id.record_after_step_s - m.delay_s) / m.lag_s()) << " (T1 + T2) recorded)";
  o << "\n";
  o << "  model choice (BIC, lowest wins):";
  for (const ModelScore& s : id.scores) o << " " << name_of(s.kind) << (s.drift ? "+drift" : "") << " " << g4(s.bic) << ";";
  o << "\n";
  for (const auto& w : id.warnings) o << "warning: " << w << "\n";
  if (!id.usable()) {
    for (const auto& r : id.refusals) o << "no design suggested: " << r << "\n";
    return o.str();
  }
  const CheckRequest& q = id.suggestion.request;
  const LoopFigures& f = id.suggestion.on_model;
  const PlantSpec& pl = q.plant;
  o << "suggested design: --order " << q.design.order << " --tsettle " << format_number(q.design.settling_time_s)
    << " --g " << format_number(q.design.observer_factor) << " --b0 " << format_number(q.design.b0) << " --h "
    << format_number(q.sample_period_s) << "\n";
  o << "  on the model: settles (2 %) in " << g4(f.settling_time_s) << " s, overshoot " << g4(f.overshoot_pct)
    << " %, command peak " << g4(f.u_peak_ratio) << " x the steady command, Ms " << g4(f.ms) << "; stable on the "
    << id.suggestion.corners_checked << " corners of the confidence region\n";
  o << "  check it: adrc check --order " << q.design.order << " --tsettle " << format_number(q.design.settling_time_s)
    << " --g " << format_number(q.design.observer_factor) << " --b0 " << format_number(q.design.b0) << " --h "
    << format_number(q.sample_period_s);
  if (pl.integrating) {
    o << " --integrating --K " << g4(pl.gain);
  } else {
    o << " --plant-order " << pl.order << " --K " << g4(pl.gain) << " --T " << g4(pl.time_constant_s);
    if (pl.order == 2) o << " --D " << g4(pl.damping);
  }
  o << " --delay " << g4(q.delay_s) << "\n";
  o << "its margins on the identified model (adrc check):\n" << check_text(q, id.check);
  if (id.comparison) {
    const SimcComparison& k = *id.comparison;
    auto row = [&](const char* name, const LoopFigures& x) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "  %-22s %6.3g %11.3g %18.4g %9.4g %13.3g\n", name, x.ms, x.overshoot_pct,
                    x.settling_time_s, x.load_iae, x.u_peak_ratio);
      o << buf;
    };
    o << "SIMC from the same model: " << (k.simc.pid() ? "PID" : "PI") << " Kc = " << g4(k.simc.kc)
      << ", Ti = " << g4(k.simc.ti_s) << " s" << (k.simc.pid() ? ", Td = " + g4(k.simc.td_s) + " s" : std::string())
      << " (tau_c = " << g4(k.simc.tau_c_s) << " s); at the ADRC's Ms: tau_c = " << g4(k.simc_equal_ms.tau_c_s) << " s\n";
    o << "  on the model             Ms  overshoot %  settling time (s)  load IAE  command peak\n";
    row("suggested ADRC", k.adrc_figures);
    row("SIMC, tau_c = L", k.simc_figures);
    row("SIMC at the same Ms", k.simc_equal_ms_figures);
    if (k.simc_equal_ms_on_measurement_figures) row("  derivative on y", *k.simc_equal_ms_on_measurement_figures);
  }
  return o.str();
}

}  // namespace adrc::tools
