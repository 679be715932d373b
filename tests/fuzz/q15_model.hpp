// tests/fuzz/q15_model.hpp: the Q15 ADRC, PIDF and exact PID re-implemented in plain
// integer arithmetic from docs/fixed-point.md, for the fuzz targets to
// compare with adrc::Q15Adrc, adrc::Q15Pidf and adrc::Q15PidfExact bit for bit.
//
// Written without the library's helpers: every value is an int64 (products
// in __int128), every sum is saturated to int32 explicitly, every shift
// right is a floor division, every rounding is "add half, floor".
#pragma once

#include <cstdint>
#include <limits>

#include "adrc/fixed_point.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"

namespace adrc::fuzz::model {

using i64 = std::int64_t;
using i128 = __int128;

inline constexpr int kF = adrc::kStateFracBits;  // state format: raw / 2^kF

inline i64 sat32(i128 v) {
  constexpr i128 lo = std::numeric_limits<std::int32_t>::min(), hi = std::numeric_limits<std::int32_t>::max();
  return static_cast<i64>(v < lo ? lo : (v > hi ? hi : v));
}
inline i64 sat16(i64 v) { return v < INT16_MIN ? INT16_MIN : (v > INT16_MAX ? INT16_MAX : v); }
inline i128 pow2(int k) { return static_cast<i128>(1) << k; }
/// floor(a / 2^s), by division.
inline i128 floor_div(i128 a, int s) {
  const i128 d = pow2(s);
  return a >= 0 ? a / d : -((-a + d - 1) / d);
}
/// round(a / 2^s), ties up.
inline i128 round_div(i128 a, int s) { return s == 0 ? a : floor_div(a + pow2(s - 1), s); }

/// c x: round(x m / 2^shift), ties up, saturated.
inline i64 mul(const Coefficient& c, i64 x) { return sat32(round_div(static_cast<i128>(x) * c.mantissa, c.shift)); }
inline i64 mul(const WideCoefficient& c, i64 x) {
  return sat32(round_div(static_cast<i128>(x) * c.mantissa, c.shift));
}
inline i64 add(i64 a, i64 b) { return sat32(static_cast<i128>(a) + b); }
inline i64 sub(i64 a, i64 b) { return sat32(static_cast<i128>(a) - b); }
inline i64 times_pow2(i64 x, int k) { return sat32(static_cast<i128>(x) * pow2(k)); }

/// Rate limit (exact), then magnitude limit.
inline i64 limit(i64 u, i64 u_prev, const Q15Limits& l) {
  if (l.max_step != 0) {
    if (u - u_prev > l.max_step) u = u_prev + l.max_step;
    else if (u - u_prev < -static_cast<i64>(l.max_step)) u = u_prev - l.max_step;
  }
  return u < l.u_min ? l.u_min : (u > l.u_max ? l.u_max : u);
}
inline i64 clamp(i64 u, const Q15Limits& l) { return u < l.u_min ? l.u_min : (u > l.u_max ? l.u_max : u); }

/// The Q15 ADRC of docs/fixed-point.md (order 1; order 2 adds the derivative state).
template <int Order>
struct Adrc {
  Q15AdrcCoefficients<Order> c{};
  i64 x1 = 0, x2 = 0, w = 0, ua = 0;  // state format; w scaled by 2^-tau_exp
  i64 r_last = 0;
  bool manual = false;

