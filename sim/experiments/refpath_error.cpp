// How far the PIDF's reference path is from ADRC's: for each order and g, the
// largest relative magnitude error | |Cr_pidf(jw)| / |Cr_adrc(jw)| - 1 | over
// frequency, and the largest complex relative error |Cr_pidf - Cr_adrc| / |Cr_adrc|.
// Both depend on w Tset only (and not on b0), so Tset = 1, b0 = 1; the last
// column repeats the magnitude error for Tset = 5, b0 = 4 as a check.
// Output quoted in docs/theory.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "adrc/tuning.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/state_space.hpp"

namespace {

struct Worst {
  double magnitude = 0.0;
  double w_tset_at_magnitude = 0.0;
  double complex_rel = 0.0;
};

Worst measure(const adrc::AdrcDesign& d) {
  const adrc_sim::StateSpace adrc = adrc_sim::adrc_continuous(d);
  const adrc_sim::StateSpace pidf = adrc_sim::pidf_equivalent(d);
  Worst worst;
  // w Tset from 1e-3 to 1e6: 9 decades, 2000 points per decade.
  for (double wt : adrc_sim::logspace(1e-3, 1e6, 18001)) {
    const double w = wt / d.settling_time_s;
    const adrc_sim::Complex a = adrc_sim::controller_response(adrc, w).cr;
    const adrc_sim::Complex p = adrc_sim::controller_response(pidf, w).cr;
    const double mag = std::abs(std::abs(p) / std::abs(a) - 1.0);
    if (mag > worst.magnitude) {
      worst.magnitude = mag;
      worst.w_tset_at_magnitude = wt;
    }
    worst.complex_rel = std::max(worst.complex_rel, std::abs(p - a) / std::abs(a));
  }
  return worst;
}

}  // namespace

int main() {
  std::printf("order     g   max| |Cr_pidf|/|Cr_adrc| - 1 |   at w*Tset   max|Cr_pidf - Cr_adrc|/|Cr_adrc|   (Tset 5, b0 4)\n");
  for (int order : {1, 2}) {
    for (double g : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0}) {
      const Worst w1 = measure({order, adrc::Seconds{1.0}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}});
      const Worst w5 = measure({order, adrc::Seconds{5.0}, adrc::ObserverFactor{g}, adrc::InputGain{4.0}});
      std::printf("%5d %5.1f   %28.4f   %9.3g   %33.4f   %14.4f\n", order, g, w1.magnitude, w1.w_tset_at_magnitude,
                  w1.complex_rel, w5.magnitude);
    }
  }
  // Two facts about the PIDF gains quoted next to the table: where the
  // set-point weight b crosses 1, and the range of the order-2 filter damping d.
  const auto b_minus_1 = [](int order, double g) {
    return adrc::pidf_equivalent({order, adrc::Seconds{1.0}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}}).b - 1.0;
  };
  for (int order : {1, 2}) {
    double lo = 0.01;  // b > 1 here
    double hi = 100.0; // b < 1 here
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (b_minus_1(order, mid) > 0.0 ? lo : hi) = mid;
    }
    std::printf("order %d: b = 1 at g = %.6f (b > 1 below)\n", order, 0.5 * (lo + hi));
  }
  double d_min = 10.0;
  double g_at_min = 0.0;
  for (double g : adrc_sim::logspace(1e-3, 1e3, 60001)) {
    const double d = adrc::pidf_equivalent({2, adrc::Seconds{1.0}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}}).d;
    if (d < d_min) {
      d_min = d;
      g_at_min = g;
    }
  }
  std::printf(
      "order 2 filter damping d: %.4f at g = 0.001, minimum %.4f at g = %.3f, %.4f at g = 0.5, %.4f at g = 30, %.4f at "
      "g = 1000\n",
      adrc::pidf_equivalent({2, adrc::Seconds{1.0}, adrc::ObserverFactor{1e-3}, adrc::InputGain{1.0}}).d, d_min,
      g_at_min, adrc::pidf_equivalent({2, adrc::Seconds{1.0}, adrc::ObserverFactor{0.5}, adrc::InputGain{1.0}}).d,
      adrc::pidf_equivalent({2, adrc::Seconds{1.0}, adrc::ObserverFactor{30.0}, adrc::InputGain{1.0}}).d,
      adrc::pidf_equivalent({2, adrc::Seconds{1.0}, adrc::ObserverFactor{1e3}, adrc::InputGain{1.0}}).d);
  return 0;
}
