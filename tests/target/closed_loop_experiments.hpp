// The paper's experiments as the closed-loop firmware runs them
// (closed_loop_target_test.cpp) and as the host checker recomputes them in
// double precision (host/closed_loop_check.cpp): one definition for both.
//
// Order 1: Tset 1 s, g 10, b0 1, plant K/(T s + 1), K = T = 1, 2 s.
// Order 2: Tset 5 s, g 10, b0 1, plant K/(T^2 s^2 + 2 D T s + 1), K = T = D = 1, 15 s.
// r = 1 from tick 0, h = 1 ms, ticks k = 0 ... duration / h (both ends), no limits.
// Q15 full scales: y twice r; u about twice the largest command of the loop
// (order 1: 4.5, order 2: 1.65, both PIDF at tick 0 or shortly after).
#pragma once

#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"

namespace adrc::target_test {

enum class Controller { kAdrc, kPidf };
enum class Arithmetic { kFloat, kQ15 };

struct ClosedLoopExperiment {
  const char* name;  ///< "adrc1_float": also the prefix of its output lines
  Controller controller;
  Arithmetic arithmetic;
  AdrcDesign design;  ///< its order is the plant's
  int ticks;          ///< k = 0 ... ticks - 1
  Q15Scaling scaling; ///< Q15 only
};

inline constexpr double kClosedLoopH_s = 0.001;
inline constexpr double kClosedLoopR = 1.0;
inline constexpr int kClosedLoopDecimation = 10;  ///< every 10th tick is printed
inline constexpr AdrcDesign kClosedLoopOrder1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
inline constexpr AdrcDesign kClosedLoopOrder2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
inline constexpr Q15Scaling kClosedLoopScaling1{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}};
inline constexpr Q15Scaling kClosedLoopScaling2{adrc::YFullScale{2.0}, adrc::UFullScale{4.0}};

inline constexpr ClosedLoopExperiment kClosedLoopExperiments[] = {
    {"adrc1_float", Controller::kAdrc, Arithmetic::kFloat, kClosedLoopOrder1, 2001, kClosedLoopScaling1},
    {"pidf1_float", Controller::kPidf, Arithmetic::kFloat, kClosedLoopOrder1, 2001, kClosedLoopScaling1},
    {"adrc2_float", Controller::kAdrc, Arithmetic::kFloat, kClosedLoopOrder2, 15001, kClosedLoopScaling2},
    {"pidf2_float", Controller::kPidf, Arithmetic::kFloat, kClosedLoopOrder2, 15001, kClosedLoopScaling2},
    {"adrc1_q15", Controller::kAdrc, Arithmetic::kQ15, kClosedLoopOrder1, 2001, kClosedLoopScaling1},
    {"pidf1_q15", Controller::kPidf, Arithmetic::kQ15, kClosedLoopOrder1, 2001, kClosedLoopScaling1},
    {"adrc2_q15", Controller::kAdrc, Arithmetic::kQ15, kClosedLoopOrder2, 15001, kClosedLoopScaling2},
    {"pidf2_q15", Controller::kPidf, Arithmetic::kQ15, kClosedLoopOrder2, 15001, kClosedLoopScaling2},
};
inline constexpr int kClosedLoopExperimentCount =
    static_cast<int>(sizeof(kClosedLoopExperiments) / sizeof(kClosedLoopExperiments[0]));

/// Tolerances of the comparison with the double-precision reference
/// (docs/controllers.md, docs/fixed-point.md): float 1e-4 |r| in y,
/// Q15 2 LSB of y at the full scale Y.
[[nodiscard]] constexpr double closed_loop_y_tolerance(const ClosedLoopExperiment& e) {
  return e.arithmetic == Arithmetic::kFloat ? 1e-4 * kClosedLoopR : 2.0 * e.scaling.y_full_scale / 32768.0;
}

/// The core clock of the real chip each build stands for, for the CPU load:
/// STM32F405 at 168 MHz (m4f), RP2040 at 125 MHz (m0plus), STM32F103 at
/// 72 MHz (m3), STM32H743 at 480 MHz (m7), RP2350 at 150 MHz (m33), ESP32-C3
/// at 160 MHz (rv32).
inline constexpr double kStm32f405ClockHz = 168e6;
inline constexpr double kRp2040ClockHz = 125e6;
inline constexpr double kStm32f103ClockHz = 72e6;
inline constexpr double kStm32h743ClockHz = 480e6;
inline constexpr double kRp2350ClockHz = 150e6;
inline constexpr double kEsp32c3ClockHz = 160e6;

}  // namespace adrc::target_test
