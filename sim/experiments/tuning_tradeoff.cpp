// The trade-off of the observer factor g (docs/tuning.md): on the paper's
// nominal plants (order 1: 1 / (s + 1), Tset 1 s; order 2: 1 / (s + 1)^2,
// Tset 5 s; b0 = 1), h = 1 ms, ADRC in double: the 2 % settling time of a
// unit step (adrc sim), and the delay margin, the noise gain (peak |Cy|
// above wc), Ms, the gain and phase margins (adrc check). Prints a table per
// order; with a file name, also writes the CSV that plot_tuning.py draws.
//   cmake --build build/host -j1 --target tuning_tradeoff
//   build/host/sim/experiments/tuning_tradeoff [tuning_tradeoff.csv]
#include <cmath>
#include <cstdio>

#include "adrc_tools/closed_loop_run.hpp"
#include "adrc_tools/loop_check.hpp"

int main(int argc, char** argv) {
  std::FILE* csv = argc > 1 ? std::fopen(argv[1], "w") : nullptr;
  if (argc > 1 && csv == nullptr) {
    std::fprintf(stderr, "tuning_tradeoff: cannot write %s\n", argv[1]);
    return 1;
  }
  if (csv) std::fprintf(csv, "order,g,settling_s,delay_margin_s,noise_gain,ms,gain_margin,phase_margin_deg\n");
  const double gs[] = {1, 2, 3, 5, 7, 10, 15, 20, 30, 50};
  for (int order : {1, 2}) {
    const double tset = order == 1 ? 1.0 : 5.0;
    std::printf("order %d, Tset %g s, plant 1 / (s + 1)%s, b0 = 1, h = 1 ms\n", order, tset, order == 2 ? "^2" : "");
    std::printf("| g | settling time (2 %%) | delay margin | noise gain max abs(Cy) | Ms | gain margin | phase margin |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
    for (double g : gs) {
      adrc::tools::RunSpec s;
      s.design = {order, adrc::Seconds{tset}, adrc::ObserverFactor{g}, adrc::InputGain{1.0}};
      s.sample_period_s = 1e-3;
      s.plant = adrc::tools::make_plant({order, 1.0, 1.0, 1.0});
      s.r = 1.0;
      s.duration_s = 8.0 * tset;
      const auto t = adrc::tools::run_closed_loop(s).trajectory;
      const auto metrics = adrc::tools::step_metrics(t, s.sample_period_s);
      adrc::tools::CheckRequest q;
      q.design = s.design;
      q.sample_period_s = s.sample_period_s;
      q.plant = {order, 1.0, 1.0, 1.0};
      const auto m = adrc::tools::check_loop(q).margins;
      char settling[32];
      if (std::isnan(metrics.settling_time_s)) {
        std::snprintf(settling, sizeof settling, "> %g s", s.duration_s);
      } else {
        std::snprintf(settling, sizeof settling, "%.3g s", metrics.settling_time_s);
      }
      std::printf("| %g | %s | %.3g s | %.3g | %.3g | %.3g | %.3g deg |\n", g, settling, m.delay_margin_s,
                  m.noise_gain, m.ms, m.gain_margin, m.phase_margin_deg);
      if (csv) {
        std::fprintf(csv, "%d,%g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", order, g, metrics.settling_time_s, m.delay_margin_s,
                     m.noise_gain, m.ms, m.gain_margin, m.phase_margin_deg);
      }
    }
    std::printf("\n");
  }
  if (csv) std::fclose(csv);
}
