// adrc/fixed_point.hpp: Q15 and Q31 strong types, the wide state format of
// the fixed-point controllers, and coefficients with power-of-two exponents.
//
// Scaling: a Q15 holds raw / 2^15 in [-1, 1), a Q31 raw / 2^31 in [-1, 1).
// Controller states use the state format (raw / 2^30 in [-2, 2): 15 bits
// finer than Q15, one bit of headroom). No operation here has undefined behaviour:
// every sum is formed in a wider type and saturated; right shifts of negative
// values are arithmetic (guaranteed by GCC and Clang, the supported compilers).
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <cstdint>

#include "adrc/internal/constexpr_math.hpp"

namespace adrc {

namespace internal {
constexpr std::int32_t saturate_i32(std::int64_t v) {
  return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(v));
}
constexpr std::int16_t saturate_i16(std::int32_t v) {
  return static_cast<std::int16_t>(v > INT16_MAX ? INT16_MAX : (v < INT16_MIN ? INT16_MIN : v));
}
/// round(x * 2^frac_bits) to the nearest integer (halves away from zero),
/// saturated to [lo, hi]; NaN gives 0.
constexpr std::int64_t round_saturate(double x, int frac_bits, std::int64_t lo, std::int64_t hi) {
  if (x != x) return 0;
  const double scaled = x * pow2(frac_bits);
  if (scaled >= static_cast<double>(hi)) return hi;
  if (scaled <= static_cast<double>(lo)) return lo;
  // Truncate, then look at the fraction: scaled - t is exact in double, where
  // scaled + 0.5 is not (0.49999999999999994 + 0.5 rounds to 1).
  const std::int64_t t = static_cast<std::int64_t>(scaled);
  const double fraction = scaled - static_cast<double>(t);
  if (fraction >= 0.5) return t + 1;
  if (fraction <= -0.5) return t - 1;
  return t;
}
}  // namespace internal

/// Q15: a 16-bit fraction. Construct explicitly from a raw integer or from
/// floating point (rounded to nearest, saturated to [-1, 1 - 2^-15]).
class Q15 {
 public:
  constexpr Q15() = default;
  [[nodiscard]] static constexpr Q15 from_raw(std::int16_t raw) { return Q15(raw); }
  [[nodiscard]] static constexpr Q15 from_double(double value) {
    return Q15(static_cast<std::int16_t>(internal::round_saturate(value, 15, INT16_MIN, INT16_MAX)));
  }
  [[nodiscard]] constexpr std::int16_t raw() const { return raw_; }
  [[nodiscard]] constexpr double to_double() const { return raw_ / 32768.0; }
  friend constexpr bool operator==(Q15 a, Q15 b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Q15 a, Q15 b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Q15 a, Q15 b) { return a.raw_ < b.raw_; }

 private:
  constexpr explicit Q15(std::int16_t raw) : raw_(raw) {}
  std::int16_t raw_ = 0;
};

/// Q31: a 32-bit fraction, constructed like Q15.
class Q31 {
 public:
  constexpr Q31() = default;
  [[nodiscard]] static constexpr Q31 from_raw(std::int32_t raw) { return Q31(raw); }
  [[nodiscard]] static constexpr Q31 from_double(double value) {
    return Q31(static_cast<std::int32_t>(internal::round_saturate(value, 31, INT32_MIN, INT32_MAX)));
  }
  [[nodiscard]] constexpr std::int32_t raw() const { return raw_; }
  [[nodiscard]] constexpr double to_double() const { return raw_ / 2147483648.0; }
  friend constexpr bool operator==(Q31 a, Q31 b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Q31 a, Q31 b) { return a.raw_ != b.raw_; }

 private:
  constexpr explicit Q31(std::int32_t raw) : raw_(raw) {}
  std::int32_t raw_ = 0;
};

