// adrc/internal/q15_arithmetic.hpp: the two arithmetics a Q15 law is
// written in once (adrc/q15_controllers.hpp): the 32-bit words of the
// standard precision and the 64-bit values of the extended one. A law
// computes with A::Value, A::mul(), A::post<k>() and the clamps below, and
// the same source gives both.
//
// Q15Words (Q15Precision::kStandard): a value is the format's 32-bit raw
// word; a gain is in format (17 <= shift <= 32, |g| < 1/4) and its product
// is internal::mul() (round(x m / 2^s), ties up, exact, never saturating);
// post<k>(p) scales a product by 2^k after it (the slots whose gains are
// larger: l1, fb, track ...). Every sum of a tick is bounded below 2^31 by
// the law's own proof (the comments of each tick), so nothing saturates.
//
// Q15Wide (Q15Precision::kExtended): a value is raw 2^16 of its format in
// 64 bits (16 fraction bits below the standard word, 16 more integer bits
// above it); a gain has any shift 2 .. 62 (|g| < 2^13, the post-shift folded
// into the gain), and its product is round(x m / 2^s), ties up, exact for
// |x| < 2^47 (|x m| < 2^62). Operands of products are states (kept in
// [-2^30, 2^30) of the raw format, |value| < 2^46) or sums clamped to that
// range first (operand()), so every product is below 2^60 and every sum of
// a tick (a state and at most three products) below 2^63: no overflow.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "adrc/fixed_point.hpp"
#include "adrc/q15_design.hpp"

namespace adrc {
namespace internal {

/// The standard precision: one 32-bit word per value.
struct Q15Words {
  using Value = std::int32_t;
  template <std::size_t N>
  using Table = GainTable<N>;
  static constexpr bool kWide = false;

  /// A raw word of the format as a value (identity).
  [[nodiscard]] static constexpr Value of(std::int32_t raw) { return raw; }
  /// The raw word of a value (identity).
  [[nodiscard]] static constexpr std::int32_t raw(Value v) { return v; }
  /// A gain that post<post>() scales up after its product: stored as the design made it.
  template <std::size_t N>
  static constexpr void set(Table<N>& t, std::size_t i, Coefficient c, int /*post*/) {
    t.set(i, c);
  }
  template <std::size_t N>
  [[nodiscard]] static constexpr Coefficient get(const Table<N>& t, std::size_t i, int /*post*/) {
    return t.get(i);
  }
  /// A gain a controller of this precision can multiply with.
  [[nodiscard]] static constexpr bool gain_ok(Coefficient c, int /*post*/) { return coefficient_in_format(c); }
  template <std::size_t N>
  [[nodiscard]] static constexpr Value mul(Value x, const Table<N>& t, std::size_t i) {
    return internal::mul(x, t, i);
  }
  template <std::size_t N>
  [[nodiscard]] static constexpr Value mul_add(Value a, Value x, const Table<N>& t, std::size_t i) {
    return internal::mul_add(a, x, t, i);
  }
  /// A product scaled by 2^k after it (the post-shift of its slot).
  template <int K>
  [[nodiscard]] static constexpr Value post(Value p) {
    return p * (1 << K);
  }
  /// A sum used as an operand: bounded by the law's proof, kept as it is.
  [[nodiscard]] static constexpr Value operand(Value v, std::uint32_t& /*clamped*/) { return v; }
  /// A state kept in [-2^30, 2^30).
  [[nodiscard]] static constexpr Value clamp(Value v, std::uint32_t& clamped) { return clamp_state(v, clamped); }
  /// The law's command (without u_ff) as the engine takes it: within 2^31 by the proof.
  [[nodiscard]] static constexpr std::int32_t command(Value v, std::uint32_t& /*clamped*/) { return v; }
  /// v with its format's raw word scaled by 2^d (exact for d >= 0, saturated
  /// to the state range and reported; rounded to nearest, ties up, for d < 0).
  [[nodiscard]] static constexpr Value rescale(Value v, int d, std::uint32_t& clamped) {
    if (d == 0) return v;
    if (d < 0) return d < -62 ? 0 : static_cast<Value>((static_cast<std::int64_t>(v) + (std::int64_t{1} << (-d - 1))) >> -d);
    if (d > 31) return v == 0 ? 0 : clamp_state(v < 0 ? INT32_MIN : INT32_MAX, clamped);
    return clamp_state(saturate_i32(static_cast<std::int64_t>(v) * (std::int64_t{1} << d)), clamped);
  }
};

/// The extended precision's gains: mantissa and the shift less the slot's
/// post-shift, two arrays (3 bytes a gain).
template <std::size_t N>
struct WideGainTable {
  static constexpr std::size_t kSize = N;
  /// Every shift of a zero gain is the largest (the product's rounding term
  /// 2^(s - 1) needs s >= 1), also before configure().
  static constexpr std::array<std::uint8_t, N> zero_gain_shifts() {
    std::array<std::uint8_t, N> shifts{};
    for (std::uint8_t& s : shifts) s = kWideGainMaxShift;
    return shifts;
  }
  std::array<std::int16_t, N> mantissa{};
  std::array<std::uint8_t, N> shift = zero_gain_shifts();
};

/// The extended precision: raw 2^16 in 64 bits per value.
struct Q15Wide {
  using Value = std::int64_t;
  template <std::size_t N>
  using Table = WideGainTable<N>;
  static constexpr bool kWide = true;
  static constexpr int kFracBits = 16;
  /// The states' range, [-2^30, 2^30) of the raw format.
  static constexpr Value kLimit = Value{1} << (30 + kFracBits);
  /// The shifts a gain may take after its post-shift is folded in.
  static constexpr int kMinShift = kWideGainMinShift, kMaxShift = kWideGainMaxShift;