  void configure(const Q15AdrcCoefficients<Order>& k) {
    c = k;
    x1 = x2 = w = ua = r_last = 0;
    manual = false;
  }
  i64 out() const { return sat16(static_cast<i64>(round_div(ua, kF - 15))); }
  i64 command_without_w(i64 r) const {
    i64 u = mul(c.kr, sub(r * (i64{1} << (kF - 15)), x1));
    if (Order == 2) u = sub(u, mul(c.kv, x2));
    return u;
  }
  i64 step(i64 r, i64 y, i64 u_ff) {
    const i64 sy = y * (i64{1} << (kF - 15));
    r_last = r;
    if (manual) {  // the manual command, limited; the observer follows the plant
      ua = clamp(ua, c.limits);
      x1 = sy;
      x2 = 0;
      w = static_cast<i64>(floor_div(ua, c.tau_exp));
      return out();
    }
    // q = u_a(k-1) - tau w, p = x1 + c1 q (+ a12 x2), e = y - p.
    const i64 q = sub(ua, times_pow2(w, c.tau_exp));
    i64 p1 = add(x1, mul(c.c1, q));
    if (Order == 2) {
      p1 = add(p1, mul(c.a12, x2));
      x2 = add(x2, mul(c.c2, q));
    }
    const i64 e = sub(sy, p1);
    x1 = add(p1, mul(c.l1, e));
    if (Order == 2) x2 = add(x2, mul(c.l2, e));
    w = sub(w, mul(c.lw, e));
    // u = kr (r - x1) (- kv x2) + tau w + u_ff, limited in the state format.
    const i64 u = add(add(command_without_w(r), times_pow2(w, c.tau_exp)), u_ff * (i64{1} << (kF - 15)));
    ua = limit(u, ua, c.limits);
    return out();
  }
  void set_applied_command(i64 u) { ua = u * (i64{1} << (kF - 15)); }
  void set_manual(i64 u) {
    manual = true;
    ua = clamp(u * (i64{1} << (kF - 15)), c.limits);
  }
  void preset(i64 y0, i64 u0) {
    x1 = y0 * (i64{1} << (kF - 15));
    x2 = 0;
    ua = u0 * (i64{1} << (kF - 15));
    w = static_cast<i64>(floor_div(ua, c.tau_exp));
  }
  /// Bumpless: w such that the command at the last reference is the applied one.
  void retune(const Q15AdrcCoefficients<Order>& k) {
    c = k;
    w = static_cast<i64>(floor_div(sub(ua, command_without_w(r_last)), c.tau_exp));
  }
};

/// The Q15 PIDF of docs/fixed-point.md: the filter in error form, the
/// trapezoidal integrator, command terms in raw / 2^(kF - command_exp).
template <int Order>
struct Pidf {
  Q15PidfCoefficients<Order> c{};
  i64 yf = 0, v = 0, integral = 0, e_prev = 0, ua = 0;
  i64 r_last = 0;
  bool resume = false, manual = false;

