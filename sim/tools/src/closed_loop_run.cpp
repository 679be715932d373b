// The closed-loop runner of the host tools: picks the runtime controller for
// the arithmetic and order, configures it (errors become UsageError) and
// hands it to adrc_sim::simulate_discrete.
#include "adrc_tools/closed_loop_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/fixed_point.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/discretize.hpp"
#include "adrc_sim/margins.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_tools/usage_error.hpp"

namespace adrc::tools {
namespace {

/// A float or double controller seen by the double-precision simulation,
/// with the run's constant feed-forward (step(r, y, u_ff)) when it has one.
template <typename T, typename Ctrl>
struct FloatAdaptor {
  Ctrl* ctrl;
  std::optional<double> u_ff;
  std::size_t automatic_from = 0;  ///< manual mode before this tick
  std::size_t tick = 0;
  double step(double r, double y) {
    if (tick == 0 && automatic_from > 0) ctrl->set_manual(static_cast<T>(manual_u));
    if (tick++ == automatic_from && automatic_from > 0) ctrl->set_automatic();
    return step_now(r, y);
  }
  double manual_u = 0.0;
  double step_now(double r, double y) {
    if (u_ff) return static_cast<double>(ctrl->step(static_cast<T>(r), static_cast<T>(y), static_cast<T>(*u_ff)));
    return static_cast<double>(ctrl->step(static_cast<T>(r), static_cast<T>(y)));
  }
};

/// A Q15 controller: r, y and u_ff quantised (round to nearest, saturated),
/// the applied Q15 command converted back to units of u.
template <typename Ctrl>
struct Q15Adaptor {
  Ctrl* ctrl;
  Q15Scaling scaling;
  std::optional<double> u_ff;
  std::size_t automatic_from = 0;
  std::size_t tick = 0;
  double manual_u = 0.0;
  double step(double r, double y) {
    if (tick == 0 && automatic_from > 0) ctrl->set_manual(Q15::from_double(manual_u / scaling.u_full_scale));
    if (tick++ == automatic_from && automatic_from > 0) ctrl->set_automatic();
    const Q15 rq = Q15::from_double(r / scaling.y_full_scale);
    const Q15 yq = Q15::from_double(y / scaling.y_full_scale);
    if (u_ff) return ctrl->step(rq, yq, Q15::from_double(*u_ff / scaling.u_full_scale)).to_double() * scaling.u_full_scale;
    return ctrl->step(rq, yq).to_double() * scaling.u_full_scale;
  }
};

template <typename T>
OutputLimits<T> limits_of(const RunSpec& s) {
  OutputLimits<T> l;
  if (s.u_min) l.u_min = static_cast<T>(*s.u_min);
  if (s.u_max) l.u_max = static_cast<T>(*s.u_max);
  if (s.rate_per_s) l.rate_per_s = static_cast<T>(*s.rate_per_s);
  return l;
}

adrc_sim::Limits sim_limits_of(const RunSpec& s) {
  adrc_sim::Limits l;
  if (s.u_min) l.umin = *s.u_min;
  if (s.u_max) l.umax = *s.u_max;
  return l;
}

void require_ok(Status status, const RunSpec& s) {
  if (status == Status::kOk) return;
  if (status == Status::kInvalidLimits) throw UsageError("--umin/--umax", "umin is not below umax; allowed: limits with umin < umax");
  throw design_error(status, s.design);
}

/// The first tick at or after time t.
std::size_t tick_at(double t, double h) { return static_cast<std::size_t>(std::ceil(t / h - 1e-9)); }

/// The loop of adrc_sim::simulate_discrete (tick semantics of
/// tests/golden/README.md) with a dead time (the plant input over
/// [kh, kh + theta h) is the command of m + 1 ticks before, then of m ticks
/// before, integrated exactly), measurement noise, a load step at the plant
/// input and the controller's manual mode (set up by the adaptor).
template <typename Ctrl>
adrc_sim::Trajectory simulate(Ctrl& ctrl, const RunSpec& s, std::vector<double>* y_measured = nullptr) {
  const double h = s.sample_period_s;
  const std::size_t n = tick_count(s.duration_s, h);
  const adrc_sim::Limits limits = sim_limits_of(s);
  const adrc_sim::DelayedPlant p = adrc_sim::discretize_with_delay(s.plant, h, s.delay_s);
  const auto m = static_cast<std::size_t>(p.whole_samples);
  const Eigen::Index np = s.plant.states();
  std::vector<double> applied(n, 0.0);  // plant-input commands, by tick
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.fraction.states());  // [x; v(k-1)]
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, s.noise_sigma > 0.0 ? s.noise_sigma : 1.0);
  const std::size_t load_from = s.load_step ? tick_at(s.load_step->first, h) : n;
  adrc_sim::Trajectory out;
  for (std::size_t k = 0; k < n; ++k) {
    const double y = (p.fraction.c * x)(0);
    const double ym = s.noise_sigma > 0.0 ? y + noise(rng) : y;
    double u = ctrl.step(s.r, ym);
    u = std::clamp(u, limits.umin, limits.umax);
    if constexpr (adrc_sim::internal::HasAppliedHook<Ctrl>::value) ctrl.applied(u);
    out.t.push_back(static_cast<double>(k) * h);
    out.r.push_back(s.r);
    out.y.push_back(y);
    out.u.push_back(u);
    if (y_measured != nullptr && s.noise_sigma > 0.0) y_measured->push_back(ym);
    // The load enters with the command: through the whole dead time.
    applied[k] = u + (k >= load_from ? s.load_step->second : 0.0);
    const double v = k >= m ? applied[k - m] : 0.0;
    x = p.fraction.a * x + p.fraction.b.col(0) * v;
  }
  (void)np;
  return out;
}

