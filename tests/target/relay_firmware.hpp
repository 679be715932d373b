// tests/target/relay_firmware.hpp: the relay experiment of the firmware test
// (relay_tuner_target_test.cpp), shared with its host checker
// (host/relay_tuner_check.cpp) so that both run the same code: the plant
// 2 e^(-0.12 s) / (0.8 s + 1) sampled at h = 10 ms (exact ZOH, coefficients
// at compile time), at rest at u = bias, y = 0; uniform measurement noise of
// +-0.01 from a xorshift32 (integer: the same samples everywhere); the float
// tuner (RelayTuner<float>) or the Q15 one (Y = 4, U = 2) for the
// experiment, its refine() (Ms <= 1.6 on the fitted model), then
// Adrc<float, 1> handed over by apply() with the reference
// y0 + 0.5 for kTunedTicks; or, after the Q15 experiment, a Q15Adrc<1>
// designed by the tuner in float (relay_q15_coefficients) and handed over
// in Q15. Float and integers only at run time (no double: NO_SOFT_DOUBLE).
#pragma once

#include <cstdint>

#include "adrc/internal/constexpr_math.hpp"
#include "adrc/relay_tuner.hpp"

namespace adrc::relay_firmware {

inline constexpr float kH = 0.01f;
inline constexpr int kDelayTicks = 12;
inline constexpr float kA = static_cast<float>(internal::cexp(-0.01 / 0.8));
inline constexpr float kB = static_cast<float>(2.0 * (1.0 - internal::cexp(-0.01 / 0.8)));
inline constexpr float kBias = 0.5f;
inline constexpr float kYFullScale = 4.0f, kUFullScale = 2.0f;
inline constexpr int kTunedTicks = 2000;
inline constexpr float kStep = 0.5f;

/// The plant in deviation from the bias, and its dead time as a ring buffer.
struct Plant {
  float x = 0.0f;
  float buffer[kDelayTicks + 1] = {};
  int head = 0;
  std::uint32_t noise_state = 0x2545F491u;
  float measure() {
    noise_state ^= noise_state << 13;
    noise_state ^= noise_state >> 17;
    noise_state ^= noise_state << 5;
    const auto centred = static_cast<std::int32_t>(noise_state >> 8) - (1 << 23);  // -2^23 .. 2^23 - 1
    return x + 0.01f * (static_cast<float>(centred) * (1.0f / 8388608.0f));
  }
  void advance(float u) {
    buffer[head] = u - kBias;
    head = head == kDelayTicks ? 0 : head + 1;
    x = kA * x + kB * buffer[head];
  }
};

inline RelayConfig<float> config() {
  RelayConfig<float> c;
  c.sample_period_s = kH;
  c.bias = kBias;
  c.amplitude_up = 0.5f;
  c.amplitude_down = 0.3f;
  c.hysteresis = 0.03f;
  c.y_min = -1.5f;
  c.y_max = 1.5f;
  c.u_min = 0.0f;
  c.u_max = 2.0f;
  c.quiet_ticks = 50;
  c.timeout_ticks = 3000;
  return c;
}

struct Outcome {
  RelayStatus status = RelayStatus::kRunning;
  RelayResult<float> result{};
  std::int32_t experiment_ticks = 0;
  float u_handover = 0.0f;   ///< the tuner's last command
  float u_first = 0.0f;      ///< the controller's first automatic command
  float y_end = 0.0f;        ///< y at the end of the tuned run
  float max_abs_error_last_second = 0.0f;  ///< max |y - r| over the last 100 ticks
  RelayRefinement<float> refinement{};     ///< refine(): the design's Tset from the rule's
};

/// The experiment's arithmetic and the controller it hands over to.
enum class Arith { kFloat, kQ15, kQ15ToQ15 };
inline const char* name_of(Arith a) { return a == Arith::kFloat ? "float" : a == Arith::kQ15 ? "q15" : "q15-q15"; }

inline std::int16_t q15_of(float v, float full_scale) {
  const float s = v / full_scale * 32768.0f;
  return static_cast<std::int16_t>(s >= 32767.0f ? 32767 : s <= -32768.0f ? -32768 : static_cast<std::int32_t>(s < 0.0f ? s - 0.5f : s + 0.5f));
}

/// The tuned loop after the hand-over: kTunedTicks - 1 ticks at the
/// reference r, `command(y)` the controller's command in units of u; the
/// first command, y at the end and the largest |y - r| of the last 100 ticks.
template <typename Command>
void tuned_loop(Outcome& o, Plant& p, float r, Command&& command) {
  for (int k = 1; k < kTunedTicks; ++k) {
    const float y = p.measure();
    const float uk = command(y);
    if (k == 1) o.u_first = uk;
    p.advance(uk);
    o.y_end = y;
    if (k >= kTunedTicks - 100) {
      const float e = y > r ? y - r : r - y;
      if (e > o.max_abs_error_last_second) o.max_abs_error_last_second = e;
    }
  }
}

/// Runs the experiment, refine() (the Ms-bounded design, in main between
/// the experiment's last tick and the hand-over) and the tuned loop.
/// `time_step` is called around each tuner step and `time_refine` around
/// refine() (timing on the target; no-ops on the host).
template <typename Timer, typename RefineTimer>
Outcome run(Arith arith, Timer&& time_step, RefineTimer&& time_refine) {
  const bool q15 = arith != Arith::kFloat;
  Outcome o;
  Plant p;
  RelayTuner<float> tf;
  Q15RelayTuner tq;
  if (q15) (void)tq.configure(config(), kYFullScale, kUFullScale);
  else (void)tf.configure(config());
  float u = 0.0f;
  for (;;) {
    const float y = p.measure();
    if (q15) {
      const Q15 yq = Q15::from_raw(q15_of(y, kYFullScale));  // the ADC's sample: not the tuner's time
      Q15 uq{};
      time_step([&] { uq = tq.step(yq); });
      u = static_cast<float>(uq.raw()) * (kUFullScale / 32768.0f);
      o.status = tq.status();
    } else {
      time_step([&] { u = tf.step(y); });
      o.status = tf.status();
    }
    ++o.experiment_ticks;
    p.advance(u);
    if (o.status != RelayStatus::kRunning) break;
  }
  o.u_handover = u;
  if (o.status == RelayStatus::kDone) {
    time_refine([&] { o.refinement = q15 ? tq.refine() : tf.refine(); });
  }
  o.result = q15 ? tq.result() : tf.result();
  if (o.status != RelayStatus::kDone) return o;
  if (arith == Arith::kQ15ToQ15) {
    Q15Adrc<1> ctrl;
    const Q15 y_first = Q15::from_raw(q15_of(p.measure(), kYFullScale));
    if (tq.apply(ctrl, y_first) != Status::kOk) {
      o.status = RelayStatus::kNoModel;
      return o;
    }
    const float to_u = kUFullScale / 32768.0f;
    p.advance(static_cast<float>(ctrl.applied_command().raw()) * to_u);
    const float r = o.result.measurement.y0 + kStep;
    const Q15 rq = Q15::from_raw(q15_of(r, kYFullScale));
    tuned_loop(o, p, r, [&](float y) {
      return static_cast<float>(ctrl.step(rq, Q15::from_raw(q15_of(y, kYFullScale))).raw()) * to_u;
    });
    return o;
  }
  Adrc<float, 1> ctrl;
  const float y_first = p.measure();
  const Status s = q15 ? tq.apply(ctrl, y_first) : tf.apply(ctrl, y_first);
  if (s != Status::kOk) {
    o.status = RelayStatus::kNoModel;
    return o;
  }
  p.advance(ctrl.applied_command());
  const float r = o.result.measurement.y0 + kStep;
  tuned_loop(o, p, r, [&](float y) { return ctrl.step(r, y); });
  return o;
}

}  // namespace adrc::relay_firmware
