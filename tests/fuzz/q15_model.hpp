// tests/fuzz/q15_model.hpp: the Q15 ADRC, PIDF and exact PID re-implemented in
// plain integer arithmetic from the definitions of adrc/fixed_point.hpp,
// adrc/internal/q15_arithmetic.hpp, adrc/internal/q15_engine.hpp,
// adrc/q15_controllers.hpp and adrc/q15_pidf_exact.hpp, for the fuzz targets
// to compare with adrc::Q15Adrc, adrc::Q15Pidf and adrc::Q15PidfExact of both
// precisions (Q15Precision::kStandard and kExtended) bit for bit.
//
// Written without the library's helpers (no mul, GainTable, clamp_state,
// product_any ...): every value is an int64, every product and sum is formed
// exactly in __int128, every product is its definition round(x m / 2^s) with
// ties up written out as floor((x m + 2^(s-1)) / 2^s) by a floor division,
// every clamp is a pair of comparisons. The standard precision's values are
// the 32-bit words of their formats, the extended precision's the same
// formats times 2^16 (16 fraction bits) with each gain's post-shift folded
// into its shift. The model keeps the saturation flag the controllers report:
// set when a state (or an operand of the extended precision) was clamped to
// its range, not when the command was limited.
#pragma once

#include <cstdint>

#include "adrc/fixed_point.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc/status.hpp"

namespace adrc::fuzz::model {

using i64 = std::int64_t;
using i128 = __int128;

inline i128 pow2(int k) { return static_cast<i128>(1) << k; }
/// floor(a / 2^s), by division (not by shifting).
inline i128 floor_div(i128 a, int s) {
  const i128 d = pow2(s);
  return a >= 0 ? a / d : -((-a + d - 1) / d);
}
/// round(a / 2^s) to nearest, ties towards +infinity.
inline i128 round_div(i128 a, int s) { return s == 0 ? a : floor_div(a + pow2(s - 1), s); }
inline i128 clamp_to(i128 v, i128 lo, i128 hi) { return v < lo ? lo : (v > hi ? hi : v); }
inline i64 sat32(i128 v) { return static_cast<i64>(clamp_to(v, INT32_MIN, INT32_MAX)); }
inline i64 sat16(i128 v) { return static_cast<i64>(clamp_to(v, INT16_MIN, INT16_MAX)); }
/// v in [lo, hi]: v itself; else the bound, and `flag` is raised.
inline i64 clamp_report(i128 v, i128 lo, i128 hi, bool& flag) {
  if (v < lo || v > hi) {
    flag = true;
    return static_cast<i64>(v < lo ? lo : hi);
  }
  return static_cast<i64>(v);
}
/// A state of a 32-bit word: [-2^30, 2^30 - 1].
inline i64 clamp_state(i128 v, bool& flag) { return clamp_report(v, -pow2(30), pow2(30) - 1, flag); }
/// [-2^(bits-1), 2^(bits-1) - 1].
inline i64 clamp_bits(i128 v, int bits, bool& flag) {
  return clamp_report(v, -pow2(bits - 1), pow2(bits - 1) - 1, flag);
}
/// The wide integrator (units of 2^-32): [-2^62, 2^62); a clamped value has
/// its fraction cleared, so the top is (2^30 - 1) 2^32.
inline i64 clamp_wide(i128 v, bool& flag) {
  if (v >= pow2(62) || v < -pow2(62)) {
    flag = true;
    return static_cast<i64>(v < 0 ? -pow2(62) : (pow2(30) - 1) * pow2(32));
  }
  return static_cast<i64>(v);
}
/// v (a 32-bit word of a format with exponent e_from) in the format with
/// exponent e_to: raw 2^(e_from - e_to), rounded to nearest (ties up) when
/// coarser, else exact and clamped to the state range (reported).
inline i64 rescale_word(i128 v, int d, bool& flag) {
  if (d <= 0) return static_cast<i64>(round_div(v, -d));
  return clamp_state(v * pow2(d), flag);
}

/// round(x m / 2^s), ties up, saturated to 32 bits: any shift (a WideCoefficient, or a Coefficient of any shift).
inline i64 product_any(i128 x, i64 m, int s) { return sat32(round_div(x * m, s)); }
/// round(x a b) in two roundings, from the definition in adrc/fixed_point.hpp:
/// t = x ma exactly, t' = round(t / 2^k) with the smallest k for which
/// floor(t / 2^k) lies in [-2^31, 2^31), then round(t' mb / 2^(sa + sb - k)),
/// saturated to 32 bits (a net left shift saturates too).
inline i64 product_any2(i128 x, const WideCoefficient& a, const WideCoefficient& b) {
  const i128 full = x * a.mantissa;
  int k = 0;
  while (floor_div(full, k) >= pow2(31) || floor_div(full, k) < -pow2(31)) ++k;
  const i128 t = round_div(full, k);
  const i128 p = t * b.mantissa;
  const int s = a.shift + b.shift - k;
  if (s >= 0) return sat32(round_div(p, s));
  return sat32(p * pow2(-s));
}

/// The arithmetic a law runs in (adrc/internal/q15_arithmetic.hpp).
struct Arith {
  bool wide = false;

