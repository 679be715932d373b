// The paper's experiments as the closed-loop firmware runs them
// (closed_loop_target_test.cpp) and as the host checker recomputes them in
// double precision (host/closed_loop_check.cpp): one definition for both.
//
// Order 1: Tset 1 s, g 10, b0 1, plant K/(T s + 1), K = T = 1, 2 s.
// Order 2: Tset 5 s, g 10, b0 1, plant K/(T^2 s^2 + 2 D T s + 1), K = T = D = 1, 15 s.
// r = 1 from tick 0, h = 1 ms, ticks k = 0 ... duration / h (both ends), no limits.
// Q15 full scales: y twice r; u about twice the largest command of the loop
// (order 1: 4.5, order 2: 1.65, both PIDF at tick 0 or shortly after).
//
// Gain scheduling (gain_scheduling_target_test.cpp, the same checker): the
// same loops, the controller switching every 500 ms between the design and
// a faster one (order 1: Tset 1 s and 0.5 s, 2 s; order 2: Tset 5 s and
// 3 s, 6 s; at 2.5 s the order-2 Q15 PIDF used 1.78 of its 2 LSB in y,
// at 3 s 0.34): the main context publishes the other
// compile-time set when 500, 1000, ... ticks have run, the tick that takes it
// up applies it (TickLoop's on_params hook) before its step.
#pragma once

#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"
#include "adrc/units.hpp"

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
  /// Gain scheduling: every switch_period ticks (k = switch_period,
  /// 2 switch_period, ... < ticks) the controller applies the other design,
  /// `other` at the odd switches and `design` again at the even ones. 0: none.
  int switch_period = 0;
  AdrcDesign other{};  ///< the second design (the same order); switch_period > 0 only

  /// The design in force from tick k on (the schedule above).
  [[nodiscard]] constexpr const AdrcDesign& design_at(int k) const {
    return switch_period > 0 && (k / switch_period) % 2 == 1 ? other : design;
  }
  /// Whether tick k is a switch (the tick that applies the other design).
  [[nodiscard]] constexpr bool switches_at(int k) const {
    return switch_period > 0 && k > 0 && k < ticks && k % switch_period == 0;
  }
};

inline constexpr double kClosedLoopH_s = 0.001;
inline constexpr Seconds kClosedLoopH{kClosedLoopH_s};  ///< the same, as the configuration takes it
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

inline constexpr int kSwitchPeriod = 500;  ///< 500 ms at h = 1 ms
inline constexpr AdrcDesign kClosedLoopOrder1Fast{1, Seconds{0.5}, ObserverFactor{10.0}, InputGain{1.0}};
inline constexpr AdrcDesign kClosedLoopOrder2Fast{2, Seconds{3.0}, ObserverFactor{10.0}, InputGain{1.0}};

inline constexpr ClosedLoopExperiment kGainSchedulingExperiments[] = {
    {"adrc1_float_sched", Controller::kAdrc, Arithmetic::kFloat, kClosedLoopOrder1, 2001, kClosedLoopScaling1,
     kSwitchPeriod, kClosedLoopOrder1Fast},
    {"pidf1_float_sched", Controller::kPidf, Arithmetic::kFloat, kClosedLoopOrder1, 2001, kClosedLoopScaling1,
     kSwitchPeriod, kClosedLoopOrder1Fast},
    {"adrc2_float_sched", Controller::kAdrc, Arithmetic::kFloat, kClosedLoopOrder2, 6001, kClosedLoopScaling2,
     kSwitchPeriod, kClosedLoopOrder2Fast},
    {"pidf2_float_sched", Controller::kPidf, Arithmetic::kFloat, kClosedLoopOrder2, 6001, kClosedLoopScaling2,
     kSwitchPeriod, kClosedLoopOrder2Fast},
    {"adrc1_q15_sched", Controller::kAdrc, Arithmetic::kQ15, kClosedLoopOrder1, 2001, kClosedLoopScaling1,
     kSwitchPeriod, kClosedLoopOrder1Fast},
    {"pidf1_q15_sched", Controller::kPidf, Arithmetic::kQ15, kClosedLoopOrder1, 2001, kClosedLoopScaling1,
     kSwitchPeriod, kClosedLoopOrder1Fast},
    {"adrc2_q15_sched", Controller::kAdrc, Arithmetic::kQ15, kClosedLoopOrder2, 6001, kClosedLoopScaling2,
     kSwitchPeriod, kClosedLoopOrder2Fast},
    {"pidf2_q15_sched", Controller::kPidf, Arithmetic::kQ15, kClosedLoopOrder2, 6001, kClosedLoopScaling2,
     kSwitchPeriod, kClosedLoopOrder2Fast},
};
inline constexpr int kGainSchedulingExperimentCount =
    static_cast<int>(sizeof(kGainSchedulingExperiments) / sizeof(kGainSchedulingExperiments[0]));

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
