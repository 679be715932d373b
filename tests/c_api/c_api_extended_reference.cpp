// tests/c_api/c_api_extended_reference.cpp: the extended-precision test's
// controllers through the C++ API (c_api_extended.h), built from the test's
// numbers independently of the C API's conversions.
#include <cstdint>
#include <limits>
#include <type_traits>

#include "adrc/q15_controllers.hpp"
#include "c_api_extended.h"

namespace {

using adrc::Q15;
using adrc::Q15Precision;
constexpr Q15Precision kX = Q15Precision::kExtended;

adrc::AdrcDesign design(int kind, double tsettle) {
  return {CX_ORDER(kind), adrc::Seconds{tsettle}, adrc::ObserverFactor{CX_G}, adrc::InputGain{CX_B0}};
}
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{CX_Y_FS}, adrc::UFullScale{CX_U_FS}};
adrc::OutputLimits<double> limits_a() {
  return {-CX_UMAX_A, CX_UMAX_A, adrc::PerSecond{std::numeric_limits<double>::infinity()}};
}
adrc::OutputLimits<double> limits_b() { return {-CX_UMAX_B, CX_UMAX_B, adrc::PerSecond{CX_RATE_B}}; }
adrc::OutputLimits<double> limits_l(int kind) {
  return {-CX_UMAX_L(kind), CX_UMAX_L(kind), adrc::PerSecond{CX_RATE_L}};
}

adrc::Q15Adrc<1, kX> adrc1x;
adrc::Q15Adrc<2, kX> adrc2x;
adrc::Q15Pidf<1, kX> pidf1x;
adrc::Q15Pidf<2, kX> pidf2x;

/// The design of `kind` with Tset `tsettle` and `limits`.
template <typename T>
auto make_set(int kind, double tsettle, const adrc::OutputLimits<double>& limits) {
  return T::design(design(kind, tsettle), adrc::Seconds{CX_H(kind)}, kScaling, limits);  // PIDF: kTracking
}

template <typename T>
int init(T& c, int kind) {
  return static_cast<int>(c.configure(make_set<T>(kind, CX_TSETTLE_A(kind), limits_a())));
}
template <typename T>
int step(T& c, int r, int y, int ff, int u_ff) {
  const auto q = [](int v) { return Q15::from_raw(static_cast<std::int16_t>(v)); };
  return (ff != 0 ? c.step(q(r), q(y), q(u_ff)) : c.step(q(r), q(y))).raw();
}
template <typename T>
int event(T& c, int kind, int ev, int arg) {
  const Q15 a = Q15::from_raw(static_cast<std::int16_t>(arg));
  switch (ev) {
    case CX_EV_LIMITS:
      return static_cast<int>(
          c.set_limits(adrc::design_q15_limits(limits_l(kind), kScaling, adrc::Seconds{CX_H(kind)})));
    case CX_EV_MANUAL:
      c.set_manual(a);
      return 0;
    case CX_EV_AUTOMATIC:
      c.set_automatic();
      return 0;
    case CX_EV_APPLY:
      return static_cast<int>(c.apply(make_set<T>(kind, CX_TSETTLE_B(kind), limits_b())));
    case CX_EV_APPLIED:
      c.set_applied_command(a);
      return 0;
    case CX_EV_CLEAR:
      c.clear_saturation();
      return 0;
    default:
      return -1;
  }
}
template <typename T>
int flags(const T& c) {
  return (c.saturated() ? 1 : 0) | (c.mode() == adrc::Mode::kManual ? 2 : 0);
}

/// Calls f with the C++ controller of `kind`.
template <typename F>
int with(int kind, F&& f) {
  switch (kind) {
    case CX_ADRC1X:
      return f(adrc1x);
    case CX_ADRC2X:
      return f(adrc2x);
    case CX_PIDF1X:
      return f(pidf1x);
    default:
      return f(pidf2x);
  }
}

}  // namespace

extern "C" {

int cx_ref_init(int kind) {
  return with(kind, [&](auto& c) { return init(c, kind); });
}
int cx_ref_step(int kind, int r, int y, int with_ff, int u_ff) {
  return with(kind, [&](auto& c) { return step(c, r, y, with_ff, u_ff); });
}
int cx_ref_event(int kind, int ev, int arg) {
  return with(kind, [&](auto& c) { return event(c, kind, ev, arg); });
}
int cx_ref_flags(int kind) {
  return with(kind, [&](auto& c) { return flags(c); });
}
int cx_ref_applied_command(int kind) {
  return with(kind, [&](auto& c) { return static_cast<int>(c.applied_command().raw()); });
}
int cx_ref_u_min(int kind) {
  return with(kind, [&](auto& c) { return static_cast<int>(c.limits().u_min); });
}
int cx_ref_u_max(int kind) {
  return with(kind, [&](auto& c) { return static_cast<int>(c.limits().u_max); });
}
int cx_ref_max_step(int kind) {
  return with(kind, [&](auto& c) { return static_cast<int>(c.limits().max_step); });
}
int cx_ref_needs_extended(int kind, int big_kp) {
  if (big_kp != 0) {
    adrc::PidfGains g;
    g.kp = CX_BIG_KP;
    g.ki = CX_BIG_KI;
    g.kd = 0.0;
    g.tf_s = CX_BIG_TF;
    g.d = 0.0;
    g.b = 1.0;
    const auto set = adrc::design_q15_pidf<1>(g, adrc::Seconds{1e-3}, kScaling, limits_a());
    return set.coefficients.precision == kX ? 1 : 0;
  }
  return with(kind, [&](auto& c) {
    using T = std::remove_reference_t<decltype(c)>;
    return make_set<T>(kind, CX_TSETTLE_A(kind), limits_a()).coefficients.precision == kX ? 1 : 0;
  });
}

}  // extern "C"