  /// A raw word of the format as a value.
  i64 of(i128 raw) const { return static_cast<i64>(wide ? raw * 65536 : raw); }
  /// The raw word of a value: rounded to nearest, ties up.
  i64 raw(i128 v) const { return static_cast<i64>(wide ? round_div(v, 16) : v); }
  /// x times a gain whose slot scales its product by 2^post: the standard
  /// precision rounds x g and scales it, the extended one rounds x g 2^post.
  i128 gain(i128 x, const Coefficient& g, int post) const {
    if (!wide) return round_div(x * g.mantissa, g.shift) * pow2(post);
    if (g.mantissa == 0) return 0;
    return round_div(x * g.mantissa, g.shift - post);
  }
  /// A state's range: [-2^30, 2^30) of the raw word (the extended value's
  /// top is its last whole raw unit).
  i64 clamp(i128 v, bool& flag) const {
    if (!wide) return clamp_state(v, flag);
    if (v >= pow2(46) || v < -pow2(46)) {
      flag = true;
      return static_cast<i64>(v < 0 ? -pow2(46) : pow2(46) - pow2(16));
    }
    return static_cast<i64>(v);
  }
  /// A sum that is a product's operand: clamped in the extended precision.
  i64 operand(i128 v, bool& flag) const { return wide ? clamp(v, flag) : static_cast<i64>(v); }
  /// The law's command (without u_ff) as the engine takes it: the extended
  /// precision clamps it to the states' range (not reported) and rounds it.
  i64 command(i128 v) const {
    if (!wide) return static_cast<i64>(v);
    bool ignored = false;
    return raw(clamp(v, ignored));
  }
  /// A value with its raw word scaled by 2^d: rounded for d < 0, exact and clamped for d > 0.
  i64 rescale(i128 v, int d, bool& flag) const {
    if (d <= 0) return static_cast<i64>(round_div(v, -d));
    return clamp(v * pow2(d), flag);
  }
  /// The order-2 PIDF's yf line: [-2^29, 2^29) of the raw word.
  i64 clamp_filtered(i128 v, bool& flag) const {
    if (!wide) return clamp_bits(v, 30, flag);
    if (v >= pow2(45) || v < -pow2(45)) {
      flag = true;
      return static_cast<i64>(v < 0 ? -pow2(45) : pow2(45) - pow2(16));
    }
    return static_cast<i64>(v);
  }
};

// ---- The rules a coefficient set is checked against (the controllers' check()) ----

/// A gain a controller of the precision can multiply with, after the slot's post-shift.
inline bool gain_ok(const Coefficient& c, int post, bool wide) {
  if (!wide) return c.mantissa != INT16_MIN && c.shift >= 17 && c.shift <= 32;
  if (c.mantissa == 0) return true;
  return c.mantissa != INT16_MIN && c.shift - post >= 2 && c.shift - post <= 62;
}
inline bool in_format(const Coefficient& c) { return gain_ok(c, 0, false); }
/// The precision field: a value beyond kExtended is refused, an extended set by the standard controller.
inline Status precision_status(Q15Precision p, bool wide) {
  if (static_cast<int>(p) > 1) return Status::kQ15CoefficientOverflow;
  if (!wide && p != Q15Precision::kStandard) return Status::kQ15NeedsExtendedPrecision;
  return Status::kOk;
}
/// The engine's part, in this order: the design's status, the limits, the
/// precision, the command format.
inline Status engine_status(Status design, const Q15Limits& l, Q15Precision p, bool wide, int command_exp,
                            int max_exp) {
  if (design != Status::kOk) return design;
  if (!(l.u_min < l.u_max)) return Status::kInvalidLimits;
  const Status precision = precision_status(p, wide);
  if (precision != Status::kOk) return precision;
  if (command_exp < 2 || command_exp > max_exp) return Status::kQ15StateOverflow;
  return Status::kOk;
}
/// 0 <= c <= 1/4 in value: m >= 0 and m <= 2^(shift - 2) (always so for shift >= 17).
inline bool quarter_or_less(const Coefficient& c) {
  if (c.mantissa < 0) return false;
  return c.mantissa == 0 || static_cast<i128>(c.mantissa) * 4 <= pow2(c.shift);
}

/// The status a Q15 ADRC of the precision and a ring of `delay_capacity`
/// commands (0: Q15Adrc) gives the set: the engine's, then d within the capacity.
template <int N>
Status adrc_status_of_capacity(const Designed<Q15AdrcCoefficients<N>>& d, bool wide, int delay_capacity) {
  const auto& c = d.coefficients;
  const Status s = engine_status(d.status, c.limits, c.precision, wide, c.command_exp, wide ? 15 : 14);
  if (s != Status::kOk) return s;
  if (c.delay_samples > delay_capacity) return Status::kInvalidDelayCompensation;
  // l1 >= 0: x1 = p + (l1 e << 2) between p and y.
  bool ok = gain_ok(c.l1, 2, wide) && c.l1.mantissa >= 0 && gain_ok(c.lw, 0, wide) && gain_ok(c.kr, 0, wide);
  if constexpr (N == 1) {
    ok = ok && gain_ok(c.c1, 0, wide);
  } else {
    ok = ok && gain_ok(c.a12, 0, wide) && gain_ok(c.c2, 0, wide) && gain_ok(c.l2, 0, wide) && gain_ok(c.kv, 0, wide);
    if (c.sigma_exp > 62) return Status::kQ15StateOverflow;
  }
  return ok ? Status::kOk : Status::kQ15CoefficientOverflow;
}
/// The plain Q15Adrc's (a ring of none).
template <int N>
Status adrc_status(const Designed<Q15AdrcCoefficients<N>>& d, bool wide) {
  return adrc_status_of_capacity<N>(d, wide, 0);
}

/// The order-2 standard PIDF's filter sum: a01' (1 + 0.75 fb') < 1.5 with
/// a01' = 4 |a01|, fb' = 4 |fb|, in integers as the definition states it:
/// A = |a01| 2^30 4 and F = |fb| 2^30 4 (both gains' words), A (2^30 + floor(3 F / 4)) < 3 2^59.
inline bool filter_sum_fits(const Coefficient& a01, const Coefficient& fb) {
  if (!in_format(a01) || !in_format(fb)) return false;
  const i128 a = a01.mantissa < 0 ? -a01.mantissa : a01.mantissa;
  const i128 f = fb.mantissa < 0 ? -fb.mantissa : fb.mantissa;
  const i128 A = a * pow2(32 - a01.shift), F = f * pow2(32 - fb.shift);
  return A * (pow2(30) + floor_div(3 * F, 2)) < 3 * pow2(59);
}
inline bool wide_in_range(const WideCoefficient& c) { return c.mantissa != INT32_MIN && c.shift <= 62; }

template <int N>
Status pidf_status(const Designed<Q15PidfCoefficients<N>>& d, bool wide) {
  const auto& c = d.coefficients;
  const Status s = engine_status(d.status, c.limits, c.precision, wide, c.command_exp, 14);
  if (s != Status::kOk) return s;
  bool ok = in_format(c.ki_h) && in_format(c.track) && gain_ok(c.fb, 2, wide) && gain_ok(c.kpb, 0, wide) &&
            gain_ok(c.kp, 0, wide);
  // The filter's signs and range: order 1, 0 <= 4 fb <= 1 (yf moves towards
  // y, not past it); order 2 standard, a11m1 <= 0 (|1 + 8 a11m1| <= 1).
  if constexpr (N == 1) {
    ok = ok && quarter_or_less(c.fb);
  } else {
    if (!wide) ok = ok && c.a11m1.mantissa <= 0;
  }
  if constexpr (N == 2) {
    ok = ok && gain_ok(c.a01, 2, wide) && gain_ok(c.a11m1, 3, wide) && gain_ok(c.b1, 1, wide) &&
         gain_ok(c.kv, 0, wide) && wide_in_range(c.lag) && wide_in_range(c.slope) && wide_in_range(c.inv_slope);
    if (!wide) ok = ok && filter_sum_fits(c.a01, c.fb);
    if (c.sigma_exp > 62) return Status::kQ15StateOverflow;
  }
  if (static_cast<int>(c.anti_windup) > static_cast<int>(AntiWindup::kNone)) return Status::kInvalidAntiWindup;
  if (c.error_shift > 13) return Status::kQ15CoefficientOverflow;
  return ok ? Status::kOk : Status::kQ15CoefficientOverflow;
}

template <int N>
Status pidf_exact_status(const Designed<Q15PidfExactCoefficients<N>>& d, bool wide) {
  const auto& c = d.coefficients;
  const Status s = engine_status(d.status, c.limits, c.precision, wide, c.command_exp, wide ? 15 : 14);
  if (s != Status::kOk) return s;
  if (c.command_exp != c.adrc.command_exp || c.limits != c.adrc.limits || c.precision != c.adrc.precision) {
    return Status::kQ15CoefficientOverflow;
  }
  Designed<Q15AdrcCoefficients<N>> a;
  a.coefficients = c.adrc;
  return adrc_status<N>(a, wide);
}

/// A set a design function accepted is in the formats of its precision: the
/// model accepts it in the extended formats and, for a set of the standard
/// precision, in the standard formats too. `status_of(set, wide)` is
/// adrc_status<N>, pidf_status<N> or pidf_exact_status<N>.
template <typename Set, typename StatusOf>
bool in_formats_of_its_precision(const Set& set, StatusOf status_of) {
  if (status_of(set, true) != Status::kOk) return false;
  return set.coefficients.precision != Q15Precision::kStandard || status_of(set, false) == Status::kOk;
}

// ---- The laws ---------------------------------------------------------------

/// The Q15 ADRC's law: x1 = y/Y (signal format), x2 = y'/(Y sigma), w =
/// -f/(b0 U) (command format), u_model = u_applied - u_ff of the last tick.
template <int N>
struct AdrcLaw {
  using Coefficients = Q15AdrcCoefficients<N>;
  Arith A;
  Coefficients c{};
  i64 x1 = 0, x2 = 0, w = 0, u_model = 0;
  struct Tick {
    i64 u;           // the command without u_ff
    i128 without_w;  // kr (r - x1) (- kv x2)
  };