/// A controller outside this process: manual while the tick is before the first automatic one.
struct ExternalAdaptor {
  ExternalController* ctrl;
  std::size_t automatic_from = 0;
  std::size_t tick = 0;
  double step(double r, double y) {
    const std::size_t k = tick++;
    return ctrl->step(k, r, y, k < automatic_from);
  }
};

/// The adaptor with the run's manual mode (manual from tick 0 to the first tick at T).
template <typename Adaptor>
Adaptor& with_manual(Adaptor& a, const RunSpec& s) {
  if (s.manual_until) {
    a.automatic_from = std::max<std::size_t>(1, tick_at(s.manual_until->first, s.sample_period_s));
    a.manual_u = s.manual_until->second;
  }
  return a;
}

template <typename T, int N>
adrc_sim::Trajectory run_floating(const RunSpec& s, std::vector<double>* y_measured) {
  const double h = s.sample_period_s;
  if (s.controller == ControllerKind::kAdrc && s.delay_compensation != 0) {
    // The largest capacity (32 KB in double): on the heap of the host tool.
    using Aware = adrc::DelayAwareAdrc<T, N, adrc::internal::kMaxDelayCapacity>;
    const auto ctrl = std::make_unique<Aware>();
    require_ok(ctrl->configure(Aware::design(s.design, adrc::Seconds{h}, limits_of<T>(s),
                                             adrc::DelayCompensation{s.delay_compensation})),
               s);
    FloatAdaptor<T, Aware> a{ctrl.get(), s.u_ff};
    return simulate(with_manual(a, s), s, y_measured);
  }
  if (s.controller == ControllerKind::kAdrc) {
    Adrc<T, N> ctrl;
    require_ok(ctrl.configure(s.design, adrc::Seconds{h}, limits_of<T>(s)), s);
    FloatAdaptor<T, Adrc<T, N>> a{&ctrl, s.u_ff};
    return simulate(with_manual(a, s), s, y_measured);
  }
  if (s.controller == ControllerKind::kPidfExact) {
    PidfExact<T, N> ctrl;
    require_ok(ctrl.configure(s.design, adrc::Seconds{h}, limits_of<T>(s)), s);
    FloatAdaptor<T, PidfExact<T, N>> a{&ctrl, s.u_ff};
    return simulate(with_manual(a, s), s, y_measured);
  }
  Pidf<T, N> ctrl;
  PidfOptions<T> options;
  options.limits = limits_of<T>(s);
  require_ok(ctrl.configure(s.design, adrc::Seconds{h}, options), s);
  FloatAdaptor<T, Pidf<T, N>> a{&ctrl, s.u_ff};
  return simulate(with_manual(a, s), s, y_measured);
}

template <int N>
adrc_sim::Trajectory run_q15(const RunSpec& s, const Q15Scaling& scaling, std::vector<double>* y_measured) {
  const double h = s.sample_period_s;
  const OutputLimits<double> limits = limits_of<double>(s);
  // The set on the controller of the precision it needs.
  const auto run = [&](const auto& set, const char* family, auto make) {
    if (set.status != Status::kOk) throw q15_error(set.status, family, scaling.y_full_scale, scaling.u_full_scale);
    return with_q15_precision(set.coefficients.precision, [&](auto p) {
      auto ctrl = make(p);
      (void)ctrl.configure(set);
      Q15Adaptor<decltype(ctrl)> a{&ctrl, scaling, s.u_ff};
      return simulate(with_manual(a, s), s, y_measured);
    });
  };
  if (s.controller == ControllerKind::kAdrc && s.delay_compensation != 0) {
    return run(design_q15_adrc<N>(s.design, adrc::Seconds{h}, scaling, limits,
                                  adrc::DelayCompensation{s.delay_compensation}),
               "ADRC", [](auto p) { return adrc::Q15DelayAwareAdrc<N, adrc::kMaxQ15DelaySamples, p.value>{}; });
  }
  if (s.controller == ControllerKind::kAdrc) {
    return run(design_q15_adrc<N>(s.design, adrc::Seconds{h}, scaling, limits), "ADRC",
               [](auto p) { return Q15Adrc<N, p.value>{}; });
  }
  if (s.controller == ControllerKind::kPidfExact) {
    return run(design_q15_pidf_exact<N>(s.design, adrc::Seconds{h}, scaling, limits), "exact PID",
               [](auto p) { return Q15PidfExact<N, p.value>{}; });
  }
  return run(design_q15_pidf<N>(s.design, adrc::Seconds{h}, scaling, limits), "PIDF",
             [](auto p) { return Q15Pidf<N, p.value>{}; });
}

