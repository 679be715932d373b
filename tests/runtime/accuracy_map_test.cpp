// The accuracy map's targets on the CI grid of
// adrc_sim::accuracy_grid: orders 1 and 2, g in {3, 5, 10, 20}, wo h from
// 1e-4 to 0.5, b0 of both signs, plants with K and T from 0.1 to 10, limits
// on and off, for the ADRC, the PIDF and the exact PIDF. On every stable
// point:
// - float within 1e-5 |r| of double, plus twice what rounding the loop's
//   signals to float alone does (measured: at most 2e-7), where the plant's
//   high-frequency gain is within 10 x of b0; within 1e-4 |r| where it is
//   100 x or 1000 x b0 (K = 10, T = 0.1: measured up to 4.8e-5 |r| at
//   wo h <= 3e-4, the controller's internal signals 100 x what y needs);
//   (The exact PIDF of order 2 reached 2.2e-5 |r| at wo h = 1e-4, g = 20,
//   before its filter's y' was summed with compensation; now 1.2e-7.)
// - every Q15 design with wo h >= 1e-3 is accepted at the documented
//   scales, every one below is refused (kQ15SampleRateTooHigh, or
//   kQ15CoefficientUnderflow where a coefficient leaves its format first);
// - an accepted Q15 design stays within 2 LSB of y of double, plus twice
//   what the Q15 interfaces' rounding alone does to the loop (the double
//   controller fed rounded r and y, its command rounded). (The order-2 ADRC
//   at g = 20, wo h = 1e-3 hunted by up to 4.0 LSB, 2.9 beyond that bound,
//   before its x1 and x2 kept 16 more fraction bits; now 0.98.)
// The figure's grid (wo h down to 1e-5) is sim/experiments/accuracy_map.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

#include "adrc_sim/accuracy_map.hpp"

namespace {

constexpr double kFloatTolerance = 1e-5;          // of |r|
constexpr double kFloatToleranceMismatched = 1e-4; // of |r|, plant gain 100 x / 1000 x b0
constexpr double kQ15ToleranceLsb = 2.0;          // of y, beyond twice the interfaces' own effect

/// The plant's high-frequency gain K / T^n against the design's b0 = +-1.
double gain_ratio(const adrc_sim::MapPoint& p) {
  return p.plant_gain / std::pow(p.plant_time_constant_s, p.order);
}

std::string describe(const adrc_sim::MapPoint& p, const adrc_sim::MapResult& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "order %d g %g wo h %g (h %.3g s) b0 %g K %g T %g %s", p.order, p.g, p.wo_h,
                m.sample_period_s, p.b0_sign, p.b0_sign * p.plant_gain, p.plant_time_constant_s,
                p.limited ? "limited" : "unlimited");
  return buf;
}

class AccuracyMap : public ::testing::TestWithParam<std::tuple<int, adrc_sim::MapFamily>> {};

TEST_P(AccuracyMap, FloatAndQ15HoldTheirTargetsOverTheGrid) {
  const int order = std::get<0>(GetParam());
  const adrc_sim::MapFamily family = std::get<1>(GetParam());
  int points = 0, stable = 0, accepted = 0;
  double worst_float = 0.0, worst_q15 = 0.0, worst_excess = -1e300, worst_float_excess = -1e300;
  for (const adrc_sim::MapPoint& p : adrc_sim::accuracy_grid(false)) {
    if (p.order != order) continue;
    ++points;
    const adrc_sim::MapResult m = adrc_sim::map_point(p, family);
    if (m.design_status != adrc::Status::kOk || !m.stable) continue;
    ++stable;
    worst_float = std::fmax(worst_float, m.float_error);
    worst_float_excess = std::fmax(worst_float_excess, m.float_error - 2.0 * m.float_interface);
    const double float_tolerance = gain_ratio(p) <= 10.0 ? kFloatTolerance : kFloatToleranceMismatched;
    EXPECT_LE(m.float_error, float_tolerance + 2.0 * m.float_interface)
        << "float " << m.float_error << " |r|, interfaces alone " << m.float_interface << ": " << describe(p, m);
    if (p.wo_h < adrc::kQ15MinObserverStep) {
      // Refused: by the floor, or sooner by a coefficient below its format (order 2 at 1e-4).
      EXPECT_TRUE(m.q15_status == adrc::Status::kQ15SampleRateTooHigh ||
                  m.q15_status == adrc::Status::kQ15CoefficientUnderflow)
          << adrc::to_string(m.q15_status) << " " << describe(p, m);
      continue;
    }
    if (m.q15_status != adrc::Status::kOk) {
      ADD_FAILURE() << "Q15 refused (" << adrc::to_string(m.q15_status) << ") " << describe(p, m);
      continue;
    }
    ++accepted;
    worst_q15 = std::fmax(worst_q15, m.q15_error_lsb);
    worst_excess = std::fmax(worst_excess, m.q15_error_lsb - 2.0 * m.interface_lsb);
    const double bound = kQ15ToleranceLsb + 2.0 * m.interface_lsb;
    EXPECT_LE(m.q15_error_lsb, bound)
        << "Q15 " << m.q15_error_lsb << " LSB, interfaces alone " << m.interface_lsb << " LSB: " << describe(p, m);
  }
  std::printf("%s order %d: %d points, %d stable, %d Q15 accepted; worst float %.3g |r| (%.3g beyond twice the "
              "interfaces' effect), worst Q15 %.3g LSB (%.3g LSB beyond twice the interfaces' effect)\n",
              adrc_sim::name_of(family), order, points, stable, accepted, worst_float, worst_float_excess, worst_q15,
              worst_excess);
  // Order 2 with plants 100 x and 1000 x off the model leaves a third stable.
  EXPECT_GE(stable, points / 4) << "the grid must exercise the arithmetic, not the stability bound";
}

std::string name_of(const ::testing::TestParamInfo<std::tuple<int, adrc_sim::MapFamily>>& info) {
  std::string family = adrc_sim::name_of(std::get<1>(info.param));
  for (char& c : family) {
    if (c == '-') c = '_';
  }
  return family + "_order" + std::to_string(std::get<0>(info.param));
}

INSTANTIATE_TEST_SUITE_P(EveryFamilyAndOrder, AccuracyMap,
                         ::testing::Combine(::testing::Values(1, 2),
                                            ::testing::Values(adrc_sim::MapFamily::kAdrc, adrc_sim::MapFamily::kPidf,
                                                              adrc_sim::MapFamily::kPidfExact)),
                         name_of);

}  // namespace