  int command_exp() const { return c.command_exp; }
  void install(const Coefficients& k) { c = k; }
  /// Prediction with the last model command, correction with y.
  void observe(i64 y, bool& flag) {
    const i128 q = static_cast<i128>(A.of(u_model)) - w;
    i128 p = 0;
    if constexpr (N == 1) {
      p = A.operand(x1 + A.gain(q, c.c1, 0), flag);
    } else {
      const i128 t2 = A.gain(q, c.c2, 0);
      const i128 x2_half = A.operand(x2 + floor_div(t2, 1), flag);
      p = A.operand(x1 + A.gain(x2_half, c.a12, 0), flag);
      x2 = static_cast<i64>(x2 + t2);
    }
    const i128 e = static_cast<i128>(A.of(y)) - p;
    x1 = A.clamp(p + A.gain(e, c.l1, 2), flag);
    if constexpr (N == 2) x2 = A.clamp(x2 + A.gain(e, c.l2, 0), flag);
    w = A.clamp(w - A.gain(e, c.lw, 0), flag);
  }
  i128 without_w(const Coefficients& k, i64 r) const {
    i128 u = A.gain(static_cast<i128>(A.of(r)) - x1, k.kr, 0);
    if constexpr (N == 2) u -= A.gain(x2, k.kv, 0);
    return u;
  }
  Tick evaluate(i64 r) const {
    const i128 ww = without_w(c, r);
    return Tick{A.command(ww + w), ww};
  }
  void commit(const Tick& /*t*/, i64 /*u*/, i64 ua, i64 ff, bool& /*flag*/) { u_model = ua - ff; }
  /// The first automatic tick after manual mode: w such that the command is `target`.
  void resume(Tick& t, i64 target, bool& flag) {
    w = A.clamp(static_cast<i128>(A.of(target)) - t.without_w, flag);
    t.u = A.command(t.without_w + w);
  }
  void rest(i64 y, i64 ua) {
    x1 = A.of(y);
    x2 = 0;
    w = A.of(ua);
    u_model = ua;
  }
  void manual(i64 /*r*/, i64 y, i64 ua, bool& /*flag*/) { rest(y, ua); }
  void applied(i64 delta, bool& flag) { u_model = clamp_state(static_cast<i128>(u_model) + delta, flag); }
  /// apply(): u_model and x2 to the new formats, then w for the same command at r.
  void transfer(const Coefficients& k, i64 r, i64 /*ua*/, bool& flag) {
    u_model = rescale_word(u_model, c.command_exp - k.command_exp, flag);
    if constexpr (N == 2) x2 = A.rescale(x2, c.sigma_exp - k.sigma_exp, flag);
    w = A.clamp(static_cast<i128>(A.of(u_model)) - without_w(k, r), flag);
    c = k;
  }
  void reset(i64 ua) { rest(0, ua); }
};

/// The Q15 PIDF's law: the filter (yf, v) in the precision's arithmetic, the
/// integrator i = I + ki h/2 e in units of 2^-32 of the command format (its
/// products exact: x m 2^(32 - s)), e(k-1) kept for kClamping's undo.
template <int N>
struct PidfLaw {
  using Coefficients = Q15PidfCoefficients<N>;
  Arith A;
  Coefficients c{};
  i64 yf = 0, v = 0, e_prev = 0, i = 0;
  struct Tick {
    i64 u, p, e;
    i128 half, with_half;
  };