double largest_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

int max_delay_compensation(Arithmetic arithmetic) {
  return arithmetic == Arithmetic::kQ15 ? adrc::kMaxQ15DelaySamples : static_cast<int>(adrc::internal::kMaxDelayCapacity);
}

void check_delay_compensation(int d, ControllerKind controller, Arithmetic arithmetic) {
  const int most = max_delay_compensation(arithmetic);
  if (d < 0 || d > most) {
    throw UsageError("--delay-compensation", "got " + std::to_string(d) + "; allowed: 0 .. " + std::to_string(most) +
                                                 " samples" + (arithmetic == Arithmetic::kQ15 ? " in Q15" : "") +
                                                 ", or auto");
  }
  if (d != 0 && controller != ControllerKind::kAdrc) {
    throw UsageError("--delay-compensation", "the delay-aware observer is an ADRC's; allowed with --controller adrc");
  }
}

adrc_sim::StateSpace make_plant(const PlantSpec& p) {
  if (p.integrating) return adrc_sim::integrator_chain(1, p.gain);
  return p.order == 1 ? adrc_sim::first_order_plant(p.gain, p.time_constant_s)
                      : adrc_sim::second_order_plant(p.gain, p.time_constant_s, p.damping);
}

adrc_sim::StateSpace suggested_discrete(int order, double sample_period_s) {
  return adrc_sim::zoh(order == 1 ? adrc_sim::suggested_pi() : adrc_sim::suggested_pid(), sample_period_s);
}

std::size_t tick_count(double duration_s, double sample_period_s) {
  return static_cast<std::size_t>(std::llround(duration_s / sample_period_s)) + 1;
}

Q15Scaling default_q15_scaling(const RunSpec& spec) {
  RunSpec in_double = spec;
  in_double.arithmetic = Arithmetic::kDouble;
  const adrc_sim::Trajectory t = run_closed_loop(in_double).trajectory;
  const double y_max = std::max(largest_abs(t.y), std::fabs(spec.r));
  const double u_max = largest_abs(t.u);
  Q15Scaling scaling{adrc::YFullScale{y_max > 0.0 ? 2.0 * y_max : 1.0},
                     adrc::UFullScale{u_max > 0.0 ? 2.0 * u_max : 1.0}};
  for (const auto& limit : {spec.u_min, spec.u_max}) {
    if (limit) scaling.u_full_scale = std::max(scaling.u_full_scale, std::fabs(*limit));
  }
  if (spec.u_ff) scaling.u_full_scale = std::max(scaling.u_full_scale, 2.0 * std::fabs(*spec.u_ff));
  return scaling;
}

