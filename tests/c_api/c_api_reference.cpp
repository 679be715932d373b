// tests/c_api/c_api_reference.cpp: the scenario's controllers through the C++
// API (c_api_reference.h), built from the scenario's numbers independently of
// the C API's conversions.
#include "c_api_reference.h"

#include <limits>
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"

namespace {

using adrc::Q15;

adrc::AdrcDesign design_a(int n) {
  return {n, adrc::Seconds{SCN_TSETTLE_A(n)}, adrc::ObserverFactor{SCN_G}, adrc::InputGain{SCN_B0(n)}};
}
adrc::AdrcDesign design_b(int n) {
  return {n, adrc::Seconds{SCN_TSETTLE_B(n)}, adrc::ObserverFactor{SCN_G}, adrc::InputGain{SCN_B0(n)}};
}
adrc::PidfGains gains(int n) {
  adrc::PidfGains g;
  g.kp = SCN_KP(n);
  g.ki = SCN_KI(n);
  g.kd = SCN_KD(n);
  g.tf_s = SCN_TF(n);
  g.d = SCN_D(n);
  g.b = SCN_BW;
  return g;
}
constexpr float kInf = std::numeric_limits<float>::infinity();
adrc::OutputLimits<float> limits_a_f() {
  return {-static_cast<float>(SCN_UMAX_A), static_cast<float>(SCN_UMAX_A),
          adrc::PerSecond{std::numeric_limits<double>::infinity()}};
}
adrc::OutputLimits<float> limits_b_f() {
  return {-static_cast<float>(SCN_UMAX_B), static_cast<float>(SCN_UMAX_B), adrc::PerSecond{SCN_RATE_B}};
}
adrc::OutputLimits<double> limits_a_d() {
  return {-SCN_UMAX_A, SCN_UMAX_A, adrc::PerSecond{static_cast<double>(kInf)}};
}
adrc::OutputLimits<double> limits_b_d() { return {-SCN_UMAX_B, SCN_UMAX_B, adrc::PerSecond{SCN_RATE_B}}; }
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{SCN_Y_FS}, adrc::UFullScale{SCN_U_FS}};

adrc::Adrc1f adrc1f;
adrc::Adrc2f adrc2f;
adrc::Pidf1f pidf1f;
adrc::Pidf2f pidf2f;
adrc::Q15Adrc<1> q15adrc1;
adrc::Q15Adrc<2> q15adrc2;
adrc::Q15Pidf<1> q15pidf1;
adrc::Q15Pidf<2> q15pidf2;

template <typename T>
int init_float_adrc(T& c) {
  return static_cast<int>(c.configure(T::design(design_a(T::kOrder), adrc::Seconds{SCN_H}, limits_a_f())));
}
template <typename T>
int init_float_pidf(T& c, int from_gains) {
  adrc::PidfOptions<float> o;
  o.limits = limits_a_f();
  const int n = T::kOrder;
  return static_cast<int>(from_gains != 0 ? c.configure(T::design(gains(n), adrc::Seconds{SCN_H}, o))
                                          : c.configure(T::design(design_a(n), adrc::Seconds{SCN_H}, o)));
}

float bits_of(Q15 q) { return static_cast<float>(q.raw()); }
Q15 q15_of(float raw) { return Q15::from_raw(static_cast<std::int16_t>(raw)); }

template <typename T>
float step_float(T& c, float r, float y, int ff, float u_ff) {
  return ff != 0 ? c.step(r, y, u_ff) : c.step(r, y);
}
template <typename T>
float step_q15(T& c, float r, float y, int ff, float u_ff) {
  return bits_of(ff != 0 ? c.step(q15_of(r), q15_of(y), q15_of(u_ff)) : c.step(q15_of(r), q15_of(y)));
}

template <typename T>
int event_float(T& c, int event, float arg) {
  switch (event) {
    case C_API_EV_LIMITS: return static_cast<int>(c.set_limits(limits_b_f()));
    case C_API_EV_MANUAL: c.set_manual(arg); return 0;
    case C_API_EV_AUTOMATIC: c.set_automatic(); return 0;
    case C_API_EV_RETUNE:
      if constexpr (std::is_same_v<T, adrc::Adrc1f> || std::is_same_v<T, adrc::Adrc2f>) {
        return static_cast<int>(c.apply(T::design(design_b(T::kOrder), adrc::Seconds{SCN_H}, limits_b_f())));
      } else {
        adrc::PidfOptions<float> o;
        o.limits = limits_b_f();
        return static_cast<int>(c.apply(T::design(design_b(T::kOrder), adrc::Seconds{SCN_H}, o)));
      }
    case C_API_EV_APPLIED: c.set_applied_command(arg); return 0;
    case C_API_EV_CLEAR: c.clear_fault(); return 0;
    default: return -1;
  }
}
template <int N, typename T>
int event_q15(T& c, int event, float arg) {
  switch (event) {
    case C_API_EV_LIMITS:
      return static_cast<int>(c.set_limits(adrc::design_q15_limits(limits_b_d(), kScaling, adrc::Seconds{SCN_H})));
    case C_API_EV_MANUAL: c.set_manual(q15_of(arg)); return 0;
    case C_API_EV_AUTOMATIC: c.set_automatic(); return 0;
    case C_API_EV_RETUNE:
      return static_cast<int>(c.apply(T::design(design_b(N), adrc::Seconds{SCN_H}, kScaling, limits_b_d())));
    case C_API_EV_APPLIED: c.set_applied_command(q15_of(arg)); return 0;
    case C_API_EV_CLEAR: c.clear_saturation(); return 0;
    default: return -1;
  }
}
template <typename T>
int flags_of(const T& c, bool flag) {
  return (flag ? 1 : 0) | (c.mode() == adrc::Mode::kManual ? 2 : 0);
}

}  // namespace

