// adrc_sim/accuracy_map.hpp: one point of the accuracy map
// (docs/fixed-point.md "Accuracy measured"): a closed-loop step run with a
// runtime controller in double, float and Q15 on the same plant, and how far
// float and Q15 are from double.
//
// The design is the paper's of the point's order (order 1: Tset 1 s; order 2:
// Tset 5 s) with the point's observer factor g and b0 = +-1; the sample
// period is h = (wo h) / wo. The plant K / (T s + 1) or K / (T s + 1)^2 has
// the sign of b0. r = 1 from k = 0, then r = -0.5 from 60 % of the run.
// Limited points clamp the command at 1.3 x the steady-state command |r / K|.
// Q15 uses the documented scaling rule: Y twice the largest |y| or |r| of the
// double run, U twice its largest |u| and at least the limits.
#pragma once

#include <vector>

#include "adrc/q15_design.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"

namespace adrc_sim {

enum class MapFamily { kAdrc, kPidf, kPidfExact };
[[nodiscard]] const char* name_of(MapFamily family);

struct MapPoint {
  int order = 1;
  double wo_h = 1e-2;           ///< observer bandwidth times sample period
  double g = 10.0;              ///< observer factor wo / wc
  double b0_sign = 1.0;         ///< +1 or -1: the design's b0 and the plant's sign
  double plant_gain = 1.0;      ///< |K|
  double plant_time_constant_s = 1.0;
  bool limited = false;
};

struct MapResult {
  adrc::AdrcDesign design;
  double sample_period_s = 0.0;
  std::size_t ticks = 0;
  adrc::Status design_status = adrc::Status::kOk;  ///< validate(design, h): the point exists
  bool stable = false;           ///< the double loop stays within 5 |r| and settles to r
  double float_error = 0.0;      ///< max |y_float - y_double| / |r|
  double float_interface = 0.0;  ///< the same for the double controller with r, y and u rounded to float:
                                 ///< what a float controller's interfaces alone do to this loop
  adrc::Status q15_status = adrc::Status::kOk;     ///< the Q15 design function's answer
  double q15_error_lsb = 0.0;    ///< max |y_q15 - y_double| in LSB of y (accepted designs)
  double interface_lsb = 0.0;    ///< the same for the double controller fed Q15-rounded r, y and giving a
                                 ///< Q15-rounded u: what the Q15 interfaces alone do to this loop
  adrc::Q15Scaling scaling;
};

/// The grid: orders 1 and 2, g in {3, 5, 10, 20}, b0 of both signs, plants
/// with K and T from 0.1 to 10, limits on and off: per order, g and wo h six
/// plant/sign/limit combinations that cover every value of each factor. The
/// CI grid (`full` false) takes wo h in {1e-4, 3e-4, 1e-3, 1e-2, 0.1, 0.5},
/// the figure's (`full` true) 16 values from 1e-5 to 1.
[[nodiscard]] std::vector<MapPoint> accuracy_grid(bool full);

/// Runs the point for one controller family.
[[nodiscard]] MapResult map_point(const MapPoint& point, MapFamily family);

}  // namespace adrc_sim
