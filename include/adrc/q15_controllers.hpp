// adrc/q15_controllers.hpp: ADRC and PIDF of order 1 and 2 in integer
// arithmetic: Q15 signals in and out, 32-bit states, 16-bit coefficients with
// power-of-two exponents (adrc/q15_design.hpp makes them).
//
// Scaling and overflow behaviour (every step):
// - inputs r, y (Q15, 1.0 = full scale Y) and the applied command (Q15 of U)
//   are widened exactly to the state format (raw / 2^30, range +-2);
// - every product is mul_exact(): the exact 48-bit product of a 32-bit
//   value and a 16-bit mantissa, shifted right by the coefficient's exponent
//   with rounding to nearest (ties up), not saturated (64 bits);
// - every state's new value is summed exactly in 64 bits and saturated once
//   when it is stored (to int32, or the documented wider range of the
//   PIDF's integrator); a saturation sets saturated(). No partial sum is
//   saturated, and the coefficient formats bound every product, so no sum
//   can overflow and no input sequence can wrap a state;
// - the command is summed exactly in 64 bits and limited (rate, then
//   magnitude) in the controller's wide command format; the limited value
//   minus u_ff is what the observer (ADRC) sees, the limited value what the
//   integrator's tracking (PIDF) uses, and it is rounded to Q15 (ties up)
//   only for the output. No division, no floating point.
// Equations and the accuracy measured: docs/fixed-point.md.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "adrc/fixed_point.hpp"
#include "adrc/mode.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/status.hpp"
#include "adrc/units.hpp"

namespace adrc {

namespace internal {

/// x 2^16 + f: a state with its 16 extra fraction bits.
constexpr std::int64_t widen16(std::int32_t x, std::uint16_t f) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(static_cast<std::int64_t>(x)) << 16) + f;
}
/// c x with 16 more fraction bits: round(m x / 2^(s - 16)); for s < 16 the
/// rounded c x times 2^16, clamped to +-2^50 (beyond 2^34 the state saturates anyway).
template <typename X>
constexpr std::int64_t mul_exact16(Coefficient c, X x) {
  if (c.shift >= 16) return mul_exact(Coefficient{c.mantissa, static_cast<std::uint8_t>(c.shift - 16)}, x);
  std::int64_t v = mul_exact(c, x);
  constexpr std::int64_t kMax = std::int64_t{1} << 34;
  v = v > kMax ? kMax : (v < -kMax ? -kMax : v);
  return v * 65536;
}
/// The state of a wide value X (floor(X / 2^16), saturated: fraction 0) and its fraction.
constexpr std::int32_t store16(std::int64_t wide, std::uint16_t& f, bool& saturated) {
  bool s = false;
  const std::int32_t x = saturate_report(wide >> 16, s);
  f = s ? std::uint16_t{0} : static_cast<std::uint16_t>(static_cast<std::uint64_t>(wide) & 0xFFFFU);
  saturated = saturated || s;
  return x;
}

/// x * 2^k saturated to int32 (k <= 31), without shifting a negative value.
constexpr std::int32_t scale_pow2(std::int32_t x, int k) {
  const auto shifted = static_cast<std::int32_t>(static_cast<std::uint32_t>(x) << k);
  if ((shifted >> k) == x) return shifted;  // nothing but sign bits shifted out
  return x < 0 ? INT32_MIN : INT32_MAX;
}

/// v in a command format with e fractional bits to one with e + d fractional
/// bits (d may be negative: rounded to nearest, ties up), saturated.
constexpr std::int32_t rescale_command(std::int32_t v, int d) {
  if (d >= 0) return scale_pow2(v, d);
  return static_cast<std::int32_t>((static_cast<std::int64_t>(v) + (std::int64_t{1} << (-d - 1))) >> -d);
}

/// A 64-bit value in a command format with e fractional bits to e + d
/// fractional bits: exact for d >= 0 (|v| < 2^49, d <= 13: below 2^62),
/// rounded to nearest (ties up) for d < 0. The integrators', feeds' and
/// command sums' change of format in apply().
///
/// On the two 32-bit words (|d| <= 31): GCC's 64-bit shifts by a variable
/// amount also handle amounts of 32 and more (a library call on ARMv6-M).
/// The rounding is floor(v / 2^k) plus bit k - 1 of v (k = -d): the carry
/// of v + 2^(k-1) into bit k.
constexpr std::int64_t rescale_command_wide(std::int64_t v, int d) {
  const auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(v));
  const auto hi = static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) >> 32);
  if (d > 0) return from_words(static_cast<std::int32_t>((hi << d) | (lo >> (32 - d))), lo << d);
  if (d < 0) {
    const int k = -d;
    const std::int64_t down = from_words(static_cast<std::int32_t>(hi) >> k, (lo >> k) | (hi << (32 - k)));
    return down + ((lo >> (k - 1)) & 1U);
  }
  return v;
}

/// rescale_command_wide() of an int32, saturated to int32 and reported
/// (`saturated` set when that changed the value): in 32 bits, |d| <= 31.
constexpr std::int32_t rescale_command_report(std::int32_t v, int d, bool& saturated) {
  if (d >= 0) {
    const auto shifted = static_cast<std::int32_t>(static_cast<std::uint32_t>(v) << d);
    if ((shifted >> d) == v) return shifted;  // nothing but sign bits shifted out
    saturated = true;
    return v < 0 ? INT32_MIN : INT32_MAX;
  }
  const int k = -d;
  return (v >> k) + ((v >> (k - 1)) & 1);  // |v >> k| <= 2^30: no overflow
}

/// Limits in a command format with e fractional bits to one with e + d
/// (|d| <= 13, the formats' range). The bounds are whole Q15 values of U, so
/// they convert exactly; the rate step is rescaled (rounded to nearest, ties
/// up, saturated). kRateLimitTooSmall, and `out` unchanged, when a rate limit
/// would round to no step at all.
constexpr Status convert_limits(const Q15Limits& in, int d, Q15Limits& out) {
  const std::int32_t step = in.max_step == 0 ? 0 : rescale_command(in.max_step, d);
  if (in.max_step != 0 && step <= 0) return Status::kRateLimitTooSmall;
  out.u_min = rescale_command(in.u_min, d);
  out.u_max = rescale_command(in.u_max, d);
  out.max_step = step;
  return Status::kOk;
}