  [[nodiscard]] static constexpr Value of(std::int32_t raw) { return static_cast<Value>(raw) * (Value{1} << kFracBits); }
  /// The raw word, rounded to nearest (ties up); |v| < 2^46 (a state or a clamped sum).
  [[nodiscard]] static constexpr std::int32_t raw(Value v) {
    return static_cast<std::int32_t>((v + (Value{1} << (kFracBits - 1))) >> kFracBits);
  }
  template <std::size_t N>
  static constexpr void set(Table<N>& t, std::size_t i, Coefficient c, int post) {
    t.mantissa[i] = c.mantissa;
    t.shift[i] = static_cast<std::uint8_t>(c.mantissa == 0 ? kMaxShift : c.shift - post);
  }
  template <std::size_t N>
  [[nodiscard]] static constexpr Coefficient get(const Table<N>& t, std::size_t i, int post) {
    if (t.mantissa[i] == 0) return Coefficient{};
    return Coefficient{t.mantissa[i], static_cast<std::uint8_t>(t.shift[i] + post)};
  }
  /// Any gain with 2 <= shift - post <= 62 (|g 2^post| < 2^13) and a mantissa other than -32768.
  [[nodiscard]] static constexpr bool gain_ok(Coefficient c, int post) {
    if (c.mantissa == 0) return true;
    return c.mantissa != INT16_MIN && c.shift - post >= kMinShift && c.shift - post <= kMaxShift;
  }
  /// round(x m / 2^s), ties up: exact for |x| < 2^47.
  template <std::size_t N>
  [[nodiscard]] static constexpr Value mul(Value x, const Table<N>& t, std::size_t i) {
    const int s = t.shift[i];
    return (x * t.mantissa[i] + (Value{1} << (s - 1))) >> s;
  }
  template <std::size_t N>
  [[nodiscard]] static constexpr Value mul_add(Value a, Value x, const Table<N>& t, std::size_t i) {
    return a + mul(x, t, i);
  }
  template <int K>
  [[nodiscard]] static constexpr Value post(Value p) {
    return p;  // folded into the gain
  }
  /// A sum used as an operand: clamped to the states' range (reported).
  [[nodiscard]] static constexpr Value operand(Value v, std::uint32_t& clamped) { return clamp(v, clamped); }
  [[nodiscard]] static constexpr Value clamp(Value v, std::uint32_t& clamped) {
    if (unlikely(v >= kLimit || v < -kLimit)) {
      clamped |= 1U;
      return v < 0 ? -kLimit : kLimit - (Value{1} << kFracBits);
    }
    return v;
  }
  /// The law's command (without u_ff): clamped to [-2^30, 2^30) of the
  /// command format (beyond four full scales the limits act alike; not
  /// reported: it is the command, not a state), then rounded to the word.
  [[nodiscard]] static constexpr std::int32_t command(Value v, std::uint32_t& /*clamped*/) {
    std::uint32_t ignored = 0;
    return raw(clamp(v, ignored));
  }
  [[nodiscard]] static constexpr Value rescale(Value v, int d, std::uint32_t& clamped) {
    if (d == 0) return v;
    if (d < 0) return d < -62 ? 0 : (v + (Value{1} << (-d - 1))) >> -d;
    if (d > 46) return v == 0 ? 0 : clamp(v < 0 ? -kLimit - 1 : kLimit, clamped);
    if (v >= (kLimit >> d) || v < -(kLimit >> d)) return clamp(v < 0 ? -kLimit - 1 : kLimit, clamped);
    return v * (Value{1} << d);
  }
};

/// The arithmetic of a precision.
template <Q15Precision P>
using Q15ArithmeticOf = std::conditional_t<P == Q15Precision::kExtended, Q15Wide, Q15Words>;

}  // namespace internal
}  // namespace adrc