/// Saturating Q15 addition and subtraction (exact sum in 32 bits, then saturate).
[[nodiscard]] constexpr Q15 add_sat(Q15 a, Q15 b) {
  return Q15::from_raw(internal::saturate_i16(a.raw() + b.raw()));
}
[[nodiscard]] constexpr Q15 sub_sat(Q15 a, Q15 b) {
  return Q15::from_raw(internal::saturate_i16(a.raw() - b.raw()));
}
/// Q15 product, rounded to nearest (ties up): (a b + 2^14) >> 15 in 32 bits;
/// saturates the one overflowing case (-1) * (-1).
[[nodiscard]] constexpr Q15 mul(Q15 a, Q15 b) {
  const std::int32_t p = static_cast<std::int32_t>(a.raw()) * b.raw();
  return Q15::from_raw(internal::saturate_i16((p + (1 << 14)) >> 15));
}
[[nodiscard]] constexpr Q31 add_sat(Q31 a, Q31 b) {
  return Q31::from_raw(internal::saturate_i32(static_cast<std::int64_t>(a.raw()) + b.raw()));
}
[[nodiscard]] constexpr Q31 sub_sat(Q31 a, Q31 b) {
  return Q31::from_raw(internal::saturate_i32(static_cast<std::int64_t>(a.raw()) - b.raw()));
}
/// Q31 product, rounded to nearest: (a b + 2^30) >> 31 in 64 bits, saturated.
[[nodiscard]] constexpr Q31 mul(Q31 a, Q31 b) {
  const std::int64_t p = static_cast<std::int64_t>(a.raw()) * b.raw();
  return Q31::from_raw(internal::saturate_i32((p + (std::int64_t{1} << 30)) >> 31));
}

/// The controllers' state format: raw / 2^30, range [-2, 2).
inline constexpr int kStateFracBits = 30;
/// Q15 to state format: exact (shift left by 15).
[[nodiscard]] constexpr std::int32_t q15_to_state(std::int16_t q15) {
  return static_cast<std::int32_t>(q15) * (1 << (kStateFracBits - 15));
}
/// State format to Q15: round to nearest (ties up), saturate to [-1, 1).
[[nodiscard]] constexpr std::int16_t state_to_q15(std::int32_t s) {
  return internal::saturate_i16(
      static_cast<std::int32_t>((static_cast<std::int64_t>(s) + (1 << (kStateFracBits - 16))) >> (kStateFracBits - 15)));
}
namespace internal {
#if defined(__ARM_ARCH_6M__)
// ARMv6-M (Cortex-M0/M0+): GCC 12 compiles __builtin_add_overflow to a
// compare-and-branch sequence of 6 to 10 instructions. This is ADDS or SUBS
// and BVC when nothing overflows; on overflow the result saturates towards
// the sign of a: (a >> 31) ^ INT32_MAX (for a + b and a - b alike, an
// overflow has the sign of a).
// One ADDS or SUBS (op), BVC, and the saturation; r and t early-clobber, so
// that neither shares a register with a or b.
#define ADRC_SATURATING_V6M(op, a, b, r, t)                                                   \
  asm(".syntax unified\n\t" /* GCC passes Thumb-1 inline assembly in divided syntax */      \
      op " %0, %2, %3\n\t"                                                                   \
      "bvc 1f\n\t"                                                                           \
      "asrs %0, %2, #31\n\t"                                                                 \
      "movs %1, #1\n\t"                                                                      \
      "lsls %1, %1, #31\n\t"                                                                 \
      "mvns %1, %1\n\t"                                                                      \
      "eors %0, %0, %1\n"                                                                     \
      "1:"                                                                                   \
      : "=&l"(r), "=&l"(t)                                                                   \
      : "l"(a), "l"(b)                                                                       \
      : "cc")
inline std::int32_t add_sat_v6m(std::int32_t a, std::int32_t b) {
  std::int32_t r;
  std::int32_t t;
  ADRC_SATURATING_V6M("adds", a, b, r, t);
  return r;
}
inline std::int32_t sub_sat_v6m(std::int32_t a, std::int32_t b) {
  std::int32_t r;
  std::int32_t t;
  ADRC_SATURATING_V6M("subs", a, b, r, t);
  return r;
}
#undef ADRC_SATURATING_V6M
#endif
#if defined(__ARM_FEATURE_DSP)
/// floor(x m / 2^16), SMULWB (GCC 12 has no builtin for it).
inline std::int32_t smulwb(std::int32_t x, std::int16_t m) {
  std::int32_t r;
  asm("smulwb %0, %1, %2" : "=r"(r) : "r"(x), "r"(static_cast<std::int32_t>(m)));
  return r;
}
#endif
/// floor(x m / 2^16): SMULWB at run time on cores with the DSP extension,
/// the 64-bit product otherwise and in constant evaluation (the same bits).
/// The choice is an if statement, not a ?: in a const initialiser: Clang
/// evaluates such an initialiser as a constant first, where
/// __builtin_is_constant_evaluated() is true (-Wconstant-evaluated).
constexpr std::int32_t mul_high16(std::int32_t x, std::int16_t m) {
#if defined(__ARM_FEATURE_DSP)
  if (!__builtin_is_constant_evaluated()) return smulwb(x, m);
#endif
  return static_cast<std::int32_t>((static_cast<std::int64_t>(x) * m) >> 16);
}
}  // namespace internal