/// A coefficient in its documented format (fixed_point.hpp).
constexpr bool coefficient_in_format(const Coefficient& c) {
  return c.mantissa >= -32767 && c.shift <= 62;
}

/// A wide coefficient in its format, below 2^15 in magnitude (shift >= 16,
/// or zero): so that each product is below 2^46 for a state-format input and
/// 2^62 for a 64-bit input below 2^47, and the sums cannot overflow int64.
constexpr bool coefficient_in_format(const WideCoefficient& c) {
  return c.mantissa == 0 || (c.shift >= 16 && c.shift <= 62);
}

/// Limits a controller can use: u_min < u_max inside the command format's
/// full scale [-1, 1), a non-negative step. frac_bits <= 30 (every
/// format's): 2^frac_bits is formed in 32 bits.
constexpr bool limits_in_format(const Q15Limits& l, int frac_bits) {
  const std::int32_t full = std::int32_t{1} << frac_bits;
  return l.u_min < l.u_max && l.u_min >= -full && l.u_max < full && l.max_step >= 0;
}

/// Limits from design_q15_limits() (state format) for a controller whose
/// command format has 30 - command_exp fractional bits: the set's status,
/// kInvalidLimits (bounds outside full scale or crossed) or
/// kRateLimitTooSmall (convert_limits()); `out` is written only on kOk.
constexpr Status limits_for_format(const Designed<Q15Limits>& limits, int command_exp, Q15Limits& out) {
  if (limits.status != Status::kOk) return limits.status;
  if (!limits_in_format(limits.coefficients, kStateFracBits)) return Status::kInvalidLimits;
  return convert_limits(limits.coefficients, -command_exp, out);
}

/// What a Q15Adrc can run without undefined behaviour: design_q15_adrc()
/// only makes such sets; a set made by hand is checked against the same rules.
template <int Order>
constexpr Status check_coefficients(const Q15AdrcCoefficients<Order>& c) {
  const bool ok = coefficient_in_format(c.a12) && coefficient_in_format(c.c1) && coefficient_in_format(c.c2) &&
                  coefficient_in_format(c.l1) && coefficient_in_format(c.l2) && coefficient_in_format(c.lw) &&
                  coefficient_in_format(c.kr) && coefficient_in_format(c.kv);
  if (!ok) return Status::kQ15CoefficientOverflow;
  if (c.tau_exp > 12) return Status::kQ15StateOverflow;
  // c1 tau and c2 tau (the disturbance's weight in the observer) keep the
  // mantissa with the shift reduced by tau_exp: it must stay >= 0.
  if (!disturbance_weight_in_format(c.c1, c.tau_exp) || (Order == 2 && !disturbance_weight_in_format(c.c2, c.tau_exp))) {
    return Status::kQ15CoefficientOverflow;
  }
  return limits_in_format(c.limits, kStateFracBits) ? Status::kOk : Status::kInvalidLimits;
}

template <int Order>
constexpr Status check_coefficients(const Q15PidfCoefficients<Order>& c) {
  const bool ok = coefficient_in_format(c.fb) && coefficient_in_format(c.a01) && coefficient_in_format(c.a11m1) &&
                  coefficient_in_format(c.b1) && coefficient_in_format(c.kih) && coefficient_in_format(c.kpb) &&
                  coefficient_in_format(c.kp) && coefficient_in_format(c.kv) && coefficient_in_format(c.track) &&
                  coefficient_in_format(c.lag) && coefficient_in_format(c.slope) &&
                  coefficient_in_format(c.inv_slope);
  if (!ok) return Status::kQ15CoefficientOverflow;
  if (c.command_exp > 13) return Status::kQ15StateOverflow;
  return limits_in_format(c.limits, kStateFracBits - c.command_exp) ? Status::kOk : Status::kInvalidLimits;
}

/// A design's status, or, for a design that claims kOk, its coefficients' check.
template <typename Coefficients>
constexpr Status check_design(const Q15Design<Coefficients>& d) {
  return d.status != Status::kOk ? d.status : check_coefficients(d.coefficients);
}

/// Coefficients packed for a controller instance: the 16-bit mantissas and
/// the 8-bit shifts in two arrays, 3 bytes a coefficient where a Coefficient
/// takes 4 with its padding. The values are the design's, unchanged.
template <std::size_t N>
struct PackedCoefficients {
  std::array<std::int16_t, N> mantissa{};
  std::array<std::uint8_t, N> shift{};

  [[nodiscard]] constexpr Coefficient operator[](std::size_t i) const { return Coefficient{mantissa[i], shift[i]}; }

  /// Slot i holds the member slots[i] of a coefficient set: pack() copies
  /// the first N of them in, unpack() back out (one table names the slots
  /// for both directions).
  /// pack() is unrolled (a fold over the slots: constant offsets, two
  /// loads and two stores a slot, where a loop reads the member offsets
  /// from the table); `Slots` is the table, a static constexpr member.
  template <const auto& Slots, typename Set>
  constexpr void pack(const Set& c) {
    static_assert(Slots.size() >= N, "a slot table names every packed slot");
    pack_slots<Slots>(c, std::make_index_sequence<N>{});
  }
  template <typename Set, std::size_t M>
  constexpr void unpack(Set& c, const std::array<Coefficient Set::*, M>& slots) const {
    static_assert(M >= N, "a slot table names every packed slot");
    for (std::size_t i = 0; i < N; ++i) c.*slots[i] = (*this)[i];
  }

 private:
  template <const auto& Slots, typename Set, std::size_t... I>
  constexpr void pack_slots(const Set& c, std::index_sequence<I...> /*slots*/) {
    ((mantissa[I] = (c.*Slots[I]).mantissa, shift[I] = (c.*Slots[I]).shift), ...);
  }
};

/// The magnitude limit alone, in the command format (manual commands).
constexpr std::int32_t clamp_command(std::int32_t u, const Q15Limits& l) {
  return u < l.u_min ? l.u_min : (u > l.u_max ? l.u_max : u);
}

