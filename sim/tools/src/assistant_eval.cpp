// How the design assistant is measured (adrc_tools/assistant_eval.hpp).
#include "adrc_tools/assistant_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>

#include "adrc/adrc.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/margins.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_tools/loop_check.hpp"
#include "adrc_tools/suggest.hpp"

namespace adrc::tools {

namespace {

/// The upper end of a bisection in log scale on [lo, hi], `holds` false
/// towards lo and true towards hi: `steps` halvings of the log interval,
/// stopping early once it is narrower than `log_width` (0: never). The
/// rule's derivation, the SIMC match of Ms and the fastest Tset under an Ms
/// bound all search this way.
template <typename Holds>
double smallest_holding(double lo, double hi, int steps, Holds&& holds, double log_width = 0.0) {
  double a = std::log(lo), b = std::log(hi);
  for (int i = 0; i < steps && b - a > log_width; ++i) {
    const double mid = 0.5 * (a + b);
    if (holds(std::exp(mid))) b = mid; else a = mid;
  }
  return std::exp(b);
}

}  // namespace

// Tset / (L + h) by family (Adrc and PidfExact; Pidf), order (1, 2) and g
// (kDeadTimeRuleG): derive_dead_time_ratio() with safety 1.1, rounded up
// to 2 significant digits (sim/experiments/design_assistant deadtime prints
// the derivation; tests/tools/design_assistant_test.cpp checks the grid).
const double kDeadTimeRatio[2][2][kDeadTimeRuleColumns] = {
    {{11, 16, 20, 26, 43, 78}, {200, 160, 120, 91, 87, 130}},
    {{11, 16, 20, 26, 43, 78}, {200, 160, 120, 91, 87, 130}},
};
// The delay-aware ADRC's row by order and g: derive_dead_time_ratio(kAdrc,
// order, g, 1.1, true), rounded up to 2 significant digits.
const double kDeadTimeRatioCompensated[2][kDeadTimeRuleColumns] = {
    {7.9, 10, 12, 13, 16, 21},
    {52, 61, 52, 45, 49, 55},
};

StepTest synthesize(const StepTestSpec& s) {
  const double h = s.sample_period_s;
  const auto n = static_cast<std::size_t>(std::llround((s.t_step_s + s.after_step_s) / h)) + 1;
  std::vector<double> w(n, 0.0);
  StepTest d;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    const bool on = t >= s.t_step_s - 1e-9 * h && (s.bump_end_s <= 0.0 || t < s.bump_end_s - 1e-9 * h);
    w[k] = on ? s.du : 0.0;
    d.t.push_back(t);
    d.u.push_back(s.u0 + w[k]);
  }
  const std::vector<double> g = unit_response(s.plant, w, h);
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double e = s.noise_sigma > 0.0 ? s.noise_sigma * noise(rng) : 0.0;
    d.y.push_back(s.y_offset + s.plant.gain * g[k] + s.drift_per_s * d.t[k] + e);
  }
  return d;
}

void write_step_test(const StepTest& d, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t,u,y\n";
  char line[128];
  for (std::size_t k = 0; k < d.t.size(); ++k) {
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g\n", d.t[k], d.u[k], d.y[k]);
    out << line;
  }
}