  int command_exp() const { return c.command_exp; }
  void install(const Coefficients& k) { c = k; }
  /// x g exactly, units of 2^-32 (a gain of the standard format).
  static i128 exact(i128 x, const Coefficient& g) { return x * g.mantissa * pow2(32 - g.shift); }

  void filter(i64 y, bool& flag) {
    const i128 e = static_cast<i128>(A.of(y)) - yf;
    if constexpr (N == 1) {
      yf = static_cast<i64>(yf + A.gain(e, c.fb, 2));
    } else {
      const i128 m = A.operand(v + A.gain(e, c.fb, 2), flag);
      const i128 yf_new = yf + A.gain(m, c.a01, 2);
      v = A.clamp(v + A.gain(v, c.a11m1, 3) + A.gain(e, c.b1, 1), flag);
      yf = A.clamp_filtered(yf_new, flag);
    }
  }
  /// kp b r - kp yf (- kv v); the extended precision clamps it to [-2^29, 2^29) of the word (not reported).
  i64 proportional(const Coefficients& k, i64 r) const {
    i128 p = A.gain(A.of(r), k.kpb, 0) - A.gain(yf, k.kp, 0);
    if constexpr (N == 2) p -= A.gain(v, k.kv, 0);
    if (A.wide) p = clamp_to(p, -pow2(45), pow2(45) - pow2(16));
    return A.raw(p);
  }
  i64 shifted_error(const Coefficients& k, i64 r) const {
    return static_cast<i64>(floor_div(static_cast<i128>(r) - A.raw(yf), k.error_shift));
  }
  void observe(i64 y, bool& flag) { filter(y, flag); }
  Tick evaluate(i64 r) const {
    const i64 p = proportional(c, r);
    const i64 e = shifted_error(c, r);
    const i128 half = exact(e, c.ki_h);
    const i128 with_half = i + half;
    return Tick{static_cast<i64>(p + floor_div(with_half, 32)), p, e, half, with_half};
  }
  void commit(const Tick& t, i64 u, i64 ua, i64 /*ff*/, bool& flag) {
    i128 next = t.with_half + t.half;
    if (ua != u) {
      if (c.anti_windup == AntiWindup::kTracking) {
        next += exact(clamp_bits(static_cast<i128>(ua) - u, 30, flag), c.track) * 4;
      } else if (c.anti_windup == AntiWindup::kClamping) {
        const i128 half_prev = exact(e_prev, c.ki_h);
        const i128 di = half_prev + t.half;
        if ((ua < u && di > 0) || (ua > u && di < 0)) next = t.with_half - half_prev;
      }
    }
    e_prev = t.e;
    i = clamp_wide(next, flag);
  }
  void resume(Tick& t, i64 target, bool& flag) {
    i = clamp_wide((static_cast<i128>(target) - t.p) * pow2(32) - t.half, flag);
    t.with_half = i + t.half;
    t.u = static_cast<i64>(t.p + floor_div(t.with_half, 32));
  }
  void manual(i64 r, i64 y, i64 /*ua*/, bool& flag) {
    filter(y, flag);
    e_prev = shifted_error(c, r);
  }
  void applied(i64 delta, bool& flag) {
    if (c.anti_windup == AntiWindup::kTracking) {
      i = clamp_wide(i + exact(clamp_bits(delta, 30, flag), c.track) * 4, flag);
    }
  }
  /// Order 2: v to the new filter's slope (or sigma), yf by the change of the ramp lag.
  void carry_filter(const Coefficients& k, bool& flag) {
    const auto same = [](const WideCoefficient& a, const WideCoefficient& b) {
      return a.mantissa == b.mantissa && a.shift == b.shift;
    };
    if (same(c.lag, k.lag) && same(c.slope, k.slope) && same(c.inv_slope, k.inv_slope) && c.sigma_exp == k.sigma_exp) {
      return;
    }
    const i64 v_old = A.raw(v);
    const i64 lag_old = product_any(v_old, c.lag.mantissa, c.lag.shift);
    i64 v_new = 0;
    if (c.slope.mantissa != 0 && k.inv_slope.mantissa != 0) {
      v_new = clamp_state(product_any2(v_old, c.slope, k.inv_slope), flag);
    } else {
      v_new = rescale_word(v_old, c.sigma_exp - k.sigma_exp, flag);
    }
    v = A.of(v_new);
    const i64 lag_new = product_any(v_new, k.lag.mantissa, k.lag.shift);
    yf = A.clamp_filtered(static_cast<i128>(yf) + A.of(sat32(static_cast<i128>(lag_new) - lag_old)), flag);
  }
  /// apply(): the law's command at r, p + I with I = i - ki h/2 e, carried to
  /// the new command format; i such that the new law gives it.
  void transfer(const Coefficients& k, i64 r, i64 /*ua*/, bool& flag) {
    const i128 law_old = static_cast<i128>(proportional(c, r)) * pow2(32) + i - exact(shifted_error(c, r), c.ki_h);
    if constexpr (N == 2) carry_filter(k, flag);
    const int d = c.command_exp - k.command_exp;
    i128 law = 0;
    if (d <= 0) {
      law = round_div(law_old, -d);
    } else {
      law = law_old * pow2(d);
      if (law > pow2(62) || law < -pow2(62)) {
        flag = true;
        law = law < 0 ? -pow2(62) : pow2(62);
      }
    }
    c = k;
    e_prev = shifted_error(c, r);
    i = clamp_wide(law - static_cast<i128>(proportional(c, r)) * pow2(32) + exact(e_prev, c.ki_h), flag);
  }
  void reset(i64 /*ua*/) { yf = v = e_prev = i = 0; }
};

/// The exact discrete PID runs the ADRC's law on its set's ADRC part.
template <int N>
struct PidfExactLaw : AdrcLaw<N> {
  using Coefficients = Q15PidfExactCoefficients<N>;
  using Base = AdrcLaw<N>;
  Coefficients exact_set{};