/// Rate, then magnitude limit, in the command format.
constexpr std::int32_t limit_command(std::int32_t u, std::int32_t u_prev, const Q15Limits& l) {
  if (l.max_step != 0) {
    const std::int64_t du = static_cast<std::int64_t>(u) - u_prev;
    if (du > l.max_step) u = u_prev + l.max_step;         // cannot overflow: u_prev + step <= u
    else if (du < -l.max_step) u = u_prev - l.max_step;
  }
  return clamp_command(u, l);
}

/// x (a state scaled by 2^-e) in the scale 2^-(e - d): x 2^d, rounded to
/// nearest (ties up) for d < 0, saturated (reported) for d > 0. For a
/// re-tune that changes a state's power-of-two scale (sigma_exp).
constexpr std::int32_t rescale_state(std::int32_t x, int d, bool& saturated) {
  if (d == 0) return x;
  if (d < 0) {
    if (d < -62) return 0;
    return static_cast<std::int32_t>((static_cast<std::int64_t>(x) + (std::int64_t{1} << (-d - 1))) >> -d);
  }
  if (d > 31) {
    if (x == 0) return 0;
    saturated = true;
    return x < 0 ? INT32_MIN : INT32_MAX;
  }
  return saturate_report(times_pow2(x, d), saturated);
}

/// The same for an exact 64-bit command: identical to limiting u saturated
/// to int32 (the limits lie inside int32 and the rate limit moves from
/// u_prev by at most max_step), without forming the saturated value.
constexpr std::int32_t limit_command_wide(std::int64_t u, std::int32_t u_prev, const Q15Limits& l) {
  if (l.max_step != 0) {
    const std::int64_t du = u - u_prev;
    if (du > l.max_step) u = static_cast<std::int64_t>(u_prev) + l.max_step;
    else if (du < -static_cast<std::int64_t>(l.max_step)) u = static_cast<std::int64_t>(u_prev) - l.max_step;
  }
  if (u < l.u_min) return l.u_min;
  if (u > l.u_max) return l.u_max;
  return static_cast<std::int32_t>(u);
}

/// Command format (frac_bits fractional bits, 16..30) to Q15, rounded to
/// nearest, ties up, saturated to Q15. u must lie within the format's full
/// scale, |u| <= 2^frac_bits, as every limited command does
/// (limits_in_format): then u + 2^(frac_bits - 16) cannot overflow, and the
/// sum and shift are plain 32-bit operations (an arithmetic shift right).
constexpr Q15 command_to_q15(std::int32_t u, int frac_bits) {
  const int shift = frac_bits - 15;
  return Q15::from_raw(saturate_i16((u + (std::int32_t{1} << (shift - 1))) >> shift));
}

}  // namespace internal

/// Q15 ADRC of order 1 or 2. Same calling rules as the floating-point Adrc.
///
/// Feed-forward: u_ff is added to the command before limiting, and the
/// observer is fed the command the control law is responsible for,
/// u_model = u_applied - u_ff (a constant u_ff then leaves the steady state
/// at y = r, and ADRC + u_ff equals PIDF + u_ff).
///
/// Saturation report: saturated() is a sticky flag, set when a state (x1,
/// x2, w, the observer's internal prediction) saturated to its int32 range
/// in a tick or in retune() (the preset w); u_model = u_applied - u_ff
/// cannot saturate. The command limits acting, or the unlimited
/// command exceeding the state format before it is limited, do not set it.
/// clear_saturation() clears it; configure() too.
template <int Order>
class Q15Adrc {
  static_assert(Order == 1 || Order == 2, "ADRC order must be 1 or 2");

 public:
  static constexpr int kOrder = Order;
  using Coefficients = Q15AdrcCoefficients<Order>;

  /// design_q15_adrc() for this order (constexpr), as the float controllers' design().
  [[nodiscard]] static constexpr Q15Design<Coefficients> design(const AdrcDesign& design, Seconds sample_period,
                                                                const Q15Scaling& scaling,
                                                                const OutputLimits<double>& limits = {}) {
    return design_q15_adrc<Order>(design, sample_period, scaling, limits);
  }

  /// Takes a design from design_q15_adrc(); a failed design is refused with
  /// its status and nothing changes. Resets the state and the saturation flag.
  [[nodiscard]] constexpr Status configure(const Q15Design<Coefficients>& design) {
    const Status status = internal::check_design(design);
    if (status != Status::kOk) return status;
    load(design.coefficients);
    x_ = {};
    frac_ = {};
    w_ = 0;
    u_applied_ = internal::clamp_command(0, limits_);  // inside the limits from the start, as the float controllers
    u_model_ = u_applied_;
    r_last_ = 0;
    mode_ = Mode::kAutomatic;
    resume_ = false;
    saturated_ = false;
    return Status::kOk;
  }

  /// New coefficients while running, in O(1) (integer arithmetic only): x2
  /// is carried over to the new sigma (order 2), and w is preset so that the
  /// command at the last reference and the current estimate does not change
  /// (u_model, the command without the last u_ff, is what the new w
  /// reproduces, so the change is bumpless with u_ff active too, in a
  /// transient as in steady state: within one unit of w, below 1 LSB of u).
  /// The set's limits replace the old ones. On an error nothing changes.
  [[nodiscard]] constexpr Status apply(const Q15Design<Coefficients>& design) {
    const Status status = internal::check_design(design);
    if (status != Status::kOk) return status;
    install(design.coefficients, design.coefficients.limits);
    return Status::kOk;
  }

  /// apply() with the limits in force kept (the set's own are ignored), as
  /// the float controllers' retune(): a new tuning, the same actuator.
  [[nodiscard]] constexpr Status retune(const Q15Design<Coefficients>& design) {
    const Status status = internal::check_design(design);
    if (status != Status::kOk) return status;
    install(design.coefficients, limits_);
    return Status::kOk;
  }

  /// New limits while running, from design_q15_limits() (the state format
  /// is this controller's command format: installed as they are), O(1); the
  /// state is kept, the next tick's command obeys them. A set whose status
  /// is not kOk, or whose bounds are outside full scale or crossed, is
  /// refused with that status (kInvalidLimits) and nothing changes.
  [[nodiscard]] constexpr Status set_limits(const Designed<Q15Limits>& limits) {
    return internal::limits_for_format(limits, 0, limits_);
  }
  /// The limits in force (state format).
  [[nodiscard]] constexpr Q15Limits limits() const { return limits_; }