  void configure(const Q15PidfCoefficients<Order>& k) {
    c = k;
    yf = v = integral = e_prev = ua = r_last = 0;
    resume = manual = false;
  }
  int lsb_shift() const { return kF - 15 - c.command_exp; }  // command format to Q15
  i64 out() const { return sat16(static_cast<i64>(round_div(ua, lsb_shift()))); }
  i64 to_command(i64 q15) const { return q15 * (i64{1} << lsb_shift()); }
  i64 proportional(i64 r) const {  // kp b r - kp yf (- kd yf')
    i64 p = sub(mul(c.kpb, r * (i64{1} << (kF - 15))), mul(c.kp, yf));
    if (Order == 2) p = sub(p, mul(c.kv, v));
    return p;
  }
  i64 step(i64 r, i64 y, i64 u_ff) {
    const i64 sy = y * (i64{1} << (kF - 15)), sr = r * (i64{1} << (kF - 15));
    const i64 e = sub(sy, yf);
    if (Order == 1) {
      yf = add(yf, mul(c.fb, e));
    } else {
      const i64 yf_new = add(add(yf, mul(c.fb, e)), mul(c.a01, v));
      v = add(add(v, mul(c.a11m1, v)), mul(c.b1, e));
      yf = yf_new;
    }
    r_last = r;
    const i64 error = sub(sr, yf);
    if (manual) {
      ua = clamp(ua, c.limits);
      e_prev = error;
      resume = true;
      return out();
    }
    const i64 di = mul(c.kih, add(error, e_prev));
    e_prev = error;
    if (resume) {  // continue from the manual command
      integral = sub(sub(ua, proportional(r)), di);
      resume = false;
    }
    integral = add(integral, di);
    const i64 u = add(add(proportional(r), integral), to_command(u_ff));
    const i64 u_lim = limit(u, ua, c.limits);
    if (c.tracking) integral = add(integral, sub(u_lim, u));
    ua = u_lim;
    return out();
  }
  void set_applied_command(i64 u) {
    const i64 a = to_command(u);
    if (c.tracking) integral = add(integral, sub(a, ua));
    ua = a;
  }
  void set_manual(i64 u) {
    manual = true;
    ua = clamp(to_command(u), c.limits);
  }
  /// Bumpless: the command terms move to the new command format, and the
  /// integrator absorbs the change of the proportional terms at the last reference.
  void retune(const Q15PidfCoefficients<Order>& k) {
    const i64 before = proportional(r_last);
    const int d = c.command_exp - k.command_exp;  // fractional bits gained
    const auto rescale = [d](i64 x) { return d >= 0 ? times_pow2(x, d) : static_cast<i64>(round_div(x, -d)); };
    c = k;
    ua = rescale(ua);
    integral = add(rescale(integral), sub(rescale(before), proportional(r_last)));
  }
};

/// The Q15 exact discrete PID of adrc/q15_pidf_exact.hpp: the filter state
/// [yf, (yf')] in the state format, the integrator, the feed v and the
/// command in raw / 2^(kF - command_exp); sums in the order written there.
template <int Order>
struct PidfExact {
  Q15PidfExactCoefficients<Order> c{};
  i64 yf[2] = {0, 0};
  i64 integral = 0, v = 0, ua = 0;
  bool manual = false;

  void configure(const Q15PidfExactCoefficients<Order>& k) {
    c = k;
    yf[0] = yf[1] = integral = v = ua = 0;
    manual = false;
  }
  int lsb_shift() const { return kF - 15 - c.command_exp; }
  i64 out() const { return sat16(static_cast<i64>(round_div(ua, lsb_shift()))); }
  i64 to_command(i64 q15) const { return q15 * (i64{1} << lsb_shift()); }
  i64 feedback() const {  // I - kp yf (- kd yf')
    i64 fb = sub(integral, mul(c.kp, yf[0]));
    if (Order == 2) fb = sub(fb, mul(c.kd, yf[1]));
    return fb;
  }
  i64 step(i64 r, i64 y, i64 u_ff) {
    const i64 sy = y * (i64{1} << (kF - 15));
    if (manual) {  // the limited manual command; the filter and integrator follow it
      ua = clamp(ua, c.limits);
      yf[0] = mul(c.inv_dc, sy);
      yf[1] = 0;
      integral = sub(ua, mul(c.preset, sy));
      v = sub(ua, feedback());
      return out();
    }
    i64 next[2] = {yf[0], yf[1]};
    for (unsigned i = 0; i < static_cast<unsigned>(Order); ++i) {
      i64 d = add(mul(c.bf[i], sy), mul(c.gf[i], v));
      for (unsigned j = 0; j < static_cast<unsigned>(Order); ++j) d = add(d, mul(c.af[i][j], yf[j]));
      next[i] = add(next[i], d);
    }
    yf[0] = next[0];
    yf[1] = next[1];
    integral = sub(add(integral, mul(c.gi, v)), mul(c.ki_h, yf[0]));
    const i64 fb = feedback();
    const i64 u = add(add(mul(c.kr, r * (i64{1} << (kF - 15))), fb), to_command(u_ff));
    ua = limit(u, ua, c.limits);
    v = sub(ua, fb);
    return out();
  }
  void set_applied_command(i64 u) {
    const i64 a = to_command(u);
    v = add(v, sub(a, ua));
    ua = a;
  }
  void set_manual(i64 u) {
    manual = true;
    ua = clamp(to_command(u), c.limits);
  }
};

}  // namespace adrc::fuzz::model