RunResult run_closed_loop(const RunSpec& s) {
  const Family family = s.controller == ControllerKind::kPidf ? Family::kPidf : Family::kAdrc;
  const Status status = validate(s.design, adrc::Seconds{s.sample_period_s}, family);
  if (status != Status::kOk) throw design_error(status, s.design, family);
  if (!std::isfinite(s.delay_s) || s.delay_s < 0.0) throw UsageError("--delay", "allowed: a finite number >= 0 s");
  if (!std::isfinite(s.noise_sigma) || s.noise_sigma < 0.0) throw UsageError("--noise", "allowed: a finite number >= 0");
  if (s.rate_per_s && !(*s.rate_per_s > 0.0)) throw UsageError("--rate", "allowed: a finite number > 0");
  if (s.u_min && s.u_max && !(*s.u_min < *s.u_max)) {
    throw UsageError("--umin/--umax", "umin is not below umax; allowed: limits with umin < umax");
  }
  const bool order1 = s.design.order == 1;
  RunResult out;
  if (s.u_ff && !std::isfinite(*s.u_ff)) throw UsageError("--u-ff", "not a number; allowed: a finite number");
  if (s.controller == ControllerKind::kSuggested) {
    if (s.u_ff) {
      throw UsageError("--u-ff", "the suggested controller has no feed-forward input; allowed: --controller adrc, pidf or pidf-exact");
    }
    if (s.arithmetic != Arithmetic::kDouble) {
      throw UsageError("--arith", "the suggested controller runs in double only (it has no float or Q15 runtime); allowed: double");
    }
    adrc_sim::LinearController ctrl(suggested_discrete(s.design.order, s.sample_period_s));
    out.trajectory = simulate(ctrl, s, &out.y_measured);
    return out;
  }
  check_delay_compensation(s.delay_compensation, s.controller, s.arithmetic);
  switch (s.arithmetic) {
    case Arithmetic::kDouble:
      out.trajectory = order1 ? run_floating<double, 1>(s, &out.y_measured) : run_floating<double, 2>(s, &out.y_measured);
      break;
    case Arithmetic::kFloat:
      out.trajectory = order1 ? run_floating<float, 1>(s, &out.y_measured) : run_floating<float, 2>(s, &out.y_measured);
      break;
    case Arithmetic::kQ15: {
      const Q15Scaling scaling = q15_scaling_of(s);
      if (s.u_ff && !(std::fabs(*s.u_ff) < scaling.u_full_scale)) {
        throw UsageError("--u-ff", "the feed-forward lies outside the Q15 command range; allowed: |u_ff| < U (--u-scale)");
      }
      out.trajectory = order1 ? run_q15<1>(s, scaling, &out.y_measured) : run_q15<2>(s, scaling, &out.y_measured);
      out.scaling = scaling;
      break;
    }
  }
  return out;
}

Q15Scaling q15_scaling_of(const RunSpec& s) {
  Q15Scaling scaling{};
  if (s.y_full_scale && s.u_full_scale) {
    scaling = {adrc::YFullScale{*s.y_full_scale}, adrc::UFullScale{*s.u_full_scale}};
  } else {
    scaling = default_q15_scaling(s);
    if (s.y_full_scale) scaling.y_full_scale = *s.y_full_scale;
    if (s.u_full_scale) scaling.u_full_scale = *s.u_full_scale;
  }
  if (!std::isfinite(scaling.y_full_scale) || !std::isfinite(scaling.u_full_scale)) {
    throw UsageError("--y-scale/--u-scale",
                     "the double run diverges, so there is no default full scale; allowed: --y-scale and --u-scale given");
  }
  return scaling;
}

RunResult run_closed_loop_with(const RunSpec& s, ExternalController& controller) {
  ExternalAdaptor a{&controller};
  if (s.manual_until) a.automatic_from = std::max<std::size_t>(1, tick_at(s.manual_until->first, s.sample_period_s));
  RunResult out;
  out.trajectory = simulate(a, s, &out.y_measured);
  return out;
}

void write_csv(std::FILE* out, const adrc_sim::Trajectory& t, const std::vector<double>& y_measured) {
  write_csv(out, t, y_measured, std::string(), {});
}

void write_csv(std::FILE* out, const adrc_sim::Trajectory& t, const std::vector<double>& y_measured,
               const std::string& extra_header, const std::vector<std::string>& extra_cells) {
  const bool measured = !y_measured.empty();
  std::fputs(measured ? "k,t,r,y,u,y_measured" : "k,t,r,y,u", out);
  std::fputs(extra_header.c_str(), out);
  std::fputc('\n', out);
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    std::fprintf(out, "%zu,%.17g,%.17g,%.17g,%.17g", k, t.t[k], t.r[k], t.y[k], t.u[k]);
    if (measured) std::fprintf(out, ",%.17g", y_measured[k]);
    if (k < extra_cells.size()) std::fputs(extra_cells[k].c_str(), out);
    std::fputc('\n', out);
  }
}

StepMetrics step_metrics(const adrc_sim::Trajectory& t, double sample_period_s, double band) {
  StepMetrics m;
  if (t.t.empty()) return m;
  const double r = t.r.front();
  const double sign = r < 0.0 ? -1.0 : 1.0;
  const double scale = std::fabs(r) > 0.0 ? std::fabs(r) : 1.0;
  double peak = 0.0;
  std::size_t last_outside = t.t.size();  // none
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    const double e = t.y[k] - t.r[k];
    peak = std::max(peak, e * sign);
    m.iae += std::fabs(e) * sample_period_s;
    if (!(std::fabs(e) <= band * scale)) last_outside = k;
  }
  m.overshoot_pct = 100.0 * peak / scale;
  if (last_outside == t.t.size()) {
    m.settling_time_s = t.t.front();
  } else if (last_outside + 1 < t.t.size()) {
    m.settling_time_s = t.t[last_outside + 1];
  } else {
    m.settling_time_s = std::numeric_limits<double>::quiet_NaN();
  }
  return m;
}

}  // namespace adrc::tools