  /// One tick: returns the applied command (Q15 of U). u_ff is added before
  /// limiting; the observer sees the limited command minus u_ff.
  ///
  /// Order 2 with Coefficients::fraction_bits (high sample rates): x1 and x2
  /// carry 16 more fraction bits (internal::mul_exact16, internal::store16):
  /// the increments are summed at 2^-16 of a state unit, the state keeps the
  /// floor, its fraction the rest; e = y - round(p).
  ///
  /// Scaling and overflow behaviour: every product is exact (mul_exact(),
  /// rounded to nearest, ties up); each state's new value is summed in 64
  /// bits and saturated once (saturate_report(): sets saturated()). The
  /// disturbance term enters the observer through c1 tau and c2 tau (the
  /// same mantissas, shifts reduced by tau_exp), so tau w is never formed in
  /// 32 bits. The command kr (r - x1) - kv x2 + tau w + u_ff is summed
  /// exactly in 64 bits, saturated to the state format's int32 range (the
  /// limits lie inside it, so this changes no limited value) and limited.
  constexpr Q15 step(Q15 r, Q15 y, Q15 u_ff = Q15{}) {
    const std::int32_t sy = q15_to_state(y.raw());
    r_last_ = r.raw();
    if (mode_ == Mode::kManual) return step_manual(sy);
    bool sat = false;
    if constexpr (Order == 2) {
      if (wide_) observe_with_fraction(sy, sat);
      else observe(sy, sat);
    } else {
      observe(sy, sat);
    }
    const std::int32_t ff = q15_to_state(u_ff.raw());
    if (__builtin_expect(resume_ ? 1 : 0, 0) != 0) resume_from_applied(r.raw(), ff);
    const std::int64_t u = command_without_w(r.raw()) + internal::times_pow2(w_, exp_[0]) + ff;
    u_applied_ = internal::limit_command_wide(u, u_applied_, limits_);
    // |u_applied| <= 2^30 and |ff| <= 2^30 with u_max, ff < 2^30: the difference fits.
    u_model_ = u_applied_ - ff;
    saturated_ = saturated_ || sat;
    return applied_command();
  }

  /// The command really applied last tick (external limit): u_model moves
  /// by the same amount (the last tick's u_ff stays what it was).
  constexpr void set_applied_command(Q15 u) {
    const std::int32_t applied = q15_to_state(u.raw());
    u_model_ = internal::saturate_report(static_cast<std::int64_t>(u_model_) + applied - u_applied_, saturated_);
    u_applied_ = applied;
  }

  /// Manual mode: step() applies u (magnitude-limited) and presets the
  /// observer; there is no u_ff in manual mode (u_model = u).
  /// The first automatic tick after manual mode continues from the manual
  /// command (within one unit of w, below 1 LSB of u), as in every family.
  constexpr void set_manual(Q15 u) {
    mode_ = Mode::kManual;
    resume_ = true;
    u_applied_ = internal::clamp_command(q15_to_state(u.raw()), limits_);
    u_model_ = u_applied_;
  }
  constexpr void set_automatic() { mode_ = Mode::kAutomatic; }
  [[nodiscard]] constexpr Mode mode() const { return mode_; }

  /// Presets the observer for a bumpless start at y0 with command u0 (no u_ff).
  constexpr void preset(Q15 y0, Q15 u0) {
    x_[0] = q15_to_state(y0.raw());
    if constexpr (Order == 2) x_[1] = 0;
    frac_ = {};
    u_applied_ = q15_to_state(u0.raw());
    u_model_ = u_applied_;
    w_ = u_model_ >> exp_[0];
  }

  /// True when a state saturated since configure() or clear_saturation().
  [[nodiscard]] constexpr bool saturated() const { return saturated_; }
  constexpr void clear_saturation() { saturated_ = false; }

  /// The applied command rounded to Q15 (what step() returned).
  [[nodiscard]] constexpr Q15 applied_command() const { return internal::command_to_q15(u_applied_, kStateFracBits); }
  /// Raw states in the state format: x1 (y/Y), x2 (order 2), w (scaled disturbance).
  [[nodiscard]] constexpr std::int32_t x1() const { return x_[0]; }
  [[nodiscard]] constexpr std::int32_t x2() const {
    if constexpr (Order == 2) return x_[1];
    return 0;
  }
  [[nodiscard]] constexpr std::int32_t w() const { return w_; }
  /// The command the observer uses: the limited command minus the last tick's u_ff.
  [[nodiscard]] constexpr std::int32_t model_command() const { return u_model_; }
  /// The coefficients in use (the slots order 1 does not use read 0).
  [[nodiscard]] constexpr Coefficients coefficients() const {
    Coefficients c;
    k_.unpack(c, kSlots);
    c.tau_exp = exp_[0];
    if constexpr (Order == 2) c.sigma_exp = exp_[1];
    c.fraction_bits = wide_;
    c.limits = limits_;
    return c;
  }

 private:
  /// The first automatic tick after manual mode: w is preset so that the
  /// command (with this tick's u_ff) equals the applied one, at this tick's
  /// reference and estimate; out of line (once per switch).
  [[gnu::cold, gnu::noinline]] constexpr void resume_from_applied(std::int16_t r, std::int32_t ff) {
    const std::int64_t rest = static_cast<std::int64_t>(u_applied_) - ff - command_without_w(r);
    const int shift = exp_[0];
    const std::int64_t half = shift > 0 ? (std::int64_t{1} << (shift - 1)) : 0;  // round to nearest
    w_ = internal::saturate_report((rest + half) >> shift, saturated_);
    resume_ = false;
  }

  /// The manual-mode tick, out of line (GCC then inlines step()'s automatic path).
  [[gnu::cold, gnu::noinline]] constexpr Q15 step_manual(std::int32_t sy) {
    // Limits may have changed (retune) or set_applied_command() reported a
    // value outside them since set_manual(): the output obeys the limits in force.
    u_applied_ = internal::clamp_command(u_applied_, limits_);
    u_model_ = u_applied_;
    x_[0] = sy;
    if constexpr (Order == 2) x_[1] = 0;
    frac_ = {};
    w_ = u_model_ >> exp_[0];
    return applied_command();
  }