/// Saturating sum of two state values: QADD on cores with the DSP
/// extension (Cortex-M4), ADDS and the overflow flag on ARMv6-M, otherwise
/// the overflow test of the compiler. All give the same bits.
[[nodiscard]] constexpr std::int32_t state_add(std::int32_t a, std::int32_t b) {
#if defined(__ARM_FEATURE_DSP)
  if (!__builtin_is_constant_evaluated()) return __builtin_arm_qadd(a, b);
#elif defined(__ARM_ARCH_6M__)
  if (!__builtin_is_constant_evaluated()) return internal::add_sat_v6m(a, b);
#endif
  std::int32_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) return b > 0 ? INT32_MAX : INT32_MIN;
  return r;
}
/// Saturating difference (QSUB, SUBS and the overflow flag, or the compiler's test).
[[nodiscard]] constexpr std::int32_t state_sub(std::int32_t a, std::int32_t b) {
#if defined(__ARM_FEATURE_DSP)
  if (!__builtin_is_constant_evaluated()) return __builtin_arm_qsub(a, b);
#elif defined(__ARM_ARCH_6M__)
  if (!__builtin_is_constant_evaluated()) return internal::sub_sat_v6m(a, b);
#endif
  std::int32_t r = 0;
  if (__builtin_sub_overflow(a, b, &r)) return b < 0 ? INT32_MAX : INT32_MIN;
  return r;
}

/// A coefficient c = mantissa / 2^shift with a 16-bit mantissa, so that both
/// gains far above 1 and tiny per-tick increments keep 15 significant bits.
struct Coefficient {
  std::int16_t mantissa = 0;  ///< |mantissa| <= 32767; normalised to >= 16384 unless shift is 0
  std::uint8_t shift = 0;     ///< 0 .. 62

  [[nodiscard]] constexpr double value() const { return mantissa / internal::pow2(shift); }
};

/// The coefficient nearest to c with a normalised mantissa. Returns a zero
/// mantissa when |c| needs a shift above 62 and a saturated one when |c| >= 32767.5.
[[nodiscard]] constexpr Coefficient make_coefficient(double c) {
  Coefficient k;
  if (c == 0.0 || c != c) return k;
  const double mag = internal::cabs(c);
  int shift = 0;
  while (shift < 62 && mag * internal::pow2(shift + 1) < 32767.5) ++shift;
  k.shift = static_cast<std::uint8_t>(shift);
  k.mantissa = static_cast<std::int16_t>(internal::round_saturate(c, shift, -32767, 32767));
  return k;
}

/// A coefficient with a 32-bit mantissa (31 significant bits), for the few
/// places where 15 bits are not enough (the exact discrete PID's filter).
/// Its product needs a 32x32->64 multiply: SMULL on the Cortex-M4, a library
/// call on the Cortex-M0+.
struct WideCoefficient {
  std::int32_t mantissa = 0;  ///< |mantissa| < 2^31, normalised to >= 2^30 unless shift is 0
  std::uint8_t shift = 0;     ///< 0 .. 62

  [[nodiscard]] constexpr double value() const { return mantissa / internal::pow2(shift); }
};

/// The wide coefficient nearest to c (zero when |c| needs a shift above 62;
/// saturated when |c| >= 2^31).
[[nodiscard]] constexpr WideCoefficient make_wide_coefficient(double c) {
  WideCoefficient k;
  if (c == 0.0 || c != c) return k;
  const double mag = internal::cabs(c);
  int shift = 0;
  while (shift < 62 && mag * internal::pow2(shift + 1) < 2147483647.5) ++shift;
  k.shift = static_cast<std::uint8_t>(shift);
  k.mantissa = static_cast<std::int32_t>(internal::round_saturate(c, shift, -2147483647, 2147483647));
  return k;
}

