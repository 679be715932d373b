// The sample-period bound with margins (docs/theory.md, section 5): for each
// family (ADRC and PidfExact share one loop; Pidf), order, latency and
// observer factor g, the largest x = wc h for which the loop on the model
// plant (y^(n) = b0 u, b0 exact) keeps a gain margin >= 2 and a phase margin
// >= 30 deg for every sample period up to it. Prints one row per g; the core's
// table in include/adrc/tuning.hpp is this program's output, rounded down.
//   cmake --build build/host -j1 --target sample_period_margins
//   build/host/sim/experiments/sample_period_margins            (all rows, about 10 min)
//   build/host/sim/experiments/sample_period_margins pidf 2 1   (one family, order, latency)
#include <cmath>
#include <cstdio>
#include <string>

#include "adrc_sim/controllers.hpp"
#include "adrc_sim/margins.hpp"
#include "adrc_sim/plants.hpp"

namespace {

struct Check {
  bool ok;
  adrc_sim::LoopMargins m;
};

Check margins_at(int order, double g, double x, bool pidf, int latency) {
  const double tset = 1.0;
  const adrc::AdrcDesign d{order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}};
  const double wc = (order == 1 ? 4.0 : 6.0) / tset;
  const double h = x / wc;
  const auto ctrl = pidf ? adrc_sim::pidf_discrete(d, h) : adrc_sim::adrc_discrete(d, h);
  const auto m = adrc_sim::loop_margins(ctrl, adrc_sim::integrator_chain(order, 1.0), latency * h, wc, false);
  return {m.stable && m.gain_margin >= 2.0 && m.gain_margin_low <= 0.5 && m.phase_margin_deg >= 30.0, m};
}

/// Largest x with the margins for every x' <= x: a scan from small x, then bisection.
double bound(int order, double g, bool pidf, int latency) {
  double lo = 1e-4;
  if (!margins_at(order, g, lo, pidf, latency).ok) return 0.0;
  double hi = lo;
  const double x_max = 10.0 / g * (1.0 - 1e-12);  // wo h <= 10
  while (hi < x_max) {
    const double next = std::fmin(hi * 1.2, x_max);
    if (!margins_at(order, g, next, pidf, latency).ok) { hi = next; break; }
    lo = next;
    hi = next;
    if (next == x_max) return x_max;
  }
  for (int i = 0; i < 24; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (margins_at(order, g, mid, pidf, latency).ok) lo = mid; else hi = mid;
  }
  return lo;
}

}  // namespace

int main(int argc, char** argv) {
  // Optional: family (adrc|pidf), order and latency of one row, e.g. `pidf 2 1`.
  const std::string only = argc == 4 ? std::string(argv[1]) + argv[2] + argv[3] : std::string();
  // The g nodes of the core's table (include/adrc/tuning.hpp, kBoundNodes).
  const double gs[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.75, 2, 2.5,
                      3, 4, 5, 7, 10, 15, 20, 30, 50, 70, 100, 150, 200, 300, 500};
  std::printf("family      order latency      g   max wc*h   max wo*h   GM at bound  PM at bound  GM_low  midpoint in 1/g: true / interpolated\n");
  for (int pidf = 0; pidf < 2; ++pidf) {
    for (int order = 1; order <= 2; ++order) {
      for (int latency = 0; latency <= 1; ++latency) {
        if (!only.empty() && only != std::string(pidf ? "pidf" : "adrc") + std::to_string(order) + std::to_string(latency)) {
          continue;
        }
        double prev_g = 0.0, prev_x = 0.0;
        for (double g : gs) {
          const double x = bound(order, g, pidf != 0, latency);
          const Check c = margins_at(order, g, x, pidf != 0, latency);
          double ratio = 1.0;
          if (prev_g > 0.0) {  // between this node and the last: the interpolation against the truth
            // The core interpolates linearly in 1/g; its midpoint in 1/g:
            const double gm = 2.0 / (1.0 / prev_g + 1.0 / g);
            ratio = bound(order, gm, pidf != 0, latency) / (0.5 * (prev_x + x));
          }
          std::printf("%-11s %5d %7d %6g %10.6f %10.6f %12.4f %12.3f %7.4f %8.4f\n", pidf ? "pidf" : "adrc/exact", order,
                      latency, g, x, x * g, c.m.gain_margin, c.m.phase_margin_deg, c.m.gain_margin_low, ratio);
          std::fflush(stdout);
          prev_g = g;
          prev_x = x;
        }
      }
    }
  }
}