  // Slots of k_: the four gains of order 1, then the four order 2 adds.
  static constexpr std::size_t kC1 = 0, kL1 = 1, kLw = 2, kKr = 3, kA12 = 4, kC2 = 5, kL2 = 6, kKv = 7;
  static constexpr std::array<Coefficient Coefficients::*, 8> kSlots{
      &Coefficients::c1, &Coefficients::l1, &Coefficients::lw, &Coefficients::kr,
      &Coefficients::a12, &Coefficients::c2, &Coefficients::l2, &Coefficients::kv};

  /// apply()'s work: the new coefficients and `limits`, bumpless (see apply()).
  constexpr void install(const Coefficients& c, const Q15Limits& limits) {
    const Q15Limits kept = limits;  // `limits` may be limits_ itself
    if constexpr (Order == 2) {  // x2 = y'/(Y sigma): carried over to the new sigma
      x_[1] = internal::rescale_state(x_[1], exp_[1] - c.sigma_exp, saturated_);
      frac_[1] = 0;  // the fraction below one unit of the old scale is dropped
    }
    load(c);
    limits_ = kept;
    preset_disturbance(r_last_);
  }
  constexpr void load(const Coefficients& c) {
    k_.template pack<kSlots>(c);
    exp_[0] = c.tau_exp;
    if constexpr (Order == 2) exp_[1] = c.sigma_exp;
    wide_ = Order == 2 && c.fraction_bits;
    // check_coefficients() guarantees c1.shift, c2.shift >= tau_exp (or a zero mantissa).
    w_shift_[0] = internal::disturbance_shift(c.c1, c.tau_exp);
    if constexpr (Order == 2) w_shift_[1] = internal::disturbance_shift(c.c2, c.tau_exp);
    limits_ = c.limits;
  }
  /// The observer's tick on the plain states: prediction p (and x2), e = y - p, correction.
  constexpr void observe(std::int32_t sy, bool& sat) {
    const Coefficient c1 = k_[kC1];
    const Coefficient c1w{c1.mantissa, w_shift_[0]};  // c1 tau
    std::int64_t p = static_cast<std::int64_t>(x_[0]) + mul_exact(c1, u_model_) - mul_exact(c1w, w_);
    if constexpr (Order == 2) {
      p += mul_exact(k_[kA12], x_[1]);
      const Coefficient c2 = k_[kC2];
      const Coefficient c2w{c2.mantissa, w_shift_[1]};  // c2 tau
      x_[1] = internal::saturate_report(
          static_cast<std::int64_t>(x_[1]) + mul_exact(c2, u_model_) - mul_exact(c2w, w_), sat);
    }
    const std::int32_t p1 = internal::saturate_report(p, sat);
    // e = y - p1, |e| < 3 2^30: in 32 bits unless p1 is beyond +-1 full
    // scale opposite to y (then the same products in 64 bits, out of line).
    std::int32_t e = 0;
    if (!__builtin_sub_overflow(sy, p1, &e)) {
      correct(p1, e, sat);
    } else {
      correct_wide(p1, static_cast<std::int64_t>(sy) - p1, sat);
    }
  }
  /// The same with x1 and x2 carrying 16 more fraction bits (order 2 with
  /// Coefficients::fraction_bits).
  constexpr void observe_with_fraction(std::int32_t sy, bool& sat) {
    if constexpr (Order == 2) {
      const Coefficient c1 = k_[kC1];
      const Coefficient c1w{c1.mantissa, w_shift_[0]};  // c1 tau
      // Per-tick increments far below one state unit at high sample rates
      // (docs/fixed-point.md): summed at 2^-16 of a unit.
      const Coefficient c2 = k_[kC2];
      const Coefficient c2w{c2.mantissa, w_shift_[1]};  // c2 tau
      const std::int64_t p = internal::widen16(x_[0], frac_[0]) + internal::mul_exact16(c1, u_model_) -
                             internal::mul_exact16(c1w, w_) + internal::mul_exact16(k_[kA12], x_[1]);
      const std::int64_t q2 = internal::widen16(x_[1], frac_[1]) + internal::mul_exact16(c2, u_model_) -
                              internal::mul_exact16(c2w, w_);
      const std::int32_t p1 = internal::saturate_report((p + 32768) >> 16, sat);
      const std::int64_t e = static_cast<std::int64_t>(sy) - p1;
      x_[0] = internal::store16(p + internal::mul_exact16(k_[kL1], e), frac_[0], sat);
      x_[1] = internal::store16(q2 + internal::mul_exact16(k_[kL2], e), frac_[1], sat);
      w_ = internal::saturate_report(w_ - mul_exact(k_[kLw], e), sat);
    }
  }

  /// The observer's correction by e = y - p1: x1, (x2,) w (plain states).
  template <typename Error>
  constexpr void correct(std::int32_t p1, Error e, bool& sat) {
    x_[0] = internal::saturate_report(p1 + mul_exact(k_[kL1], e), sat);
    if constexpr (Order == 2) x_[1] = internal::saturate_report(x_[1] + mul_exact(k_[kL2], e), sat);
    w_ = internal::saturate_report(w_ - mul_exact(k_[kLw], e), sat);
  }
  [[gnu::cold, gnu::noinline]] constexpr void correct_wide(std::int32_t p1, std::int64_t e, bool& sat) {
    correct(p1, e, sat);
  }
  /// kr (r - x1) - kv x2, exact in 64 bits (r - x1 in 32 bits unless x1 is
  /// beyond +-1 full scale opposite to r).
  constexpr std::int64_t command_without_w(std::int16_t r) const {
    std::int32_t d = 0;
    std::int64_t u = !__builtin_sub_overflow(q15_to_state(r), x_[0], &d)
                         ? mul_exact(k_[kKr], d)
                         : mul_exact(k_[kKr], static_cast<std::int64_t>(q15_to_state(r)) - x_[0]);
    if constexpr (Order == 2) u -= mul_exact(k_[kKv], x_[1]);
    return u;
  }
  constexpr void preset_disturbance(std::int16_t r) {
    const std::int64_t rest = u_model_ - command_without_w(r);
    w_ = internal::saturate_report(rest >> exp_[0], saturated_);
  }