  void install(const Coefficients& k) {
    exact_set = k;
    Base::install(k.adrc);
  }
  void transfer(const Coefficients& k, i64 r, i64 ua, bool& flag) {
    Base::transfer(k.adrc, r, ua, flag);
    exact_set = k;
  }
  // The PID coordinates (the accessors).
  i64 yf() const { return product_any(this->A.raw(this->x1), exact_set.inv_dc.mantissa, exact_set.inv_dc.shift); }
  i64 yd() const {
    if constexpr (N == 1) return 0;
    return product_any(this->A.raw(this->x2), exact_set.inv_dc.mantissa, exact_set.inv_dc.shift);
  }
  i64 integral() const {
    i128 v = static_cast<i128>(this->A.raw(this->w)) -
             product_any(this->A.raw(this->x1), exact_set.preset1.mantissa, exact_set.preset1.shift);
    if constexpr (N == 2) {
      v -= product_any(this->A.raw(this->x2), exact_set.preset2.mantissa, exact_set.preset2.shift);
    }
    return sat32(v);
  }
  i64 feed() const {
    i128 fb = static_cast<i128>(integral()) - product_any(yf(), exact_set.kp.mantissa, exact_set.kp.shift);
    if constexpr (N == 2) fb -= product_any(yd(), exact_set.kd.mantissa, exact_set.kd.shift);
    return sat32(static_cast<i128>(this->u_model) - fb);
  }
};

// ---- The engine (adrc/internal/q15_engine.hpp) ------------------------------

/// Limits, manual mode and its resume tick, the rate limit from the last
/// output in whole LSB, the reports, configure / apply / retune / set_limits.
template <class Law>
struct Engine {
  using Coefficients = typename Law::Coefficients;
  Law law;
  Q15Limits limits{};
  i64 u_applied = 0;  // the limited command, command format
  i64 r_last = 0;     // Q15
  bool manual = false, resume = false, saturated = false, limited = false;