StepTestSpec random_step_test(std::uint64_t seed, int index) {
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(index));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  StepTestSpec s;
  ProcessModel& p = s.plant;
  p.kind = index % 3 == 0 ? ModelKind::kFopdt : index % 3 == 1 ? ModelKind::kSopdt : ModelKind::kIpdt;
  p.gain = log_uniform(0.3, 3.0) * (unit(rng) < 0.25 ? -1.0 : 1.0);
  const double ratio = log_uniform(0.05, 2.0);
  if (p.kind == ModelKind::kIpdt) {
    p.t1_s = 1.0;
    p.delay_s = ratio;
    p.t1_s = 0.0;
  } else {
    p.t1_s = log_uniform(0.2, 5.0);
    if (p.kind == ModelKind::kSopdt) p.t2_s = p.t1_s * log_uniform(0.1, 0.7);
    p.delay_s = ratio * p.t1_s;
  }
  const double scale = p.kind == ModelKind::kIpdt ? p.delay_s + 1.0 : p.delay_s + p.t1_s;
  s.sample_period_s = scale / 100.0;
  s.t_step_s = 10.0 * s.sample_period_s;
  s.after_step_s = p.kind == ModelKind::kIpdt ? 6.0 * p.delay_s + 2.0 : p.delay_s + 8.0 * p.lag_s();
  s.du = 0.5;
  const double response = p.kind == ModelKind::kIpdt ? std::fabs(p.gain * s.du * (s.after_step_s - p.delay_s))
                                                     : std::fabs(p.gain * s.du);
  s.noise_sigma = 0.003 * response;
  s.seed = seed + 7919ULL * static_cast<std::uint64_t>(index);
  return s;
}

TrueComparison compare_on_true_plant(const Identified& id, const ProcessModel& truth) {
  TrueComparison c;
  c.usable = id.usable() && id.suggestion.found;
  if (!c.usable) return c;
  const CheckRequest& q = id.suggestion.request;
  const double h = q.sample_period_s;
  const adrc_sim::StateSpace ctrl = controller_of(q);
  c.predicted_settling_time_s = id.suggestion.on_model.settling_time_s;
  const double ts_guess = std::max(c.predicted_settling_time_s, q.design.settling_time_s);
  const double duration = 2.0 * run_duration_s(truth, ts_guess);
  const LoopFigures f =
      loop_figures(ctrl, truth, adrc_gains(q.design).wc_rad_s, duration, q.design.settling_time_s, false);
  c.stable = f.stable;
  c.ms = f.ms;
  c.settling_time_s = f.settling_time_s;
  c.load_iae = f.load_iae;
  c.u_peak_ratio = f.u_peak_ratio;
  // SIMC from the identified model, tau_c such that its Ms on the true plant equals the suggestion's there.
  const ProcessModel& m = id.model;
  auto simc_ms = [&](double tau_c) {
    const SimcDesign d = simc_design(m, tau_c);
    const double wc = 1.0 / (tau_c + m.delay_s);
    return adrc_sim::loop_margins(simc_discrete(d, h), continuous_plant(truth), truth.delay_s, std::min(wc, 0.3 / h),
                                  false, false)
        .ms;
  };
  const double base = std::max(m.delay_s, h);
  const SimcDesign d = simc_design(m, smallest_holding(0.02 * base, 50.0 * base, 30, [&](double tau_c) {
                                     return !(simc_ms(tau_c) > c.ms);
                                   }));
  c.simc_tau_c_s = d.tau_c_s;
  const double tau = d.tau_c_s + m.delay_s;
  const double simc_duration = std::max(duration, 2.0 * (8.0 * tau + 3.0 * truth.lag_s() + truth.delay_s));
  const LoopFigures s = loop_figures(simc_discrete(d, h), truth, 1.0 / tau, simc_duration, 4.0 * tau, false);
  c.simc_ms = s.ms;
  c.simc_settling_time_s = s.stable ? s.settling_time_s : std::numeric_limits<double>::quiet_NaN();
  c.simc_load_iae = s.load_iae;
  c.simc_u_peak_ratio = s.u_peak_ratio;
  SimcDesign on_measurement = d;
  on_measurement.derivative_on_measurement = true;
  const LoopFigures sm = loop_figures(simc_discrete(on_measurement, h), truth, 1.0 / tau, simc_duration, 4.0 * tau, false);
  c.simc_dom_ms = sm.ms;
  c.simc_dom_settling_time_s = sm.stable ? sm.settling_time_s : std::numeric_limits<double>::quiet_NaN();
  c.simc_dom_u_peak_ratio = sm.u_peak_ratio;
  return c;
}