  std::array<std::int32_t, Order> x_{};  // x1, then x2 (order 2)
  std::int32_t w_ = 0;
  std::array<std::uint16_t, Order == 2 ? 2 : 0> frac_{};  // x1, x2 below one state unit (order 2)
  std::int32_t u_applied_ = 0;  // limited command, state format
  std::int32_t u_model_ = 0;    // u_applied - u_ff of the last tick, state format: what the observer sees
  internal::PackedCoefficients<Order == 1 ? 4U : 8U> k_{};
  Q15Limits limits_{};
  std::int16_t r_last_ = 0;
  std::array<std::uint8_t, Order> exp_{};  // tau_exp, then sigma_exp (order 2)
  std::array<std::uint8_t, Order> w_shift_{};  // shifts of c1 tau, c2 tau (order 2)
  Mode mode_ = Mode::kAutomatic;
  bool saturated_ = false;
  bool wide_ = false;  // order 2 with fraction_bits: x1, x2 carry frac_
  bool resume_ = false;  // set by set_manual(): the next automatic tick continues from u_applied
};

/// Q15 PIDF of order 1 (PI, first-order filter) or 2 (PID, second-order filter).
///
/// The integrator is 64 bits wide (command format, range +-2^kIntegralBits):
/// with tracking it holds u_applied - u_ff - (kp b r - kp yf - kd yf'),
/// which a 32-bit word cannot hold when kd yf' is large (docs/fixed-point.md).
///
/// Saturation report: saturated() is a sticky flag, set when a state (yf,
/// v = yf'/(Y sigma)) saturated to its int32 range, or the
/// integrator to +-2^kIntegralBits (only without tracking: with it, it
/// stays below 3 2^46 + 2^31), in a tick or in retune() / set_applied_command(); the command
/// limits acting, or the unlimited command exceeding the command format
/// before it is limited, do not set it. clear_saturation() clears it;
/// configure() too.
template <int Order>
class Q15Pidf {
  static_assert(Order == 1 || Order == 2, "PIDF order must be 1 or 2");

 public:
  static constexpr int kOrder = Order;
  using Coefficients = Q15PidfCoefficients<Order>;

  /// design_q15_pidf() for this order (constexpr), from an ADRC design or raw gains.
  [[nodiscard]] static constexpr Q15Design<Coefficients> design(const AdrcDesign& design, Seconds sample_period,
                                                                const Q15Scaling& scaling,
                                                                const OutputLimits<double>& limits = {},
                                                                AntiWindup anti_windup = AntiWindup::kTracking) {
    return design_q15_pidf<Order>(design, sample_period, scaling, limits, anti_windup);
  }
  [[nodiscard]] static constexpr Q15Design<Coefficients> design(const PidfGains& gains, Seconds sample_period,
                                                                const Q15Scaling& scaling,
                                                                const OutputLimits<double>& limits = {},
                                                                AntiWindup anti_windup = AntiWindup::kTracking) {
    return design_q15_pidf<Order>(gains, sample_period, scaling, limits, anti_windup);
  }

  [[nodiscard]] constexpr Status configure(const Q15Design<Coefficients>& design) {
    const Status status = internal::check_design(design);
    if (status != Status::kOk) return status;
    load(design.coefficients);
    f_ = {};
    integral_ = e_prev_ = 0;
    u_applied_ = internal::clamp_command(0, limits_);  // inside the limits from the start
    r_last_ = 0;
    resume_ = false;
    mode_ = Mode::kAutomatic;
    saturated_ = false;
    return Status::kOk;
  }

  /// New coefficients while running; v = yf'/(Y sigma) is carried over to
  /// the new sigma (order 2), and the integrator absorbs the change of the
  /// proportional and derivative terms at the last reference (u_ff is
  /// outside the integrator and needs nothing): bumpless in a transient as
  /// in steady state. O(1), integer arithmetic only; the set's limits
  /// replace the old ones. On an error nothing changes.
  [[nodiscard]] constexpr Status apply(const Q15Design<Coefficients>& design) {
    const Status status = internal::check_design(design);
    if (status != Status::kOk) return status;
    install(design.coefficients, design.coefficients.limits);
    return Status::kOk;
  }

  /// apply() with the limits in force kept (converted to the set's command
  /// format; the set's own limits are ignored), as the float controllers'
  /// retune(). kRateLimitTooSmall, nothing changed, when the rate limit in
  /// force rounds to no step in the new format.
  [[nodiscard]] constexpr Status retune(const Q15Design<Coefficients>& design) {
    Status status = internal::check_design(design);
    if (status != Status::kOk) return status;
    Q15Limits kept{};
    status = internal::convert_limits(limits_, command_exp_ - design.coefficients.command_exp, kept);
    if (status != Status::kOk) return status;
    install(design.coefficients, kept);
    return Status::kOk;
  }

  /// New limits while running, from design_q15_limits() (state format),
  /// converted to the command format in O(1) (the rate step rounded to it);
  /// the state is kept, the next tick's command obeys them. Refused with
  /// the set's status, kInvalidLimits (bounds outside full scale or
  /// crossed) or kRateLimitTooSmall (the step rounds to nothing), and
  /// nothing changes.
  [[nodiscard]] constexpr Status set_limits(const Designed<Q15Limits>& limits) {
    return internal::limits_for_format(limits, command_exp_, limits_);
  }
  /// The limits in force (command format: raw / 2^(30 - command_exp) of U).
  [[nodiscard]] constexpr Q15Limits limits() const { return limits_; }