  explicit Engine(bool wide) { law.A.wide = wide; }
  int e() const { return law.command_exp(); }
  int k() const { return 15 - e(); }
  /// Q15 to the command format: exact.
  i64 to_command(i64 q) const { return q * (i64{1} << k()); }
  /// The command format to Q15: to nearest, ties up.
  i64 to_q15(i64 u) const { return static_cast<i64>(round_div(u, k())); }
  i64 clamp_limits(i64 u) const {
    const i64 lo = to_command(limits.u_min), hi = to_command(limits.u_max);
    return u < lo ? lo : (u > hi ? hi : u);
  }
  i64 applied_command() const { return to_q15(u_applied); }

  void configure(const Coefficients& c) {
    law.install(c);
    limits = c.limits;
    u_applied = clamp_limits(0);
    law.reset(u_applied);
    r_last = 0;
    manual = resume = saturated = limited = false;
  }
  /// One tick. The plain tick and the general path give the same bits: the
  /// plain one is taken only where the limits do not act.
  i64 step(i64 r, i64 y, i64 u_ff) {
    bool flag = false;
    const i64 rs = r * 8192, ys = y * 8192;  // Q15 to the signal format (raw / 2^28)
    if (manual) {
      const i64 ua = clamp_limits(u_applied);
      law.manual(rs, ys, ua, flag);
      limited = false;
      finish(r, ua, flag);
      return to_q15(ua);
    }
    const i64 ff = to_command(u_ff);
    law.observe(ys, flag);
    typename Law::Tick t = law.evaluate(rs);
    if (resume) {
      law.resume(t, u_applied - ff, flag);
      resume = false;
    }
    const i64 u = t.u + ff;
    i64 ua = u;
    if (limits.max_step != 0) {
      const i64 last = to_q15(u_applied);
      const i64 down = to_command(sat16(last - limits.max_step)), up = to_command(sat16(last + limits.max_step));
      ua = ua < down ? down : (ua > up ? up : ua);
    }
    ua = clamp_limits(ua);
    limited = ua != u;
    law.commit(t, u, ua, ff, flag);
    finish(r, ua, flag);
    return to_q15(ua);
  }
  void finish(i64 r, i64 ua, bool flag) {
    u_applied = ua;
    r_last = r;
    saturated = saturated || flag;
  }
  void set_applied_command(i64 u) {
    bool flag = false;
    const i64 a = to_command(u);
    law.applied(a - u_applied, flag);
    u_applied = a;
    saturated = saturated || flag;
  }
  void set_manual(i64 u) {
    manual = resume = true;
    u_applied = clamp_limits(to_command(u));
  }
  void set_automatic() { manual = false; }
  /// apply() (the set's limits) and retune() (`l`, the limits in force).
  void take(const Coefficients& c, const Q15Limits& l) {
    bool flag = false;
    const i64 ua = rescale_word(u_applied, e() - c.command_exp, flag);
    law.transfer(c, r_last * 8192, ua, flag);
    limits = l;
    u_applied = ua;
    saturated = saturated || flag;
  }
};

template <int N>
using Adrc = Engine<AdrcLaw<N>>;
template <int N>
using Pidf = Engine<PidfLaw<N>>;
template <int N>
using PidfExact = Engine<PidfExactLaw<N>>;

/// ADRC preset(y0, u0): the observer at rest at y0 under the limited command u0.
template <class Law>
void preset(Engine<Law>& m, i64 y0, i64 u0) {
  const i64 ua = m.clamp_limits(m.to_command(u0));
  m.law.rest(y0 * 8192, ua);
  m.u_applied = ua;
}

}  // namespace adrc::fuzz::model
