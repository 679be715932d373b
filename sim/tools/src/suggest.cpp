// The suggested design of `adrc identify` (adrc_tools/suggest.hpp).
#include "adrc_tools/suggest.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>

#include "adrc_sim/controllers.hpp"

namespace adrc::tools {
namespace {

constexpr double kObserverFactors[] = {1.0, 1.5, 2.0, 3.0, 5.0, 10.0};
constexpr double kInputGainFactors[] = {0.5, 0.71, 1.0, 1.41, 2.0, 2.83, 4.0, 5.66, 8.0, 11.3, 16.0};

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

/// To 4 significant digits: the b0 to type.
double four_digits(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return std::strtod(buf, nullptr);
}

struct Candidate {
  CheckRequest request;
  LoopFigures figures;
};

class Search {
 public:
  Search(const ProcessModel& model, double h_data, const DesignTargets& targets)
      : model_(model), h_data_(h_data), targets_(targets) {}

  CheckRequest request(int order, double g, double b0, double tset) const {
    CheckRequest q;
    q.plant = plant_spec_of(model_);
    q.delay_s = model_.delay_s;
    q.controller = ControllerKind::kAdrc;
    q.design = {order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{b0}};
    const double bound = 0.5 * max_sample_period_s(q.design);
    double h = h_data_;
    while (h > bound) h *= 0.5;
    q.sample_period_s = h;
    return q;
  }

  /// The exact figures (adrc_sim::loop_margins, eigenvalues).
  LoopFigures figures(const CheckRequest& q) const {
    const double wc = adrc_gains(q.design).wc_rad_s;
    return loop_figures(controller_of(q), model_, wc, run_duration_s(model_, q.design.settling_time_s),
                        q.design.settling_time_s, false);
  }

  /// The search's figures: the quick scan's margins, and the runs only when they pass.
  LoopFigures quick_figures(const CheckRequest& q) const {
    const double h = q.sample_period_s;
    auto it = scans_.find(h);
    if (it == scans_.end()) {
      const double w_low = 0.01 / (model_.delay_s + model_.lag_s() + 10.0 * h);
      it = scans_.emplace(h, std::make_unique<LoopScan>(model_, h, w_low)).first;
    }
    const adrc_sim::StateSpace ctrl = controller_of(q);
    const LoopScan::Margins m = it->second->margins(ctrl);
    LoopFigures f;
    f.ms = m.ms;
    f.gain_margin = m.gain_margin;
    f.phase_margin_deg = m.phase_margin_deg;
    if (!(m.ms <= targets_.ms_max && m.gain_margin >= targets_.gain_margin_min && m.gain_margin_low <= 0.5 &&
          m.phase_margin_deg >= targets_.phase_margin_min_deg)) {
      f.settling_time_s = std::numeric_limits<double>::quiet_NaN();
      return f;
    }
    const double duration = run_duration_s(model_, q.design.settling_time_s);
    const LoopRun run = run_loop(ctrl, model_, duration, false);
    const StepMetrics sm = step_metrics(run.step, h);
    // Bounded over the run: the margins' verdict stands (settled or not is the caller's test).
    f.stable = run.step.y.size() == tick_count(duration, h);
    f.settling_time_s = sm.settling_time_s;
    f.overshoot_pct = sm.overshoot_pct;
    for (double u : run.step.u) f.u_peak = std::max(f.u_peak, std::fabs(u));
    f.u_peak_ratio = f.u_peak * std::fabs(model_.gain) * (model_.self_regulating() ? 1.0 : q.design.settling_time_s);
    return f;
  }

  /// Every target but the settling time.
  bool robust(const LoopFigures& f) const {
    return f.stable && f.ms <= targets_.ms_max &&
           f.gain_margin >= targets_.gain_margin_min && f.phase_margin_deg >= targets_.phase_margin_min_deg &&
           f.u_peak_ratio <= targets_.u_peak_max;
  }