  /// One tick. Scaling and overflow behaviour: every product is exact
  /// (mul_exact()); each state's new value is summed in 64 bits and
  /// saturated once (saturate_report(): sets saturated()). The command
  /// kp b r - kp yf - kd yf' + I + u_ff is summed exactly in 64 bits,
  /// saturated to int32 and limited; tracking adds u_applied - u with the
  /// exact u, so the integrator holds u_applied - u_ff - (P and D terms).
  constexpr Q15 step(Q15 r, Q15 y, Q15 u_ff = Q15{}) {
    const std::int32_t sy = q15_to_state(y.raw());
    const std::int32_t sr = q15_to_state(r.raw());
    bool sat = false;
    // e = y - yf in 32 bits unless yf has left +-1 full scale opposite to y
    // (order 2's overshoot): then in 64 bits, out of line.
    std::int32_t e = 0;
    if (!__builtin_sub_overflow(sy, f_[0], &e)) {
      filter(e, sat);
    } else {
      filter_wide(static_cast<std::int64_t>(sy) - f_[0], sat);
    }
    r_last_ = r.raw();
    const std::int64_t error = static_cast<std::int64_t>(sr) - f_[0];
    if (mode_ == Mode::kManual) return step_manual(error, sat);
    const std::int64_t p = proportional(r.raw());
    // Trapezoidal integration: kih = ki h Y / (2 U) times e(k) + e(k-1).
    const std::int64_t di = mul_exact(k_[kKih], error + e_prev_);
    e_prev_ = error;
    std::int64_t integral_sum = integral_;
    const bool resumed = resume_;
    if (resume_) {  // first automatic tick: continue from the manual command (u_ff included)
      integral_sum = static_cast<std::int64_t>(u_applied_) - p - di - to_command(u_ff.raw());
      resume_ = false;
    }
    integral_sum += di;
    const std::int64_t u = p + integral_sum + to_command(u_ff.raw());
    u_applied_ = internal::limit_command_wide(u, u_applied_, limits_);
    if (u == u_applied_) {
      // Not limited (every tick of a loop inside its limits): nothing to track or clamp.
    } else if (anti_windup_ == AntiWindup::kTracking) {
      // Tracking: the integrator absorbs h / Tt of what the limits removed
      // (the difference held to +-2^47, the range of mul_exact(); beyond it
      // the integrator saturates anyway).
      integral_sum += mul_exact(track_, internal::saturate_report_wide(static_cast<std::int64_t>(u_applied_) - u, 47, sat));
    } else if (anti_windup_ == AntiWindup::kClamping && !resumed &&
               ((u_applied_ < u && di > 0) || (u_applied_ > u && di < 0))) {
      integral_sum -= di;  // this tick's integration would push the command further into the limit
    }
    integral_ = saturate_integral(integral_sum, sat);
    saturated_ = saturated_ || sat;
    return applied_command();
  }

  /// The command really applied last tick (external limit); with tracking
  /// the integrator follows it.
  constexpr void set_applied_command(Q15 u) {
    const std::int32_t applied = to_command(u.raw());
    if (anti_windup_ == AntiWindup::kTracking) {
      integral_ = saturate_integral(integral_ + mul_exact(track_, static_cast<std::int64_t>(applied) - u_applied_),
                                    saturated_);
    }
    u_applied_ = applied;
  }
  constexpr void set_manual(Q15 u) {
    mode_ = Mode::kManual;
    resume_ = true;
    u_applied_ = internal::clamp_command(to_command(u.raw()), limits_);
  }
  constexpr void set_automatic() { mode_ = Mode::kAutomatic; }
  [[nodiscard]] constexpr Mode mode() const { return mode_; }

  /// True when a state saturated since configure() or clear_saturation().
  [[nodiscard]] constexpr bool saturated() const { return saturated_; }
  constexpr void clear_saturation() { saturated_ = false; }

  /// The applied command rounded to Q15 (what step() returned).
  [[nodiscard]] constexpr Q15 applied_command() const {
    return internal::command_to_q15(u_applied_, kStateFracBits - command_exp_);
  }
  /// yf (state format: yf / Y).
  [[nodiscard]] constexpr std::int32_t filtered_measurement() const { return f_[0]; }
  /// v = yf' / (Y sigma) (order 2; 0 for order 1).
  [[nodiscard]] constexpr std::int32_t filtered_derivative() const {
    if constexpr (Order == 2) return f_[1];
    return 0;
  }
  /// The coefficients in use (the slots order 1 does not use read 0).
  [[nodiscard]] constexpr Coefficients coefficients() const {
    Coefficients c;
    k_.unpack(c, kSlots);
    if constexpr (Order == 2) {
      c.sigma_exp = sigma_exp_;
      c.slope = wide_[0];
      c.inv_slope = wide_[1];
    }
    c.command_exp = command_exp_;
    c.anti_windup = anti_windup_;
    c.track = track_;
    c.limits = limits_;
    return c;
  }
  /// The integrator, command format, 64 bits (|I| <= 2^kIntegralBits).
  [[nodiscard]] constexpr std::int64_t integral() const { return integral_; }
  static constexpr int kIntegralBits = 48;

 private:
  /// The integrator's range: +-2^kIntegralBits. Every product is below 2^46
  /// in magnitude, so |P| < 3 2^46 and with tracking |I| <= |P| + 2^31 never
  /// reaches it; 2^kIntegralBits 2^13 (a retune's change of format) and the
  /// command sum stay far inside int64.
  static constexpr std::int64_t saturate_integral(std::int64_t v, bool& saturated) {
    constexpr std::int64_t kMax = std::int64_t{1} << kIntegralBits;
    if (v > kMax) { saturated = true; return kMax; }
    if (v < -kMax) { saturated = true; return -kMax; }
    return v;
  }
  /// The manual-mode tick, out of line (a rare tick: the automatic path keeps the registers).
  [[gnu::cold, gnu::noinline]] constexpr Q15 step_manual(std::int64_t error, bool sat) {
    u_applied_ = internal::clamp_command(u_applied_, limits_);  // as Q15Adrc
    e_prev_ = error;
    resume_ = true;
    saturated_ = saturated_ || sat;
    return applied_command();
  }

  // Slots of k_: the four gains of order 1, then the five order 2 adds.
  static constexpr std::size_t kFb = 0, kKih = 1, kKpb = 2, kKp = 3, kA01 = 4, kA11m1 = 5, kB1 = 6, kKv = 7, kLag = 8;
  static constexpr std::array<Coefficient Coefficients::*, 9> kSlots{
      &Coefficients::fb, &Coefficients::kih, &Coefficients::kpb, &Coefficients::kp,
      &Coefficients::a01, &Coefficients::a11m1, &Coefficients::b1, &Coefficients::kv, &Coefficients::lag};

