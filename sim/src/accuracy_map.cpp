#include "adrc_sim/accuracy_map.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"

namespace adrc_sim {
namespace {

constexpr double kReference = 1.0;
constexpr double kSecondReference = -0.5;

/// The plant discretised exactly (ZOH), in fixed-size arrays: millions of
/// ticks per run at small wo h, where Eigen's dynamic vectors would dominate.
struct Plant {
  int n = 1;
  double a[2][2] = {{0, 0}, {0, 0}};
  double b[2] = {0, 0};
  double c[2] = {0, 0};
  double x[2] = {0, 0};
  [[nodiscard]] double output() const { return c[0] * x[0] + c[1] * x[1]; }
  void advance(double u) {
    const double x0 = a[0][0] * x[0] + a[0][1] * x[1] + b[0] * u;
    const double x1 = a[1][0] * x[0] + a[1][1] * x[1] + b[1] * u;
    x[0] = x0;
    x[1] = x1;
  }
};

Plant make_plant(const MapPoint& p, double h) {
  const double k = p.b0_sign * p.plant_gain;
  const StateSpace cont = p.order == 1 ? first_order_plant(k, p.plant_time_constant_s)
                                       : second_order_plant(k, p.plant_time_constant_s, 1.0);
  const StateSpace d = internal::discrete_plant(cont, h);
  Plant out;
  out.n = static_cast<int>(d.states());
  for (int i = 0; i < out.n; ++i) {
    for (int j = 0; j < out.n; ++j) out.a[i][j] = d.a(i, j);
    out.b[i] = d.b(i, 0);
    out.c[i] = d.c(0, i);
  }
  return out;
}

struct Run {
  std::vector<double> y, u;
};

/// The closed loop: `step(r, y)` returns the applied command in units of u.
template <typename Step>
Run closed_loop(const MapPoint& p, double h, std::size_t ticks, Step step) {
  Plant plant = make_plant(p, h);
  Run out;
  out.y.resize(ticks);
  out.u.resize(ticks);
  const std::size_t second = ticks * 6 / 10;
  for (std::size_t k = 0; k < ticks; ++k) {
    const double r = k < second ? kReference : kSecondReference;
    const double y = plant.output();
    const double u = step(r, y);
    out.y[k] = y;
    out.u[k] = u;
    plant.advance(u);
  }
  return out;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

double on_grid(double x, double full_scale) { return adrc::Q15::from_double(x / full_scale).to_double() * full_scale; }

template <typename T>
adrc::OutputLimits<T> limits_of(const adrc::OutputLimits<double>& l) {
  return {static_cast<T>(l.u_min), static_cast<T>(l.u_max), adrc::PerSecond{l.rate_per_s}};
}

/// The family's floating-point controller in T.
template <MapFamily F, typename T, int N>
struct Floating;
template <typename T, int N>
struct Floating<MapFamily::kAdrc, T, N> {
  adrc::Adrc<T, N> c;
  adrc::Status configure(const adrc::AdrcDesign& d, double h, const adrc::OutputLimits<double>& l) {
    return c.configure(d, adrc::Seconds{h}, limits_of<T>(l));
  }
};
template <typename T, int N>
struct Floating<MapFamily::kPidf, T, N> {
  adrc::Pidf<T, N> c;
  adrc::Status configure(const adrc::AdrcDesign& d, double h, const adrc::OutputLimits<double>& l) {
    adrc::PidfOptions<T> o;
    o.limits = limits_of<T>(l);
    return c.configure(d, adrc::Seconds{h}, o);
  }
};
template <typename T, int N>
struct Floating<MapFamily::kPidfExact, T, N> {
  adrc::PidfExact<T, N> c;
  adrc::Status configure(const adrc::AdrcDesign& d, double h, const adrc::OutputLimits<double>& l) {
    return c.configure(d, adrc::Seconds{h}, limits_of<T>(l));
  }
};

/// The family's Q15 design for the scaling.
template <MapFamily F, int N>
auto q15_design(const adrc::AdrcDesign& d, double h, const adrc::Q15Scaling& s, const adrc::OutputLimits<double>& l) {
  if constexpr (F == MapFamily::kAdrc)
    return adrc::design_q15_adrc<N>(d, adrc::Seconds{h}, s, l);
  else if constexpr (F == MapFamily::kPidf)
    return adrc::design_q15_pidf<N>(d, adrc::Seconds{h}, s, l);
  else
    return adrc::design_q15_pidf_exact<N>(d, adrc::Seconds{h}, s, l);
}
/// The family's Q15 controller of precision P.
template <MapFamily F, int N, adrc::Q15Precision P>
auto q15_controller() {
  if constexpr (F == MapFamily::kAdrc) return adrc::Q15Adrc<N, P>{};
  else if constexpr (F == MapFamily::kPidf) return adrc::Q15Pidf<N, P>{};
  else return adrc::Q15PidfExact<N, P>{};
}

/// What the loop's signals are rounded to around a double controller: nothing,
/// Q15 (r and y in, u out: a Q15 controller's interfaces) or float (the same
/// for a float controller).
enum class Rounding { kNone, kQ15, kFloat };

template <MapFamily F, typename T, int N>
Run run_floating(const MapPoint& p, const MapResult& m, const adrc::OutputLimits<double>& lim,
                 Rounding rounding = Rounding::kNone) {
  Floating<F, T, N> f;
  if (f.configure(m.design, m.sample_period_s, lim) != adrc::Status::kOk) return {};
  const adrc::Q15Scaling s = m.scaling;
  const auto round = [&](double x, double full_scale) {
    if (rounding == Rounding::kQ15) return on_grid(x, full_scale);
    if (rounding == Rounding::kFloat) return static_cast<double>(static_cast<float>(x));
    return x;
  };
  return closed_loop(p, m.sample_period_s, m.ticks, [&](double r, double y) {
    r = round(r, s.y_full_scale);
    y = round(y, s.y_full_scale);
    return round(static_cast<double>(f.c.step(static_cast<T>(r), static_cast<T>(y))), s.u_full_scale);
  });
}

template <MapFamily F, int N>
MapResult run_point(const MapPoint& p, MapResult m) {
  adrc::OutputLimits<double> lim;
  if (p.limited) {
    const double u_ss = std::fabs(kReference / p.plant_gain);
    lim.u_min = -1.3 * u_ss;
    lim.u_max = 1.3 * u_ss;
  }
  const Run ref = run_floating<F, double, N>(p, m, lim);
  if (ref.y.empty()) return m;
  const double y_max = std::max(max_abs(ref.y), std::fabs(kReference));
  const double settle = std::fabs(ref.y.back() - kSecondReference);
  m.stable = std::isfinite(y_max) && y_max <= 5.0 * std::fabs(kReference) && settle <= 0.02 * std::fabs(kReference);
  if (!m.stable) return m;

  const Run single = run_floating<F, float, N>(p, m, lim);
  m.float_error = max_abs_diff(single.y, ref.y) / std::fabs(kReference);
  m.float_interface = max_abs_diff(run_floating<F, double, N>(p, m, lim, Rounding::kFloat).y, ref.y) /
                      std::fabs(kReference);

  m.scaling = {adrc::YFullScale{2.0 * y_max}, adrc::UFullScale{2.0 * max_abs(ref.u)}};
  if (p.limited) m.scaling.u_full_scale = std::max(m.scaling.u_full_scale, lim.u_max);
  const auto design = q15_design<F, N>(m.design, m.sample_period_s, m.scaling, lim);
  m.q15_status = design.status;
  if (design.status != adrc::Status::kOk) return m;
  const adrc::Q15Scaling s = m.scaling;
  Run fixed;
  bool configured = false;
  adrc::with_q15_precision(design.coefficients.precision, [&](auto precision) {  // the precision the set needs
    auto q = q15_controller<F, N, precision.value>();
    configured = q.configure(design) == adrc::Status::kOk;
    if (!configured) return;
    fixed = closed_loop(p, m.sample_period_s, m.ticks, [&](double r, double y) {
      const adrc::Q15 rq = adrc::Q15::from_double(r / s.y_full_scale);
      const adrc::Q15 yq = adrc::Q15::from_double(y / s.y_full_scale);
      return q.step(rq, yq).to_double() * s.u_full_scale;
    });
  });
  if (!configured) return m;
  const double lsb = s.y_full_scale / 32768.0;
  m.q15_error_lsb = max_abs_diff(fixed.y, ref.y) / lsb;
  const Run rounded = run_floating<F, double, N>(p, m, lim, Rounding::kQ15);
  m.interface_lsb = max_abs_diff(rounded.y, ref.y) / lsb;
  return m;
}

template <int N>
MapResult run_family(const MapPoint& p, MapFamily f, const MapResult& m) {
  switch (f) {
    case MapFamily::kAdrc: return run_point<MapFamily::kAdrc, N>(p, m);
    case MapFamily::kPidf: return run_point<MapFamily::kPidf, N>(p, m);
    case MapFamily::kPidfExact: break;
  }
  return run_point<MapFamily::kPidfExact, N>(p, m);
}

}  // namespace

const char* name_of(MapFamily family) {
  switch (family) {
    case MapFamily::kAdrc: return "adrc";
    case MapFamily::kPidf: return "pidf";
    case MapFamily::kPidfExact: break;
  }
  return "pidf-exact";
}

std::vector<MapPoint> accuracy_grid(bool full) {
  std::vector<MapPoint> out;
  const std::vector<double> wo_h = full ? std::vector<double>{1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3,
                                                              1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1.0}
                                        : std::vector<double>{1e-4, 3e-4, 1e-3, 1e-2, 0.1, 0.5};
  struct Combo {
    double sign, k, t;
    bool limited;
  };
  // Every value of each factor, both signs and both limit settings with each
  // (a full factorial of plants, signs and limits is 36 runs per point: the
  // figure's wo h = 1e-5 alone would take an hour).
  const std::vector<Combo> combos = {{1.0, 1.0, 1.0, false},  {-1.0, 1.0, 1.0, true},  {1.0, 0.1, 10.0, true},
                                     {-1.0, 10.0, 0.1, false}, {1.0, 10.0, 10.0, false}, {-1.0, 0.1, 0.1, true}};
  for (int order : {1, 2}) {
    for (double g : {3.0, 5.0, 10.0, 20.0}) {
      for (double x : wo_h) {
        for (const Combo& c : combos) out.push_back({order, x, g, c.sign, c.k, c.t, c.limited});
      }
    }
  }
  return out;
}

MapResult map_point(const MapPoint& p, MapFamily family) {
  MapResult m;
  m.design = p.order == 1
                 ? adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{p.g}, adrc::InputGain{p.b0_sign}}
                 : adrc::AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{p.g}, adrc::InputGain{p.b0_sign}};
  const double wo = adrc::adrc_gains(m.design).wo_rad_s;
  m.sample_period_s = p.wo_h / wo;
  const double duration_s = p.order == 1 ? 4.0 : 20.0;
  m.ticks = static_cast<std::size_t>(std::lround(duration_s / m.sample_period_s)) + 1;
  m.design_status = adrc::validate(m.design, adrc::Seconds{m.sample_period_s});
  if (m.design_status != adrc::Status::kOk) return m;
  return p.order == 1 ? run_family<1>(p, family, m) : run_family<2>(p, family, m);
}

}  // namespace adrc_sim