double dead_time_rule_min_tset_s(ControllerKind kind, int order, double g, double delay_s, double h,
                                 bool delay_compensated) {
  if (!(g >= kDeadTimeRuleG[0]) || g > kDeadTimeRuleG[kDeadTimeRuleColumns - 1] || (order != 1 && order != 2)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  int column = 0;
  while (kDeadTimeRuleG[column] < g) ++column;
  const int family = kind == ControllerKind::kPidf ? 1 : 0;
  if (delay_compensated && kind != ControllerKind::kAdrc) return std::numeric_limits<double>::quiet_NaN();
  const double* row = delay_compensated ? kDeadTimeRatioCompensated[order - 1] : kDeadTimeRatio[family][order - 1];
  // Between two columns, the larger of the two.
  const double ratio = kDeadTimeRuleG[column] == g ? row[column] : std::max(row[column - 1], row[column]);
  return ratio * (delay_s + h);
}

double derive_dead_time_ratio(ControllerKind kind, int order, double g, double safety, bool delay_compensated) {
  // The loop scales with Tset: L = 1 s, h = L / 50 and L / 2, Tset = ratio (L + h).
  auto holds = [&](double ratio) {
    for (double h : {0.02, 0.5}) {
      const double tset = ratio * (1.0 + h);
      const AdrcDesign design{order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}};
      const int d = delay_compensated ? adrc::delay_samples_for(adrc::Seconds{1.0}, adrc::Seconds{h}) : 0;
      const adrc_sim::LoopMargins m = adrc_sim::loop_margins(discrete_controller(kind, design, h, d),
                                                             adrc_sim::integrator_chain(order, 1.0), 1.0,
                                                             adrc_gains(design).wc_rad_s, false);
      if (!(m.stable && m.gain_margin >= 2.0 && m.phase_margin_deg >= 30.0)) return false;
    }
    return true;
  };
  return safety * smallest_holding(0.5, 1000.0, 14, holds);
}

DelayAwareSpeed compare_delay_aware(const ProcessModel& plant, int order, double h, double ms_target,
                                    const std::vector<double>& observer_factors, const std::vector<double>& b0_factors) {
  DelayAwareSpeed out;
  out.delay_samples = adrc::delay_samples_for(adrc::Seconds{plant.delay_s}, adrc::Seconds{h});
  const double b0_model = order == 1 ? plant.gain / plant.t1_s : plant.gain / (plant.t1_s * plant.t2_s);
  const adrc_sim::StateSpace truth = continuous_plant(plant);
  const double scale_s = plant.delay_s + plant.lag_s();
  for (int d : {0, out.delay_samples}) {
    DelayAwareBest& best = d == 0 ? out.plain : out.aware;
    for (double g : observer_factors) {
      for (double factor : b0_factors) {
        auto design_at = [&](double tset) {
          return AdrcDesign{order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{factor * b0_model}};
        };
        // Ms <= target and stable, within the runtime's sample-period bound.
        auto holds = [&](double tset) {
          const AdrcDesign design = design_at(tset);
          if (validate(design, adrc::Seconds{h}) != Status::kOk) return false;
          const adrc_sim::LoopMargins m = adrc_sim::loop_margins(adrc_sim::adrc_discrete(design, h, d), truth,
                                                                 plant.delay_s, adrc_gains(design).wc_rad_s, false);
          return m.stable && m.ms <= ms_target;
        };
        if (!holds(100.0 * scale_s)) continue;
        const double fastest = smallest_holding(0.01 * scale_s, 100.0 * scale_s, 20, holds, 0.005);
        // From the fastest Tset up, 12 steps of 8 %: the shortest settling time
        // (near the Ms bound a loop may ring just outside the 2 % band).
        for (int step = 0; step < 12; ++step) {
          const double tset = fastest * std::pow(1.08, step);
          const AdrcDesign design = design_at(tset);
          const adrc_sim::StateSpace ctrl = adrc_sim::adrc_discrete(design, h, d);
          const double duration = 3.0 * run_duration_s(plant, std::max(tset, scale_s));
          const LoopFigures f = loop_figures(ctrl, plant, adrc_gains(design).wc_rad_s, duration, tset, true);
          if (!f.stable || !std::isfinite(f.settling_time_s) || f.ms > ms_target) continue;
          if (!best.found || f.settling_time_s < best.settling_time_s) {
            best = {true, f.settling_time_s, g, factor, tset, f.ms, f.load_iae};
          }
        }
      }
    }
  }
  return out;
}