  /// apply()'s work: the new coefficients and `limits` (in the set's
  /// command format), bumpless (see apply()).
  constexpr void install(const Coefficients& c, const Q15Limits& limits) {
    const std::int64_t before = proportional(r_last_);
    // A new command_exp changes the command format: carry the command terms over.
    const int d = command_exp_ - c.command_exp;
    std::int64_t lag_old = 0;  // R_old yf' in the state format (the old sigma)
    if constexpr (Order == 2) {  // v = yf'/(Y sigma): to the new filter's slope and sigma
      lag_old = mul_exact(k_[kLag], f_[1]);
      f_[1] = carried_derivative(f_[1], wide_[0], c.inv_slope, sigma_exp_ - c.sigma_exp);
    }
    load_gains(c);
    limits_ = limits;  // after load_gains(), which leaves limits_ alone: `limits` may be limits_ itself
    if constexpr (Order == 2) {
      // The filter's lag carried over, as Pidf::carry_filter_over(): on a
      // ramp yf - y = s h + R yf'; yf moves by R_new yf' - R_old yf' (lag =
      // R sigma, v = yf' / (Y sigma) in each filter's own scale).
      f_[0] = internal::saturate_report(static_cast<std::int64_t>(f_[0]) + mul_exact(k_[kLag], f_[1]) - lag_old,
                                        saturated_);
    }
    // The integrator takes the old P and D terms (in the new format) minus
    // the new ones. A change of format scales the sum of integrator and old
    // terms at once where it is exact (d >= 0: a shift left distributes
    // over the sum); for d < 0 each of the two is rounded (to nearest,
    // ties up), and so is the applied command (saturation reported).
    std::int64_t carried = integral_ + before;
    if (d != 0) {
      using internal::rescale_command_wide;
      u_applied_ = internal::rescale_command_report(u_applied_, d, saturated_);
      carried = d > 0 ? rescale_command_wide(carried, d)
                      : rescale_command_wide(integral_, d) + rescale_command_wide(before, d);
    }
    integral_ = saturate_integral(carried - proportional(r_last_), saturated_);
  }
  constexpr void load(const Coefficients& c) {
    load_gains(c);
    limits_ = c.limits;
  }
  /// Everything of a set but its limits.
  constexpr void load_gains(const Coefficients& c) {
    k_.template pack<kSlots>(c);
    if constexpr (Order == 2) {
      sigma_exp_ = c.sigma_exp;
      wide_ = {c.slope, c.inv_slope};
    }
    command_exp_ = c.command_exp;
    anti_windup_ = c.anti_windup;
    // The two members: a plain copy is a memcpy() call on ARMv6-M.
    track_ = Coefficient{c.track.mantissa, c.track.shift};
  }
  /// The filter in error form, e = y - yf.
  template <typename Error>
  constexpr void filter(Error e, bool& sat) {
    if constexpr (Order == 1) {
      // yf + fb (y - yf) with 0 < fb < 1 stays between yf and y: in [-1, 1).
      f_[0] = internal::saturate_report(f_[0] + mul_exact(k_[kFb], e), sat);
    } else {
      const std::int64_t yf = f_[0] + mul_exact(k_[kFb], e) + mul_exact(k_[kA01], f_[1]);
      f_[1] = internal::saturate_report(f_[1] + mul_exact(k_[kA11m1], f_[1]) + mul_exact(k_[kB1], e), sat);
      f_[0] = internal::saturate_report(yf, sat);
    }
  }
  [[gnu::cold, gnu::noinline]] constexpr void filter_wide(std::int64_t e, bool& sat) { filter(e, sat); }
  /// v = yf' / (Y sigma) carried over to a new filter (apply()): on a ramp
  /// v K sigma = s h (Q15PidfCoefficients::slope, inv_slope), so the new
  /// filter's v is (v slope_old) inv_slope_new: two exact products
  /// (mul_exact(), rounded to nearest, ties up; |v slope| < 2^46),
  /// saturated (reported). Where a set has no slope (a set made by hand, or
  /// one a wide coefficient cannot hold) v is only moved to the new sigma
  /// (d_sigma = sigma_exp_old - sigma_exp_new).
  constexpr std::int32_t carried_derivative(std::int32_t v, WideCoefficient slope_old, WideCoefficient inv_slope_new,
                                            int d_sigma) {
    if (slope_old.mantissa == 0 || inv_slope_new.mantissa == 0) return internal::rescale_state(v, d_sigma, saturated_);
    return internal::saturate_report(mul_exact(inv_slope_new, mul_exact(slope_old, v)), saturated_);
  }

  /// A Q15 command in the command format (exact: command_exp <= 13).
  constexpr std::int32_t to_command(std::int16_t u) const {
    return static_cast<std::int32_t>(u) * (std::int32_t{1} << (kStateFracBits - 15 - command_exp_));
  }
  /// kp b r - kp yf (- kd yf'), in the command format, exact in 64 bits.
  constexpr std::int64_t proportional(std::int16_t r) const {
    std::int64_t p = mul_exact(k_[kKpb], q15_to_state(r)) - mul_exact(k_[kKp], f_[0]);
    if constexpr (Order == 2) p -= mul_exact(k_[kKv], f_[1]);
    return p;
  }

  std::array<std::int32_t, Order> f_{};  // yf, then v = yf' / (Y sigma) (order 2)
  std::int64_t integral_ = 0;  // command format, |I| <= 2^kIntegralBits
  std::int64_t e_prev_ = 0;  // r - yf of the last tick (trapezoid): |r - yf| < 3 2^30, 64 bits
  std::int32_t u_applied_ = 0;  // limited command, command format
  internal::PackedCoefficients<Order == 1 ? 4U : 9U> k_{};
  std::array<WideCoefficient, Order == 2 ? 2 : 0> wide_{};  // slope, inv_slope (order 2: apply())
  Q15Limits limits_{};
  std::int16_t r_last_ = 0;
  std::uint8_t command_exp_ = 0;
  std::uint8_t sigma_exp_ = 0;  // order 2
  AntiWindup anti_windup_ = AntiWindup::kTracking;
  Coefficient track_{16384, 14};  // kTracking: h / Tt
  bool resume_ = false;
  Mode mode_ = Mode::kAutomatic;
  bool saturated_ = false;
};

// The naming rule of docs/architecture.md: family, order, arithmetic.
using Adrc1q15 = Q15Adrc<1>;
using Adrc2q15 = Q15Adrc<2>;
using Pidf1q15 = Q15Pidf<1>;
using Pidf2q15 = Q15Pidf<2>;

}  // namespace adrc