/// c * x: round(x * mantissa / 2^shift), ties up, saturated to int32; the
/// 62-bit product is exact in 64 bits.
[[nodiscard]] constexpr std::int32_t mul_coefficient(WideCoefficient c, std::int32_t x) {
  const std::int64_t p = static_cast<std::int64_t>(x) * c.mantissa;
  if (c.shift == 0) return internal::saturate_i32(p);
  return internal::saturate_i32((p + (std::int64_t{1} << (c.shift - 1))) >> c.shift);
}

namespace internal {

/// The reference product ("int64 model"): round(x * mantissa / 2^shift),
/// ties towards +infinity, saturated to int32; the 48-bit product is exact in
/// 64 bits. On the Cortex-M4 this is SMULL plus shifts.
[[nodiscard]] constexpr std::int32_t mul_coefficient_wide(Coefficient c, std::int32_t x) {
  const std::int64_t p = static_cast<std::int64_t>(x) * c.mantissa;
  if (c.shift == 0) return saturate_i32(p);
  return saturate_i32((p + (std::int64_t{1} << (c.shift - 1))) >> c.shift);
}

/// The same result from 16x16->32 products only (for the Cortex-M0+, whose
/// 64-bit multiply is a library call). With x = xh 2^16 + xl (xl unsigned),
/// m x = A 2^16 + B, A = m xh, B = m xl, both exact in 32 bits. For shift
/// s >= 16 the rounding constant is added to A (or, for s = 16, to B) and
/// floor((A' 2^16 + B') / 2^s) = (A' + (B' >> 16)) >> (s - 16) exactly; for
/// s > 46 the result is 0 as in the wide model (|m x| < 2^46). For s < 16 the
/// result A 2^(16-s) + round(B / 2^s) is a saturating 32-bit sum when
/// A 2^(16-s) fits in 32 bits, else formed in 64 bits by shifts and adds and
/// saturated.
/// Bit-identical to mul_coefficient_wide() for every input (tested).
[[nodiscard]] constexpr std::int32_t mul_coefficient_split(Coefficient c, std::int32_t x) {
  const std::int32_t m = c.mantissa;
  const std::int32_t xh = x >> 16;  // arithmetic shift: floor(x / 2^16)
  const auto xl = static_cast<std::int32_t>(static_cast<std::uint32_t>(x) & 0xFFFFU);
  const std::int32_t a = m * xh;
  const std::int32_t b = m * xl;
  const int s = c.shift;
  if (s >= 16) {
    if (s > 46) return 0;
    const int t = s - 16;
    const std::int32_t a_rounded = t == 0 ? a : a + (std::int32_t{1} << (t - 1));
    const std::int32_t b_rounded = t == 0 ? b + (1 << 15) : b;
    return (a_rounded + (b_rounded >> 16)) >> t;
  }
  // s < 16: result = a 2^(16-s) + round(b / 2^s). |b| <= 32768 * 65535 <
  // 2^31 - 2^14, so b + 2^(s-1) and the rounding are exact in 32 bits. When
  // a 2^(16-s) fits in 32 bits, a saturating 32-bit sum gives the saturated
  // exact result; otherwise (a large product) the sum is formed in 64 bits
  // by shifts and adds (no 64-bit multiply) and saturated.
  const int up = 16 - s;
  const std::int32_t low = s == 0 ? b : (b + (std::int32_t{1} << (s - 1))) >> s;
  const auto high32 = static_cast<std::int32_t>(static_cast<std::uint32_t>(a) << up);
  if ((high32 >> up) == a) return state_add(high32, low);
  const auto high = static_cast<std::int64_t>(static_cast<std::uint64_t>(static_cast<std::int64_t>(a)) << up);
  return saturate_i32(high + low);
}

}  // namespace internal

