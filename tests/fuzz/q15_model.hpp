// tests/fuzz/q15_model.hpp: the Q15 ADRC, PIDF and exact PID re-implemented in plain
// integer arithmetic from docs/fixed-point.md, for the fuzz targets to
// compare with adrc::Q15Adrc, adrc::Q15Pidf and adrc::Q15PidfExact bit for bit.
//
// Written without the library's helpers: every value is an int64 (products
// and sums in __int128, exact), every state is saturated explicitly when it
// is stored (to int32, or to the documented wider range), every shift right
// is a floor division, every rounding is "add half, floor". The model keeps
// the saturation flag the controllers report (docs/fixed-point.md): set when
// a stored state was saturated, not when the command was limited.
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
/// c x exactly (no saturation): round(x m / 2^shift), ties up.
inline i128 prod(const Coefficient& c, i128 x) { return round_div(x * c.mantissa, c.shift); }
inline i128 prod(const WideCoefficient& c, i128 x) { return round_div(x * c.mantissa, c.shift); }
/// v saturated to int32; sets `flag` when that changed v.
inline i64 store32(i128 v, bool& flag) {
  const i64 r = sat32(v);
  if (r != v) flag = true;
  return r;
}
/// v clamped to +-2^bits; sets `flag` when that changed v.
inline i64 store_wide(i128 v, int bits, bool& flag) {
  const i128 m = pow2(bits);
  if (v > m) { flag = true; return static_cast<i64>(m); }
  if (v < -m) { flag = true; return static_cast<i64>(-m); }
  return static_cast<i64>(v);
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

/// The Q15 ADRC of docs/fixed-point.md (order 1; order 2 adds the derivative
/// state): the observer sees u_model = u_applied - u_ff of the last tick.
template <int Order>
struct Adrc {
  Q15AdrcCoefficients<Order> c{};
  i64 x1 = 0, x2 = 0, w = 0, ua = 0, um = 0;  // state format; w scaled by 2^-tau_exp
  i64 f1 = 0, f2 = 0;  // order 2: x1 and x2 below one state unit, in units of 2^-16 (0 .. 65535)
  i64 r_last = 0;
  bool manual = false, saturated = false, resume = false;

  void configure(const Q15AdrcCoefficients<Order>& k) {
    c = k;
    x1 = x2 = w = r_last = 0;
    ua = um = clamp(0, c.limits);  // inside the limits from the start
    f1 = f2 = 0;
    manual = saturated = resume = false;
  }
  i64 out() const { return sat16(static_cast<i64>(round_div(ua, kF - 15))); }
  /// c tau: the same mantissa, shift - tau_exp.
  static Coefficient times_tau(const Coefficient& k, int tau_exp) {
    return k.mantissa == 0 ? Coefficient{} : Coefficient{k.mantissa, static_cast<std::uint8_t>(k.shift - tau_exp)};
  }
  i128 command_without_w(i64 r) const {  // kr (r - x1) - kv x2, exact
    i128 u = prod(c.kr, static_cast<i128>(r) * pow2(kF - 15) - x1);
    if (Order == 2) u -= prod(c.kv, x2);
    return u;
  }
  i64 step(i64 r, i64 y, i64 u_ff) {
    const i64 sy = y * (i64{1} << (kF - 15));
    r_last = r;
    if (manual) {  // the manual command, limited; the observer follows the plant
      ua = clamp(ua, c.limits);
      um = ua;
      x1 = sy;
      x2 = 0;
      f1 = f2 = 0;
      w = static_cast<i64>(floor_div(um, c.tau_exp));
      return out();
    }
    if (Order == 2 && c.fraction_bits) return step_wide(sy, r, u_ff);
    // p = x1 + c1 u_model - (c1 tau) w (+ a12 x2), e = y - p, each state summed exactly.
    const i128 p = x1 + prod(c.c1, um) - prod(times_tau(c.c1, c.tau_exp), w) + (Order == 2 ? prod(c.a12, x2) : 0);
    if (Order == 2) x2 = store32(x2 + prod(c.c2, um) - prod(times_tau(c.c2, c.tau_exp), w), saturated);
    const i64 p1 = store32(p, saturated);
    const i128 e = static_cast<i128>(sy) - p1;
    x1 = store32(p1 + prod(c.l1, e), saturated);
    if (Order == 2) x2 = store32(x2 + prod(c.l2, e), saturated);
    w = store32(w - prod(c.lw, e), saturated);
    return command(r, u_ff);
  }
  /// u = kr (r - x1) (- kv x2) + tau w + u_ff, exact, saturated once, limited.
  /// The first automatic tick after manual mode presets w (rounded, ties up)
  /// so that the command equals the applied one.
  i64 command(i64 r, i64 u_ff) {
    const i64 ff = u_ff * (i64{1} << (kF - 15));
    if (resume) {
      const i128 rest = static_cast<i128>(ua) - ff - command_without_w(r);
      const i128 half = c.tau_exp > 0 ? pow2(c.tau_exp - 1) : 0;
      w = store32(floor_div(rest + half, c.tau_exp), saturated);
      resume = false;
    }
    const i128 u = command_without_w(r) + static_cast<i128>(w) * pow2(c.tau_exp) + ff;
    ua = limit(sat32(u), ua, c.limits);
    um = ua - ff;
    return out();
  }
  /// c x with 16 more fraction bits (docs/fixed-point.md): round(x m / 2^(s - 16)),
  /// or for s < 16 the rounded c x, clamped to +-2^34, times 2^16.
  static i128 prod16(const Coefficient& k, i128 x) {
    if (k.shift >= 16) return round_div(x * k.mantissa, k.shift - 16);
    i128 v = prod(k, x);
    const i128 m = pow2(34);
    v = v > m ? m : (v < -m ? -m : v);
    return v * 65536;
  }
  /// floor(v / 2^16) saturated (then fraction 0), and v mod 2^16.
  i64 store16(i128 v, i64& frac) {
    bool flag = false;
    const i64 x = store32(floor_div(v, 16), flag);
    frac = flag ? 0 : static_cast<i64>(v - floor_div(v, 16) * 65536);
    saturated = saturated || flag;
    return x;
  }
  /// Order 2: x1 and x2 with their 16 extra fraction bits.
  i64 step_wide(i64 sy, i64 r, i64 u_ff) {
    const i128 p = static_cast<i128>(x1) * 65536 + f1 + prod16(c.c1, um) - prod16(times_tau(c.c1, c.tau_exp), w) +
                   prod16(c.a12, x2);
    const i128 q2 = static_cast<i128>(x2) * 65536 + f2 + prod16(c.c2, um) - prod16(times_tau(c.c2, c.tau_exp), w);
    const i64 p1 = store32(floor_div(p + 32768, 16), saturated);
    const i128 e = static_cast<i128>(sy) - p1;
    x1 = store16(p + prod16(c.l1, e), f1);
    x2 = store16(q2 + prod16(c.l2, e), f2);
    w = store32(w - prod(c.lw, e), saturated);
    return command(r, u_ff);
  }
  void set_applied_command(i64 u) {
    const i64 a = u * (i64{1} << (kF - 15));
    um = store32(static_cast<i128>(um) + a - ua, saturated);
    ua = a;
  }
  void set_manual(i64 u) {
    manual = true;
    resume = true;
    ua = clamp(u * (i64{1} << (kF - 15)), c.limits);
    um = ua;
  }
  void preset(i64 y0, i64 u0) {
    x1 = y0 * (i64{1} << (kF - 15));
    x2 = 0;
    f1 = f2 = 0;
    ua = u0 * (i64{1} << (kF - 15));
    um = ua;
    w = static_cast<i64>(floor_div(um, c.tau_exp));
  }
  /// Bumpless: w such that the command at the last reference, without u_ff, is u_model.
  /// x 2^d: rounded (ties up) for d < 0, saturated for d > 0.
  static i64 rescale_state(i64 x, int d, bool& flag) {
    if (d >= 0) return store32(static_cast<i128>(x) * pow2(d > 62 ? 62 : d), flag);
    return d < -62 ? 0 : static_cast<i64>(round_div(x, -d));  // |x| < 2^31: 0 beyond 2^-62 anyway
  }
  void retune(const Q15AdrcCoefficients<Order>& k) {
    if (Order == 2) {
      x2 = rescale_state(x2, c.sigma_exp - k.sigma_exp, saturated);
      f2 = 0;
    }
    c = k;
    w = store32(floor_div(static_cast<i128>(um) - command_without_w(r_last), c.tau_exp), saturated);
  }
};

/// The Q15 PIDF of docs/fixed-point.md: the filter in error form, the
/// trapezoidal integrator (64 bits, +-2^48), command terms in raw / 2^(kF - command_exp).
template <int Order>
struct Pidf {
  static constexpr int kIntegralBits = 48;
  Q15PidfCoefficients<Order> c{};
  i64 yf = 0, v = 0, integral = 0, e_prev = 0, ua = 0;
  i64 r_last = 0;
  bool resume = false, manual = false, saturated = false;

  void configure(const Q15PidfCoefficients<Order>& k) {
    c = k;
    yf = v = integral = e_prev = r_last = 0;
    ua = clamp(0, c.limits);
    resume = manual = saturated = false;
  }
  int lsb_shift() const { return kF - 15 - c.command_exp; }  // command format to Q15
  i64 out() const { return sat16(static_cast<i64>(round_div(ua, lsb_shift()))); }
  i64 to_command(i64 q15) const { return q15 * (i64{1} << lsb_shift()); }
  i128 proportional(i64 r) const {  // kp b r - kp yf (- kd yf'), exact
    i128 p = prod(c.kpb, r * (i64{1} << (kF - 15))) - prod(c.kp, yf);
    if (Order == 2) p -= prod(c.kv, v);
    return p;
  }
  i64 step(i64 r, i64 y, i64 u_ff) {
    const i64 sy = y * (i64{1} << (kF - 15)), sr = r * (i64{1} << (kF - 15));
    const i128 e = static_cast<i128>(sy) - yf;
    if (Order == 1) {
      yf = store32(yf + prod(c.fb, e), saturated);
    } else {
      const i128 yf_new = yf + prod(c.fb, e) + prod(c.a01, v);
      v = store32(v + prod(c.a11m1, v) + prod(c.b1, e), saturated);
      yf = store32(yf_new, saturated);
    }
    r_last = r;
    const i64 error = sr - yf;
    if (manual) {
      ua = clamp(ua, c.limits);
      e_prev = error;
      resume = true;
      return out();
    }
    const i128 p = proportional(r);
    const i128 di = prod(c.kih, static_cast<i128>(error) + e_prev);
    e_prev = error;
    i128 integ = integral;
    const bool resumed = resume;
    if (resume) {  // continue from the manual command (u_ff included)
      integ = ua - p - di - to_command(u_ff);
      resume = false;
    }
    integ += di;
    const i128 u = p + integ + to_command(u_ff);
    const i64 u_lim = limit(sat32(u), ua, c.limits);
    if (c.anti_windup == adrc::AntiWindup::kTracking) {
      integ += prod(c.track, store_wide(static_cast<i128>(u_lim) - u, 47, saturated));
    } else if (c.anti_windup == adrc::AntiWindup::kClamping && !resumed &&
               ((u_lim < u && di > 0) || (u_lim > u && di < 0))) {
      integ -= di;
    }
    integral = store_wide(integ, kIntegralBits, saturated);
    ua = u_lim;
    return out();
  }
  void set_applied_command(i64 u) {
    const i64 a = to_command(u);
    if (c.anti_windup == adrc::AntiWindup::kTracking) {
      integral = store_wide(static_cast<i128>(integral) + prod(c.track, static_cast<i128>(a) - ua), kIntegralBits,
                            saturated);
    }
    ua = a;
  }
  void set_manual(i64 u) {
    manual = true;
    resume = true;
    ua = clamp(to_command(u), c.limits);
  }
  /// Bumpless: the command terms move to the new command format, and the
  /// integrator absorbs the change of the proportional terms at the last reference.
  void retune(const Q15PidfCoefficients<Order>& k) {
    const i128 before = proportional(r_last);
    const int d = c.command_exp - k.command_exp;  // fractional bits gained
    const auto rescale = [d](i128 x) { return d >= 0 ? x * pow2(d) : round_div(x, -d); };
    i128 lag_old = 0;  // the filter's ramp lag R yf' (docs/fixed-point.md), old sigma
    if (Order == 2) {  // v = yf'/(Y sigma) to the new filter's slope (and sigma)
      lag_old = prod(c.lag, v);
      if (c.slope.mantissa != 0 && k.inv_slope.mantissa != 0) {
        v = store32(prod(k.inv_slope, prod(c.slope, v)), saturated);
      } else {
        const int ds = c.sigma_exp - k.sigma_exp;
        v = ds >= 0 ? store32(static_cast<i128>(v) * pow2(ds > 62 ? 62 : ds), saturated)
                    : (ds < -62 ? 0 : static_cast<i64>(round_div(v, -ds)));
      }
    }
    c = k;
    if (Order == 2) yf = store32(static_cast<i128>(yf) + prod(c.lag, v) - lag_old, saturated);  // the new filter's lag
    ua = store32(rescale(ua), saturated);
    integral = store_wide(rescale(integral) + rescale(before) - proportional(r_last), kIntegralBits, saturated);
  }
};

/// The Q15 exact discrete PID of adrc/q15_pidf_exact.hpp: the filter state
/// [yf, (yf')] in the state format, the integrator and the command in
/// raw / 2^(kF - command_exp), the feed v = u_a - u_ff - fb in the same
/// format, 64 bits (+-2^47).
template <int Order>
struct PidfExact {
  static constexpr int kFeedBits = 47;
  Q15PidfExactCoefficients<Order> c{};
  i64 yf[2] = {0, 0};
  i64 integral = 0, v = 0, ua = 0;
  bool manual = false, saturated = false, resume = false;

  void configure(const Q15PidfExactCoefficients<Order>& k) {
    c = k;
    yf[0] = yf[1] = integral = v = 0;
    ua = clamp(0, c.limits);
    manual = saturated = resume = false;
  }
  int lsb_shift() const { return kF - 15 - c.command_exp; }
  i64 out() const { return sat16(static_cast<i64>(round_div(ua, lsb_shift()))); }
  i64 to_command(i64 q15) const { return q15 * (i64{1} << lsb_shift()); }
  i128 feedback() const {  // I - kp yf (- kd yf'), exact
    i128 fb = integral - prod(c.kp, yf[0]);
    if (Order == 2) fb -= prod(c.kd, yf[1]);
    return fb;
  }
  i64 step(i64 r, i64 y, i64 u_ff) {
    const i64 sy = y * (i64{1} << (kF - 15));
    if (manual) {  // the limited manual command; the filter and integrator follow it
      ua = clamp(ua, c.limits);
      yf[0] = store32(prod(c.inv_dc, sy), saturated);
      yf[1] = 0;
      integral = store32(ua - prod(c.preset, sy), saturated);
      v = store_wide(ua - feedback(), kFeedBits, saturated);
      return out();
    }
    i64 next[2] = {yf[0], yf[1]};
    for (unsigned i = 0; i < static_cast<unsigned>(Order); ++i) {
      i128 d = yf[i] + prod(c.bf[i], sy) + prod(c.gf[i], v);
      for (unsigned j = 0; j < static_cast<unsigned>(Order); ++j) d += prod(c.af[i][j], yf[j]);
      next[i] = store32(d, saturated);
    }
    yf[0] = next[0];
    yf[1] = next[1];
    integral = store32(integral + prod(c.gi, v) - prod(c.ki_h, yf[0]), saturated);
    const i64 ff = to_command(u_ff);
    const i128 reference = prod(c.kr, r * (i64{1} << (kF - 15)));
    if (resume) {  // the first automatic tick after manual mode continues from the applied command
      integral = store32(static_cast<i128>(integral) + (ua - ff) - (reference + feedback()), saturated);
      resume = false;
    }
    const i128 fb = feedback();
    const i128 u = reference + fb + ff;
    ua = limit(sat32(u), ua, c.limits);
    v = store_wide(ua - ff - fb, kFeedBits, saturated);
    return out();
  }
  void set_applied_command(i64 u) {
    const i64 a = to_command(u);
    v = store_wide(static_cast<i128>(v) + a - ua, kFeedBits, saturated);
    ua = a;
  }
  void set_manual(i64 u) {
    manual = true;
    resume = true;
    ua = clamp(to_command(u), c.limits);
  }
};

}  // namespace adrc::fuzz::model