extern "C" {

int c_api_ref_init(int kind, int from_gains) {
  switch (kind) {
    case C_API_ADRC1F: return init_float_adrc(adrc1f);
    case C_API_ADRC2F: return init_float_adrc(adrc2f);
    case C_API_PIDF1F: return init_float_pidf(pidf1f, from_gains);
    case C_API_PIDF2F: return init_float_pidf(pidf2f, from_gains);
    case C_API_Q15ADRC1:
      return static_cast<int>(
          q15adrc1.configure(adrc::Q15Adrc<1>::design(design_a(1), adrc::Seconds{SCN_H}, kScaling, limits_a_d())));
    case C_API_Q15ADRC2:
      return static_cast<int>(
          q15adrc2.configure(adrc::Q15Adrc<2>::design(design_a(2), adrc::Seconds{SCN_H}, kScaling, limits_a_d())));
    case C_API_Q15PIDF1:
      return static_cast<int>(from_gains != 0 ? q15pidf1.configure(adrc::Q15Pidf<1>::design(
                                                    gains(1), adrc::Seconds{SCN_H}, kScaling, limits_a_d()))
                                              : q15pidf1.configure(adrc::Q15Pidf<1>::design(
                                                    design_a(1), adrc::Seconds{SCN_H}, kScaling, limits_a_d())));
    case C_API_Q15PIDF2:
      return static_cast<int>(from_gains != 0 ? q15pidf2.configure(adrc::Q15Pidf<2>::design(
                                                    gains(2), adrc::Seconds{SCN_H}, kScaling, limits_a_d()))
                                              : q15pidf2.configure(adrc::Q15Pidf<2>::design(
                                                    design_a(2), adrc::Seconds{SCN_H}, kScaling, limits_a_d())));
    default: return -1;
  }
}

float c_api_ref_step(int kind, float r, float y, int with_ff, float u_ff) {
  switch (kind) {
    case C_API_ADRC1F: return step_float(adrc1f, r, y, with_ff, u_ff);
    case C_API_ADRC2F: return step_float(adrc2f, r, y, with_ff, u_ff);
    case C_API_PIDF1F: return step_float(pidf1f, r, y, with_ff, u_ff);
    case C_API_PIDF2F: return step_float(pidf2f, r, y, with_ff, u_ff);
    case C_API_Q15ADRC1: return step_q15(q15adrc1, r, y, with_ff, u_ff);
    case C_API_Q15ADRC2: return step_q15(q15adrc2, r, y, with_ff, u_ff);
    case C_API_Q15PIDF1: return step_q15(q15pidf1, r, y, with_ff, u_ff);
    case C_API_Q15PIDF2: return step_q15(q15pidf2, r, y, with_ff, u_ff);
    default: return 0.0f;
  }
}

int c_api_ref_event(int kind, int event, float arg) {
  switch (kind) {
    case C_API_ADRC1F: return event_float(adrc1f, event, arg);
    case C_API_ADRC2F: return event_float(adrc2f, event, arg);
    case C_API_PIDF1F: return event_float(pidf1f, event, arg);
    case C_API_PIDF2F: return event_float(pidf2f, event, arg);
    case C_API_Q15ADRC1: return event_q15<1>(q15adrc1, event, arg);
    case C_API_Q15ADRC2: return event_q15<2>(q15adrc2, event, arg);
    case C_API_Q15PIDF1: return event_q15<1>(q15pidf1, event, arg);
    case C_API_Q15PIDF2: return event_q15<2>(q15pidf2, event, arg);
    default: return -1;
  }
}

int c_api_ref_flags(int kind) {
  switch (kind) {
    case C_API_ADRC1F: return flags_of(adrc1f, adrc1f.fault());
    case C_API_ADRC2F: return flags_of(adrc2f, adrc2f.fault());
    case C_API_PIDF1F: return flags_of(pidf1f, pidf1f.fault());
    case C_API_PIDF2F: return flags_of(pidf2f, pidf2f.fault());
    case C_API_Q15ADRC1: return flags_of(q15adrc1, q15adrc1.saturated());
    case C_API_Q15ADRC2: return flags_of(q15adrc2, q15adrc2.saturated());
    case C_API_Q15PIDF1: return flags_of(q15pidf1, q15pidf1.saturated());
    case C_API_Q15PIDF2: return flags_of(q15pidf2, q15pidf2.saturated());
    default: return -1;
  }
}

const char* c_api_ref_status_string(int code) { return adrc::to_string(static_cast<adrc::Status>(code)); }

}  // extern "C"