/// c * x for a state-format x: round(x * mantissa / 2^shift), ties up,
/// saturated to int32. Both variants give the same bits; the build picks
/// the one that suits the core.
///
/// Fast paths (bit-identical to the int64 model, tested): for 17 <= shift <= 46
/// |m x| < 2^46, so q = floor(m x / 2^16) fits in 31 bits and the result is
/// ((q >> (shift - 17)) + 1) >> 1 without saturation; q is one SMULL on the
/// Cortex-M4 and two 16x16 products on the Cortex-M0+. On cores with a 64-bit
/// product, shifts 1..16 use the 48-bit product with 32-bit shifts and a
/// saturation test on the upper word.
[[nodiscard]] constexpr std::int32_t mul_coefficient(Coefficient c, std::int32_t x) {
  const int s = c.shift;
#if defined(__ARM_ARCH_6M__) || defined(ADRC_Q15_SPLIT_MULTIPLY)
  if (s >= 17 && s <= 46) {
    const std::int32_t m = c.mantissa;
    const std::int32_t q =
        m * (x >> 16) + ((m * static_cast<std::int32_t>(static_cast<std::uint32_t>(x) & 0xFFFFU)) >> 16);
    return ((q >> (s - 17)) + 1) >> 1;
  }
  return internal::mul_coefficient_split(c, x);
#else
  if (s >= 17 && s <= 46) {
    // q = floor(m x / 2^16): SMULWB with the DSP extension (one instruction
    // where GCC 12 makes SMULL and two shifts of the 64-bit product).
    const std::int32_t q = internal::mul_high16(x, c.mantissa);
    return ((q >> (s - 17)) + 1) >> 1;
  }
  if (s >= 1 && s <= 16) {
    const std::int64_t p = static_cast<std::int64_t>(x) * c.mantissa + (std::int32_t{1} << (s - 1));
    const auto lo = static_cast<std::uint32_t>(p);
    const auto hi = static_cast<std::int32_t>(p >> 32);
    const auto r = static_cast<std::int32_t>((lo >> s) | (static_cast<std::uint32_t>(hi) << (32 - s)));
    if ((hi >> s) == (r >> 31)) return r;  // the upper word is r's sign extension: no overflow
    return hi < 0 ? INT32_MIN : INT32_MAX;
  }
  return internal::mul_coefficient_wide(c, x);
#endif
}

namespace internal {

/// v saturated to int32; `saturated` is set when that changed v (it is
/// never cleared here). Compares the upper word with the sign of the lower
/// one: no branch unless v is out of range.
constexpr std::int32_t saturate_report(std::int64_t v, bool& saturated) {
  const auto lo = static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(v)));
  const auto hi = static_cast<std::int32_t>(v >> 32);
  if (hi == (lo >> 31)) return lo;
  saturated = true;
  return hi < 0 ? INT32_MIN : INT32_MAX;
}

/// The int64 with upper word hi and lower word lo.
constexpr std::int64_t from_words(std::int32_t hi, std::uint32_t lo) {
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(hi)) << 32) | lo);
}

/// x * 2^k exactly in 64 bits (|x| < 2^31, 0 <= k <= 31), without shifting a negative value.
constexpr std::int64_t times_pow2(std::int32_t x, int k) {
  if (k == 0) return x;
  // The two words (32-bit shifts: GCC's 64-bit shift by a variable amount is longer).
  return from_words(x >> (32 - k), static_cast<std::uint32_t>(x) << k);
}

}  // namespace internal

/// c * x exactly: round(x * mantissa / 2^shift), ties up, NOT saturated
/// (|result| < 2^46), for sums that are formed in 64 bits and saturated once.
///
/// Scaling and overflow behaviour: the same bits as mul_coefficient()
/// wherever mul_coefficient() does not saturate. For 17 <= shift <= 46 the
/// result fits in 31 bits and is mul_coefficient()'s fast path; for
/// shift > 46 it is 0; for shift <= 16 the 48-bit product is rounded and
/// shifted in 64 bits (Cortex-M0+: from the two 16x16->32 partial products,
/// as mul_coefficient_split(), with 64-bit shifts and adds and no 64-bit
/// multiply).
[[nodiscard]] constexpr std::int64_t mul_exact(Coefficient c, std::int32_t x) {
  const int s = c.shift;
  if (s >= 17) {
    if (s > 46) return 0;
    return mul_coefficient(c, x);  // the fast path: no saturation possible
  }
#if defined(__ARM_ARCH_6M__) || defined(ADRC_Q15_SPLIT_MULTIPLY)
  const std::int32_t m = c.mantissa;
  const std::int32_t a = m * (x >> 16);
  const std::int32_t b = m * static_cast<std::int32_t>(static_cast<std::uint32_t>(x) & 0xFFFFU);
  // m x = a 2^16 + b exactly; round(m x / 2^s) = a 2^(16-s) + round(b / 2^s),
  // |b| < 2^31 - 2^15 so b + 2^(s-1) cannot overflow. a 2^(16-s) as two
  // words (0 < 16 - s <= 16: 32-bit shifts only, no 64-bit shift routine).
  const std::int32_t low = s == 0 ? b : (b + (std::int32_t{1} << (s - 1))) >> s;
  const int up = 16 - s;
  if (up == 0) return static_cast<std::int64_t>(a) + low;
  const std::int64_t high = internal::from_words(a >> (32 - up), static_cast<std::uint32_t>(a) << up);
  return high + low;
#else
  const std::int64_t p = static_cast<std::int64_t>(x) * c.mantissa;
  if (s == 0) return p;
  // (p + 2^(s-1)) >> s with 1 <= s <= 16, on the two words (GCC's 64-bit
  // shift by a variable amount takes twice the instructions).
  const std::int64_t q = p + (std::int32_t{1} << (s - 1));
  const auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(q));
  const auto hi = static_cast<std::int32_t>(q >> 32);
  return internal::from_words(hi >> s, (lo >> s) | (static_cast<std::uint32_t>(hi) << (32 - s)));