DeadTimeGrid check_dead_time_grid(const std::vector<double>& delays_s, const std::vector<double>& observer_factors,
                                  const std::vector<double>& multiples, bool delay_compensated) {
  DeadTimeGrid out;
  const std::vector<ControllerKind> kinds =
      delay_compensated ? std::vector<ControllerKind>{ControllerKind::kAdrc}
                        : std::vector<ControllerKind>{ControllerKind::kAdrc, ControllerKind::kPidfExact, ControllerKind::kPidf};
  out.worst_phase_margin_deg = std::numeric_limits<double>::infinity();
  out.worst_gain_margin = std::numeric_limits<double>::infinity();
  for (ControllerKind kind : kinds) {
    for (int order = 1; order <= 2; ++order) {
      for (double g : observer_factors) {
        for (double delay : delays_s) {
          for (double h_per_delay : {0.02, 0.5}) {
            for (double multiple : multiples) {
              const double h = h_per_delay * delay;
              const double tset = multiple * dead_time_rule_min_tset_s(kind, order, g, delay, h, delay_compensated);
              const int d = delay_compensated ? adrc::delay_samples_for(adrc::Seconds{delay}, adrc::Seconds{h}) : 0;
              const AdrcDesign design{order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}};
              if (h > max_sample_period_s(design, family_of(kind))) {
                ++out.beyond_sample_bound;
                continue;
              }
              // The design's model plant (b0 exact) and lags K / (T s + 1)^n with b0 = K / T^n.
              std::vector<std::pair<adrc_sim::StateSpace, std::string>> plants;
              plants.emplace_back(adrc_sim::integrator_chain(order, 1.0), "integrator chain");
              for (double t_per_tset : {0.3, 1.0, 3.0}) {
                const double t = t_per_tset * tset;
                PlantSpec p{order, std::pow(t, order), t, 1.0, false};
                plants.emplace_back(make_plant(p), "lag T = " + std::to_string(t_per_tset) + " Tset");
              }
              for (const auto& [plant, name] : plants) {
                const adrc_sim::LoopMargins m = adrc_sim::loop_margins(discrete_controller(kind, design, h, d), plant, delay,
                                                                       adrc_gains(design).wc_rad_s, false);
                ++out.checked;
                const bool ok = m.stable && m.gain_margin >= 2.0 && m.phase_margin_deg >= 30.0;
                if (m.stable) {
                  out.worst_phase_margin_deg = std::min(out.worst_phase_margin_deg, m.phase_margin_deg);
                  out.worst_gain_margin = std::min(out.worst_gain_margin, m.gain_margin);
                }
                if (!ok) {
                  char buf[256];
                  std::snprintf(buf, sizeof buf, "%s order %d g %g L %g h %g d %d Tset %g on %s: stable %d GM %.3g PM %.3g",
                                kind == ControllerKind::kPidf ? "pidf" : kind == ControllerKind::kAdrc ? "adrc" : "pidf-exact",
                                order, g, delay, h, d, tset, name.c_str(), m.stable, m.gain_margin, m.phase_margin_deg);
                  out.failures.emplace_back(buf);
                }
              }
            }
          }
        }
      }
    }
  }
  return out;
}

}  // namespace adrc::tools
