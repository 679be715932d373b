// How far the discretised paper PIDF (adrc::Pidf, order 1) is from the exact
// discrete PI (adrc::PidfExact1, identical to the discrete ADRC) as the
// sample period grows: the paper's nominal loop (K = T = 1, Tset = 1, g = 10),
// a unit reference step (2 s; the paper PIDF's reference path is the
// set-point-weight approximation) and a unit load step at the plant input with
// r = 0 (2 s; the measurement path alone). Prints a Markdown table quoted in
// docs/theory.md section 9.
#include <cmath>
#include <cstdio>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"

namespace {

/// Unit load step at the input of K/(T s + 1) (K = T = 1, exact ZOH), r = 0.
template <typename Ctrl>
std::vector<double> load_response(Ctrl& c, double h, std::size_t ticks) {
  const double a = std::exp(-h);
  double y = 0.0;
  std::vector<double> out;
  for (std::size_t k = 0; k < ticks; ++k) {
    out.push_back(y);
    const double u = c.step(0.0, y);
    y = a * y + (1.0 - a) * (u + 1.0);
  }
  return out;
}

/// The exact PI's measurement path with the set-point-weight reference
/// path instead of the exact one (no v feed: I integrates kid h (r - yf),
/// u = kr r - kpd yf + I), reference step r = 1 on K/(T s + 1), K = T = 1.
std::vector<double> setpoint_weight_step(const adrc::AdrcDesign& d, double h, std::size_t ticks) {
  const auto e = adrc::exact_discrete_pid<1>(d, h);
  const double a = std::exp(-h);
  double y = 0.0, yf = 0.0, integral = 0.0;
  std::vector<double> out;
  for (std::size_t k = 0; k < ticks; ++k) {
    out.push_back(y);
    yf = e.af[0][0] * yf + e.bf[0] * y;
    integral += e.ki_h * (1.0 - yf);
    const double u = e.kr * 1.0 - e.kp * yf + integral;
    y = a * y + (1.0 - a) * u;
  }
  return out;
}

}  // namespace

int main() {
  const adrc::AdrcDesign d{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const auto plant = adrc_sim::first_order_plant(1.0, 1.0);
  std::printf("| h / Tset | reference step: max abs(y_paper - y_exact) | load step: max abs(y_paper - y_exact) | max abs(y_adrc - y_exact), both | reference step, exact PI with set-point weight: max abs(y - y_exact) |\n");
  std::printf("|---|---|---|---|---|\n");
  for (double h : {1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1}) {
    const auto ticks = static_cast<std::size_t>(std::lround(2.0 / h)) + 1;
    adrc::Pidf1d paper;
    adrc::PidfExact1<double> exact;
    adrc::Adrc1d adrc;
    if (paper.configure(d, adrc::Seconds{h}) != adrc::Status::kOk ||
        exact.configure(d, adrc::Seconds{h}) != adrc::Status::kOk ||
        adrc.configure(d, adrc::Seconds{h}) != adrc::Status::kOk) {
      return 1;
    }
    const auto tp = adrc_sim::simulate_discrete(paper, plant, h, ticks, 1.0);
    const auto te = adrc_sim::simulate_discrete(exact, plant, h, ticks, 1.0);
    const auto ta = adrc_sim::simulate_discrete(adrc, plant, h, ticks, 1.0);
    adrc::Pidf1d paper_l;
    adrc::PidfExact1<double> exact_l;
    adrc::Adrc1d adrc_l;
    (void)paper_l.configure(d, adrc::Seconds{h});
    (void)exact_l.configure(d, adrc::Seconds{h});
    (void)adrc_l.configure(d, adrc::Seconds{h});
    const auto lp = load_response(paper_l, h, ticks);
    const auto le = load_response(exact_l, h, ticks);
    const auto la = load_response(adrc_l, h, ticks);
    double dy = 0, dl = 0, da = 0;
    for (std::size_t k = 0; k < ticks; ++k) {
      dy = std::fmax(dy, std::fabs(tp.y[k] - te.y[k]));
      dl = std::fmax(dl, std::fabs(lp[k] - le[k]));
      da = std::fmax(da, std::fmax(std::fabs(ta.y[k] - te.y[k]), std::fabs(la[k] - le[k])));
    }
    const auto sw = setpoint_weight_step(d, h, ticks);
    double ds = 0;
    for (std::size_t k = 0; k < ticks; ++k) ds = std::fmax(ds, std::fabs(sw[k] - te.y[k]));
    std::printf("| %g | %.3g | %.3g | %.1g | %.3g |\n", h, dy, dl, da, ds);
  }
  return 0;
}