#endif
}

/// The same for a 64-bit x with |x| <= 2^47 (a difference or sum of
/// states that may leave the int32 range): mul_exact(c, int32 x) when x
/// fits, else the full 64-bit product (|m x| < 2^62; a library call on the
/// Cortex-M0+, taken only for such x).
[[nodiscard]] constexpr std::int64_t mul_exact(Coefficient c, std::int64_t x) {
  if (x >= INT32_MIN && x <= INT32_MAX) return mul_exact(c, static_cast<std::int32_t>(x));
  const std::int64_t p = x * c.mantissa;
  if (c.shift == 0) return p;
  return (p + (std::int64_t{1} << (c.shift - 1))) >> c.shift;
}

/// Wide coefficient times a state-format x, exact: round(x m / 2^shift),
/// ties up, NOT saturated (|m x| < 2^62: one SMULL on the Cortex-M4).
/// floor((p + 2^(s-1)) / 2^s) is formed as (floor(p / 2^(s-1)) + 1) / 2
/// (the same integer): one 64-bit shift by a variable amount, not two.
[[nodiscard]] constexpr std::int64_t mul_exact(WideCoefficient c, std::int32_t x) {
  const std::int64_t p = static_cast<std::int64_t>(x) * c.mantissa;
  if (c.shift == 0) return p;
  return ((p >> (c.shift - 1)) + 1) >> 1;
}

/// The same for a 64-bit x with |x| <= 2^47: mul_exact(c, int32 x) when x
/// fits, else from x = xh 2^16 + xl (0 <= xl < 2^16): A = m xh (|A| < 2^62),
/// B = m xl (|B| < 2^47), and for shift s >= 16
/// round(m x / 2^s) = (A + ((B + 2^(s-1)) >> 16)) >> (s - 16) exactly. For
/// s < 16 (a gain above 2^15 times a value beyond int32: no design makes
/// one) the result saturates at +-2^62.
[[nodiscard]] constexpr std::int64_t mul_exact(WideCoefficient c, std::int64_t x) {
  // The test on the truncated value: GCC then multiplies that (one SMULL).
  const auto low = static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(x)));
  if (low == x) return mul_exact(c, low);
  const std::int64_t a = (x >> 16) * c.mantissa;
  const std::int64_t b = (x & 0xFFFF) * c.mantissa;
  const int s = c.shift;
  if (s >= 16) return (a + ((b + (std::int64_t{1} << (s - 1))) >> 16)) >> (s - 16);
  constexpr std::int64_t kMax = std::int64_t{1} << 62;
  const int up = 16 - s;
  if (a > (kMax >> up)) return kMax;
  if (a < -(kMax >> up)) return -kMax;
  return a * (std::int64_t{1} << up) + (s == 0 ? b : (b + (std::int64_t{1} << (s - 1))) >> s);
}

namespace internal {
/// v clamped to +-2^bits; `saturated` is set when that changed v.
constexpr std::int64_t saturate_report_wide(std::int64_t v, int bits, bool& saturated) {
  const std::int64_t max = std::int64_t{1} << bits;
  if (v > max) { saturated = true; return max; }
  if (v < -max) { saturated = true; return -max; }
  return v;
}
}  // namespace internal

}  // namespace adrc
