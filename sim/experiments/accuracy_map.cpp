// The accuracy map (docs/fixed-point.md, "Accuracy measured"): every
// point of adrc_sim::accuracy_grid for the three controller families, float
// and Q15 against double. Prints CSV, one row per point and family:
//   accuracy_map          the CI grid (what tests/runtime/accuracy_map_test asserts)
//   accuracy_map --full   the figure's grid, wo h down to 1e-5 (several minutes)
// sim/experiments/accuracy_map.sh draws docs/figures/accuracy_map.png from it.
#include <cstdio>
#include <cstring>

#include "adrc_sim/accuracy_map.hpp"

int main(int argc, char** argv) {
  const bool full = argc > 1 && std::strcmp(argv[1], "--full") == 0;
  if (argc > 2 || (argc == 2 && !full)) {
    std::fprintf(stderr, "usage: accuracy_map [--full]\n");
    return 2;
  }
  std::printf("order,family,wo_h,h_s,g,b0,K,T,limited,design_status,stable,float_error_r,float_interface_r,q15_status,q15_error_lsb,"
              "interface_lsb,y_full_scale,u_full_scale\n");
  for (const adrc_sim::MapPoint& p : adrc_sim::accuracy_grid(full)) {
    for (auto f : {adrc_sim::MapFamily::kAdrc, adrc_sim::MapFamily::kPidf, adrc_sim::MapFamily::kPidfExact}) {
      const adrc_sim::MapResult m = adrc_sim::map_point(p, f);
      std::printf("%d,%s,%.3g,%.6g,%g,%g,%g,%g,%d,%s,%d,%.4g,%.4g,%s,%.4g,%.4g,%.6g,%.6g\n", p.order, adrc_sim::name_of(f),
                  p.wo_h, m.sample_period_s, p.g, p.b0_sign, p.b0_sign * p.plant_gain, p.plant_time_constant_s,
                  p.limited ? 1 : 0, adrc::to_string(m.design_status), m.stable ? 1 : 0, m.float_error, m.float_interface,
                  adrc::to_string(m.q15_status), m.q15_error_lsb, m.interface_lsb, m.scaling.y_full_scale,
                  m.scaling.u_full_scale);
      std::fflush(stdout);
    }
  }
  return 0;
}