  /// The candidate of one (order, g, b0), if any.
  bool best_for(int order, double g, double b0, Candidate& out) const {
    const double span = model_.delay_s + model_.lag_s() + 2.0 * h_data_;
    double lo = std::log(0.05 * span), hi = std::log(200.0 * span);
    auto eval = [&](double log_tset) { return quick_figures(request(order, g, b0, std::exp(log_tset))); };
    if (!robust(eval(hi))) return false;
    if (robust(eval(lo))) {
      hi = lo;
    } else {
      for (int i = 0; i < 9; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (robust(eval(mid))) hi = mid; else lo = mid;
      }
    }
    // From the fastest robust Tset up (its loop may settle slowly, with a
    // long tail), the Tset of the shortest settling time.
    bool found = false;
    for (int i = 0; i < 16; ++i) {
      const double tset = std::exp(hi) * std::pow(1.06, i);
      const CheckRequest q = request(order, g, b0, tset);
      const LoopFigures f = quick_figures(q);
      if (robust(f) && std::isfinite(f.settling_time_s) &&
          (!found || f.settling_time_s < out.figures.settling_time_s)) {
        out = {q, f};
        found = true;
      }
    }
    return found;
  }

  std::vector<Candidate> candidates() const {
    std::vector<Candidate> out;
    std::vector<int> orders{1};
    if (model_.kind == ModelKind::kSopdt) orders.push_back(2);
    for (int order : orders) {
      const double b0_model = model_.kind == ModelKind::kIpdt ? model_.gain
                              : order == 1                    ? model_.gain / model_.t1_s
                                                              : model_.gain / (model_.t1_s * model_.t2_s);
      for (double g : kObserverFactors) {
        for (double beta : kInputGainFactors) {
          Candidate c;
          if (best_for(order, g, four_digits(beta * b0_model), c)) out.push_back(c);
        }
      }
    }
    // Fastest first; within 3 % of each other, the one whose Tset is closest to its settling time.
    if (out.empty()) return out;
    const double fastest =
        std::min_element(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
          return a.figures.settling_time_s < b.figures.settling_time_s;
        })->figures.settling_time_s;
    auto key = [&](const Candidate& c) {
      const double bucket = std::floor(std::log(c.figures.settling_time_s / fastest) / std::log(1.03));
      const double mismatch = std::fabs(std::log(c.figures.settling_time_s / c.request.design.settling_time_s));
      return std::pair<double, double>(bucket, mismatch);
    };
    std::sort(out.begin(), out.end(), [&](const Candidate& a, const Candidate& b) { return key(a) < key(b); });
    return out;
  }

  const ProcessModel& model() const { return model_; }
  const DesignTargets& targets() const { return targets_; }

 private:
  ProcessModel model_;
  double h_data_;
  DesignTargets targets_;
  mutable std::map<double, std::unique_ptr<LoopScan>> scans_;
};

}  // namespace

adrc_sim::StateSpace controller_of(const CheckRequest& q) {
  return discrete_controller(q.controller, q.design, q.sample_period_s);
}

double run_duration_s(const ProcessModel& model, double settling_time_s) {
  return 3.0 * (settling_time_s + model.delay_s + model.lag_s());
}

Suggestion suggest_design(const ProcessModel& model, double h_data, const std::vector<ProcessModel>& corners,
                          const DesignTargets& targets) {
  Suggestion s;
  const Search search(model, h_data, targets);
  const std::vector<Candidate> list = search.candidates();
  for (const Candidate& c : list) {
    ++s.candidates_tried;
    const AdrcDesign& d = c.request.design;
    const CheckRequest q = search.request(d.order, d.observer_factor, d.b0, rounded_up(d.settling_time_s));
    const LoopFigures f = search.figures(q);
    if (!search.robust(f) || !std::isfinite(f.settling_time_s)) continue;
    const adrc_sim::StateSpace ctrl = controller_of(q);
    bool all = true;
    for (const ProcessModel& corner : corners) {
      if (!loop_stable(ctrl, corner)) {
        all = false;
        break;
      }
    }
    if (!all) continue;
    s.found = true;
    s.request = q;
    s.on_model = f;
    s.corners_checked = static_cast<int>(corners.size());
    return s;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "no ADRC design settles on the model with Ms <= %.3g, gain margin >= %.3g, phase margin >= %.3g deg and "
                "a command peak <= %.3g times the steady command%s",
                targets.ms_max, targets.gain_margin_min, targets.phase_margin_min_deg, targets.u_peak_max,
                list.empty() ? "" : " while it stays stable over the confidence region");
  s.reason = buf;
  return s;
}

}  // namespace adrc::tools
