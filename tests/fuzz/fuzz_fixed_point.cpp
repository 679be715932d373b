// fuzz_fixed_point: the fixed-point primitives of adrc/fixed_point.hpp, the
// arithmetics of adrc/internal/q15_arithmetic.hpp and the command-format
// helpers of adrc/internal/q15_engine.hpp against straightforward models in
// __int128 and long double (their definitions: round(x m / 2^s) with ties up
// as floor((x m + 2^(s-1)) / 2^s) by division, clamps as comparisons), and the
// constexpr math of adrc/internal/constexpr_math.hpp against <cmath>.
//
// Built twice: fuzz_fixed_point multiplies with the gain tables' word form
// (the Cortex-M3/M4/M7/M33 and the host), fuzz_fixed_point_split with the
// split form of the Cortex-M0+ (ADRC_Q15_SPLIT_MULTIPLY, as
// fixed_point_split_test): gain_product, mul, mul_add and mul_wide on the
// build's table form, set() and get() on both forms, product_any with one
// and two coefficients, clamp_state, clamp_wide, clamp_bits, WideState,
// Q15Wide::mul and the two arithmetics' conversions, clamps and rescales.
//
// Every case consumes a selector and its operands; a mismatch aborts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "adrc/fixed_point.hpp"
#include "adrc/internal/constexpr_math.hpp"
#include "adrc/internal/q15_arithmetic.hpp"
#include "adrc/internal/q15_engine.hpp"
#include "adrc/q15_controllers.hpp"
#include "fuzz_common.hpp"

#if defined(ADRC_Q15_SPLIT_MULTIPLY)
#define ADRC_FUZZ_SPLIT true
#else
#define ADRC_FUZZ_SPLIT false
#endif

namespace {

using adrc::Coefficient;
using adrc::Q15;
using adrc::Q31;
using adrc::WideCoefficient;
using namespace adrc::fuzz;
using i128 = __int128;

constexpr i128 kI32Min = std::numeric_limits<std::int32_t>::min();
constexpr i128 kI32Max = std::numeric_limits<std::int32_t>::max();

i128 saturate(i128 v, i128 lo, i128 hi) { return v < lo ? lo : (v > hi ? hi : v); }

/// floor(a / 2^s) by division, not by shifting.
i128 floor_div_pow2(i128 a, int s) {
  const i128 d = static_cast<i128>(1) << s;
  return a >= 0 ? a / d : -((-a + d - 1) / d);
}

/// round(a / 2^s), ties towards +infinity (s >= 0).
i128 round_div(i128 a, int s) { return s == 0 ? a : floor_div_pow2(a + (static_cast<i128>(1) << (s - 1)), s); }
i128 pow2(int k) { return static_cast<i128>(1) << k; }

/// Round to nearest, halves away from zero, saturated; NaN gives 0.
std::int64_t model_round(double x, int frac_bits, std::int64_t lo, std::int64_t hi) {
  if (std::isnan(x)) return 0;
  const long double scaled = static_cast<long double>(x) * std::ldexp(1.0L, frac_bits);
  if (scaled >= static_cast<long double>(hi)) return hi;
  if (scaled <= static_cast<long double>(lo)) return lo;
  const long double r = std::roundl(scaled);  // halves away from zero
  return static_cast<std::int64_t>(r);
}

Coefficient fuzz_coefficient(FuzzedDataProvider& in, bool full_mantissa_range) {
  Coefficient c;
  c.mantissa = in.ConsumeIntegral<std::int16_t>();
  if (!full_mantissa_range && c.mantissa == INT16_MIN) c.mantissa = -32767;  // documented: |mantissa| <= 32767
  c.shift = in.ConsumeIntegralInRange<std::uint8_t>(0, 62);
  return c;
}

std::int32_t fuzz_i32(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 5:
      return INT32_MIN;
    case 6:
      return INT32_MAX;
    case 7:
      return in.ConsumeIntegralInRange<std::int32_t>(-70000, 70000);
    default:
      return in.ConsumeIntegral<std::int32_t>();
  }
}

/// |a - b| in units in the last place of b (b finite, non-zero).
double ulps(double a, double b) { return std::fabs(a - b) / (std::nextafter(std::fabs(b), HUGE_VAL) - std::fabs(b)); }

void check_make_coefficient(FuzzedDataProvider& in) {
  const double v = in.ConsumeBool() ? raw_double(in) : parameter(in, 1e-12, 4e4, true);
  const Coefficient k = adrc::make_coefficient(v);
  ADRC_FUZZ_CHECK(k.shift <= 62);
  ADRC_FUZZ_CHECK(k.mantissa >= -32767 && k.mantissa <= 32767);
  if (std::isnan(v) || v == 0.0) {
    ADRC_FUZZ_CHECK(k.mantissa == 0);
    return;
  }
  const double a = std::fabs(v);
  if (a >= 32767.5) {
    ADRC_FUZZ_CHECK(k.shift == 0 && std::abs(int{k.mantissa}) == 32767);  // saturated
  } else if (a >= std::ldexp(16384.0, -62)) {
    // Normalised: 15 significant bits, rounded to nearest.
    ADRC_FUZZ_CHECK(k.shift == 0 || std::abs(int{k.mantissa}) >= 16384);
    ADRC_FUZZ_CHECK(std::fabs(k.value() - v) <= std::ldexp(0.5, -k.shift) * (1.0 + 1e-12));
    ADRC_FUZZ_CHECK((k.mantissa < 0) == (v < 0.0) || k.mantissa == 0);
  } else {
    ADRC_FUZZ_CHECK(k.shift == 62);  // below the format: the nearest multiple of 2^-62
    ADRC_FUZZ_CHECK(std::fabs(k.value() - v) <= std::ldexp(0.5, -62) * (1.0 + 1e-12));
  }
}

void check_q15_q31(FuzzedDataProvider& in) {
  const auto a = Q15::from_raw(in.ConsumeIntegral<std::int16_t>());
  const auto b = Q15::from_raw(in.ConsumeIntegral<std::int16_t>());
  const i128 ar = a.raw(), br = b.raw();
  ADRC_FUZZ_CHECK(adrc::add_sat(a, b).raw() == saturate(ar + br, INT16_MIN, INT16_MAX));
  ADRC_FUZZ_CHECK(adrc::sub_sat(a, b).raw() == saturate(ar - br, INT16_MIN, INT16_MAX));
  // mul: (a b + 2^14) >> 15, i.e. round to nearest with ties up, saturated.
  ADRC_FUZZ_CHECK(adrc::mul(a, b).raw() == saturate(floor_div_pow2(ar * br + (1 << 14), 15), INT16_MIN, INT16_MAX));

  const auto c = Q31::from_raw(fuzz_i32(in));
  const auto d = Q31::from_raw(fuzz_i32(in));
  const i128 cr = c.raw(), dr = d.raw();
  ADRC_FUZZ_CHECK(adrc::add_sat(c, d).raw() == saturate(cr + dr, kI32Min, kI32Max));
  ADRC_FUZZ_CHECK(adrc::sub_sat(c, d).raw() == saturate(cr - dr, kI32Min, kI32Max));
  ADRC_FUZZ_CHECK(adrc::mul(c, d).raw() ==
                  saturate(floor_div_pow2(cr * dr + (static_cast<i128>(1) << 30), 31), kI32Min, kI32Max));

  const double v = in.ConsumeBool() ? raw_double(in) : signal(in, 1.5);
  ADRC_FUZZ_CHECK(Q15::from_double(v).raw() == model_round(v, 15, INT16_MIN, INT16_MAX));
  ADRC_FUZZ_CHECK(Q31::from_double(v).raw() == model_round(v, 31, INT32_MIN, INT32_MAX));
  const int frac = in.ConsumeIntegralInRange<int>(0, 40);
  ADRC_FUZZ_CHECK(adrc::internal::round_saturate(v, frac, INT32_MIN, INT32_MAX) ==
                  model_round(v, frac, INT32_MIN, INT32_MAX));
  ADRC_FUZZ_CHECK(a.to_double() == static_cast<double>(a.raw()) / 32768.0);
}

/// Any int64 (but -2^63): the edges, values near the formats' bounds, random values.
std::int64_t fuzz_i64(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0:
      return INT64_MAX;
    case 1:
      return -INT64_MAX;
    case 2: {  // near +-2^k
      const int k = in.ConsumeIntegralInRange<int>(0, 62);
      const std::int64_t d = in.ConsumeIntegralInRange<std::int64_t>(-3, 3);
      return (in.ConsumeBool() ? 1 : -1) * (std::int64_t{1} << k) + d;
    }
    case 3:
      return in.ConsumeIntegralInRange<std::int64_t>(-(std::int64_t{1} << 47), std::int64_t{1} << 47);
    default: {
      const std::int64_t v = in.ConsumeIntegral<std::int64_t>();
      return v == INT64_MIN ? 0 : v;
    }
  }
}

/// A gain in the controllers' format: |mantissa| <= 32767, 17 <= shift <= 32 (normalised or not).
Coefficient fuzz_gain_in_format(FuzzedDataProvider& in) {
  Coefficient c;
  c.mantissa = static_cast<std::int16_t>(in.ConsumeIntegralInRange<int>(-32767, 32767));
  c.shift = in.ConsumeIntegralInRange<std::uint8_t>(adrc::kGainMinShift, adrc::kGainMaxShift);
  return c;
}

/// The same value m / 2^s (shifts <= 62).
bool same_value(const Coefficient& a, const Coefficient& b) {
  return static_cast<i128>(a.mantissa) * pow2(62 - a.shift) == static_cast<i128>(b.mantissa) * pow2(62 - b.shift);
}

/// The product of the Q15 controllers, by its definition, and product_any with any shift.
void check_gain_product(FuzzedDataProvider& in) {
  const Coefficient c = fuzz_gain_in_format(in);
  const std::int32_t x = fuzz_i32(in);
  ADRC_FUZZ_CHECK(adrc::internal::gain_product(x, c) == round_div(static_cast<i128>(x) * c.mantissa, c.shift));
  const Coefficient a = fuzz_coefficient(in, false);
  ADRC_FUZZ_CHECK(adrc::internal::product_any(x, a) ==
                  saturate(round_div(static_cast<i128>(x) * a.mantissa, a.shift), kI32Min, kI32Max));
}

/// mul, mul_add and mul_wide with the build's table form, set() and get() on both forms.
void check_gain_tables(FuzzedDataProvider& in) {
  constexpr std::size_t kN = 5;
  adrc::internal::GainTable<kN> t;  // the build's form (split with ADRC_Q15_SPLIT_MULTIPLY)
  adrc::internal::GainTable<kN, true> split;
  adrc::internal::GainTable<kN, false> word;
  Coefficient c[kN];
  for (std::size_t i = 0; i < kN; ++i) {
    c[i] = fuzz_gain_in_format(in);
    t.set(i, c[i]);
    split.set(i, c[i]);
    word.set(i, c[i]);
  }
  static_assert(adrc::internal::kSplitProduct == ADRC_FUZZ_SPLIT, "the build's form");
  for (std::size_t i = 0; i < kN; ++i) {
    ADRC_FUZZ_CHECK(split.get(i) == c[i]);  // exact: mantissa and shift kept
    ADRC_FUZZ_CHECK(same_value(word.get(i), c[i]));
    if (std::abs(int{c[i].mantissa}) >= 16384) ADRC_FUZZ_CHECK(word.get(i) == c[i]);  // normalised: the inverse
    if (c[i].mantissa == 0) ADRC_FUZZ_CHECK(word.get(i) == Coefficient{});
    ADRC_FUZZ_CHECK(word.word[i] == static_cast<i128>(c[i].mantissa) * pow2(32 - c[i].shift));
    const std::int32_t x = fuzz_i32(in);
    const i128 want = round_div(static_cast<i128>(x) * c[i].mantissa, c[i].shift);
    ADRC_FUZZ_CHECK(adrc::internal::mul(x, t, i) == want);
    ADRC_FUZZ_CHECK(adrc::internal::gain_product(x, c[i]) == want);
    // a within +-2^30: a + the product (below 2^29 + 1) fits 32 bits.
    const std::int32_t a = in.ConsumeIntegralInRange<std::int32_t>(-(1 << 30), 1 << 30);
    ADRC_FUZZ_CHECK(adrc::internal::mul_add(a, x, t, i) == a + want);
    // x g exactly, in units of 2^-32.
    ADRC_FUZZ_CHECK(adrc::internal::mul_wide(x, t, i) == static_cast<i128>(x) * c[i].mantissa * pow2(32 - c[i].shift));
  }
}

/// An apply() conversion factor: |mantissa| <= 2^31 - 1, shift 0 .. 62.
WideCoefficient fuzz_wide(FuzzedDataProvider& in) {
  WideCoefficient c;
  c.mantissa = in.ConsumeIntegralInRange<std::int32_t>(-INT32_MAX, INT32_MAX);
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0) {  // normalised, as make_wide_coefficient() makes them
    while (c.mantissa != 0 && c.mantissa > -(1 << 30) && c.mantissa < (1 << 30)) c.mantissa *= 2;
  }
  c.shift = in.ConsumeIntegralInRange<std::uint8_t>(0, 62);
  return c;
}

/// round(x a b) in two roundings, from its definition (adrc/fixed_point.hpp).
i128 model_product_any2(std::int32_t x, const WideCoefficient& a, const WideCoefficient& b) {
  const i128 full = static_cast<i128>(x) * a.mantissa;
  int k = 0;
  while (floor_div_pow2(full, k) >= pow2(31) || floor_div_pow2(full, k) < -pow2(31)) ++k;
  const i128 t = round_div(full, k);
  const i128 p = t * b.mantissa;
  const int s = a.shift + b.shift - k;
  return saturate(s >= 0 ? round_div(p, s) : p * pow2(-s), kI32Min, kI32Max);
}

void check_product_any(FuzzedDataProvider& in) {
  const WideCoefficient a = fuzz_wide(in), b = fuzz_wide(in);
  const std::int32_t x = fuzz_i32(in);
  ADRC_FUZZ_CHECK(adrc::internal::product_any(x, a) ==
                  saturate(round_div(static_cast<i128>(x) * a.mantissa, a.shift), kI32Min, kI32Max));
  const std::int32_t two = adrc::internal::product_any(x, a, b);
  ADRC_FUZZ_CHECK(two == model_product_any2(x, a, b));
  // Within its two roundings of the exact x a b (where not saturated):
  // |two 2^S - x ma mb| <= 2^(S-1) + 2^(k-1) |mb|, S = sa + sb.
  const int S = a.shift + b.shift;
  const i128 exact = static_cast<i128>(x) * a.mantissa * b.mantissa;
  if (S <= 90 && two != INT32_MAX && two != INT32_MIN) {
    const i128 full = static_cast<i128>(x) * a.mantissa;
    int k = 0;
    while (floor_div_pow2(full, k) >= pow2(31) || floor_div_pow2(full, k) < -pow2(31)) ++k;
    const i128 mb = b.mantissa < 0 ? -static_cast<i128>(b.mantissa) : b.mantissa;
    const i128 err = static_cast<i128>(two) * pow2(S) - exact;
    const i128 bound = (S > 0 ? pow2(S - 1) : 1) + (k > 0 ? pow2(k - 1) * mb : 0);
    ADRC_FUZZ_CHECK(err <= bound && -err <= bound);
  }
}

void check_make_wide_coefficient(FuzzedDataProvider& in) {
  const double v = in.ConsumeBool() ? raw_double(in) : parameter(in, 1e-12, 3e9, true);
  const WideCoefficient k = adrc::make_wide_coefficient(v);
  ADRC_FUZZ_CHECK(k.shift <= 62 && k.mantissa != INT32_MIN);
  if (std::isnan(v) || v == 0.0) {
    ADRC_FUZZ_CHECK(k.mantissa == 0);
    return;
  }
  if (std::fabs(v) >= 2147483647.5) {
    ADRC_FUZZ_CHECK(k.shift == 0 && (k.mantissa == INT32_MAX || k.mantissa == -INT32_MAX));
  } else {
    if (k.shift > 0 && k.shift < 62) ADRC_FUZZ_CHECK(std::abs(static_cast<std::int64_t>(k.mantissa)) >= (1 << 30));
    ADRC_FUZZ_CHECK(std::fabs(static_cast<long double>(k.mantissa) -
                              std::ldexp(static_cast<long double>(v), k.shift)) <= 0.5L + 1e-9L);
  }
}

/// clamp_state, clamp_bits, clamp_wide: the bound where v is beyond it, `clamped` raised (never cleared).
template <int Bits>
void check_clamp_bits(std::int32_t v, std::uint32_t flag0) {
  std::uint32_t f = flag0;
  const std::int32_t r = adrc::internal::clamp_bits<Bits>(v, f);
  const i128 want = saturate(v, -pow2(Bits - 1), pow2(Bits - 1) - 1);
  ADRC_FUZZ_CHECK(r == want);
  ADRC_FUZZ_CHECK((f & flag0) == flag0 && ((f != 0) == (flag0 != 0 || want != v)));
}

void check_clamps(FuzzedDataProvider& in) {
  const std::int32_t v = fuzz_i32(in);
  const std::uint32_t flag0 = in.ConsumeBool() ? 0U : in.ConsumeIntegral<std::uint32_t>();
  std::uint32_t f = flag0;
  const std::int32_t r = adrc::internal::clamp_state(v, f);
  const i128 want = saturate(v, -pow2(30), pow2(30) - 1);
  ADRC_FUZZ_CHECK(r == want);
  ADRC_FUZZ_CHECK((f & flag0) == flag0 && ((f != 0) == (flag0 != 0 || want != v)));
  switch (in.ConsumeIntegralInRange<int>(0, 6)) {
    case 0:
      check_clamp_bits<2>(v, flag0);
      break;
    case 1:
      check_clamp_bits<8>(v, flag0);
      break;
    case 2:
      check_clamp_bits<16>(v, flag0);
      break;
    case 3:
      check_clamp_bits<17>(v, flag0);
      break;
    case 4:
      check_clamp_bits<29>(v, flag0);
      break;
    case 5:
      check_clamp_bits<30>(v, flag0);
      break;
    default:
      check_clamp_bits<31>(v, flag0);
      break;
  }
  // The wide state: [-2^62, 2^62) in units of 2^-32, a clamped one with its fraction cleared.
  const std::int64_t w = fuzz_i64(in);
  f = flag0;
  const adrc::internal::WideState s = adrc::internal::clamp_wide(w, f);
  const bool beyond = w >= (std::int64_t{1} << 62) || w < -(std::int64_t{1} << 62);
  const i128 want_w = !beyond ? i128{w} : (w < 0 ? -pow2(62) : (pow2(30) - 1) * pow2(32));
  ADRC_FUZZ_CHECK(s.value() == want_w);
  ADRC_FUZZ_CHECK((f & flag0) == flag0 && ((f != 0) == (flag0 != 0 || beyond)));
  ADRC_FUZZ_CHECK(adrc::internal::WideState::of(w).value() == w);
  ADRC_FUZZ_CHECK(adrc::internal::WideState::of(w).hi == floor_div_pow2(w, 32));
  ADRC_FUZZ_CHECK(adrc::internal::WideState::of_integer(v).value() == static_cast<i128>(v) * pow2(32));
}

/// The extended precision's arithmetic (Q15Wide) and the standard one's rescale (Q15Words).
void check_arithmetics(FuzzedDataProvider& in) {
  using W = adrc::internal::Q15Wide;
  using S = adrc::internal::Q15Words;
  constexpr i128 kLimit = static_cast<i128>(1) << 46;
  adrc::internal::WideGainTable<3> t;
  const std::size_t i = in.ConsumeIntegralInRange<std::size_t>(0, 2);
  const int post = in.ConsumeIntegralInRange<int>(0, 3);
  Coefficient c;
  c.mantissa = static_cast<std::int16_t>(in.ConsumeIntegralInRange<int>(-32767, 32767));
  c.shift = static_cast<std::uint8_t>(in.ConsumeIntegralInRange<int>(2, 62) + post);
  ADRC_FUZZ_CHECK(W::gain_ok(c, post));
  W::set(t, i, c, post);
  ADRC_FUZZ_CHECK(W::get(t, i, post) == (c.mantissa == 0 ? Coefficient{} : c));
  // round(x m / 2^(s - post)), ties up, for |x| < 2^47.
  const std::int64_t x =
      in.ConsumeIntegralInRange<std::int64_t>(-(std::int64_t{1} << 47) + 1, (std::int64_t{1} << 47) - 1);
  const i128 want = c.mantissa == 0 ? 0 : round_div(static_cast<i128>(x) * c.mantissa, c.shift - post);
  ADRC_FUZZ_CHECK(W::mul(x, t, i) == want);
  const std::int64_t a = in.ConsumeIntegralInRange<std::int64_t>(-(std::int64_t{1} << 61), std::int64_t{1} << 61);
  ADRC_FUZZ_CHECK(W::mul_add(a, x, t, i) == a + want);
  // Conversions, the states' clamp, the command.
  const std::int32_t raw = fuzz_i32(in);
  ADRC_FUZZ_CHECK(W::of(raw) == static_cast<i128>(raw) * 65536);
  ADRC_FUZZ_CHECK(W::raw(x / 2) == round_div(x / 2, 16));  // its domain: |v| < 2^46
  std::uint32_t f = 0;
  const std::int64_t v = fuzz_i64(in);
  const bool beyond = v >= kLimit || v < -kLimit;
  const i128 clamped = !beyond ? i128{v} : (v < 0 ? -kLimit : kLimit - 65536);
  ADRC_FUZZ_CHECK(W::clamp(v, f) == clamped);
  ADRC_FUZZ_CHECK((f != 0) == beyond);
  f = 0;
  ADRC_FUZZ_CHECK(W::operand(v, f) == W::clamp(v, f));
  f = 0;
  ADRC_FUZZ_CHECK(W::command(v, f) == round_div(clamped, 16) && f == 0);  // not reported
  // Rescales by 2^d: rounded (ties up) for d < 0, exact and clamped (reported) for d > 0.
  const int d = in.ConsumeIntegralInRange<int>(-70, 70);
  const std::int64_t sv = in.ConsumeIntegralInRange<std::int64_t>(-kLimit, kLimit - 1);
  f = 0;
  const i128 scaled = d <= 0 ? round_div(sv, -d) : static_cast<i128>(sv) * pow2(d);
  const bool wide_beyond = d > 0 && (scaled >= kLimit || scaled < -kLimit);
  ADRC_FUZZ_CHECK(W::rescale(sv, d, f) == (!wide_beyond ? scaled : (scaled < 0 ? -kLimit : kLimit - 65536)));
  ADRC_FUZZ_CHECK((f != 0) == wide_beyond);
  f = 0;
  const i128 scaled32 = d <= 0 ? round_div(raw, -d) : static_cast<i128>(raw) * pow2(d);
  const bool beyond32 = d > 0 && (scaled32 >= pow2(30) || scaled32 < -pow2(30));
  ADRC_FUZZ_CHECK(S::rescale(raw, d, f) == (!beyond32 ? scaled32 : (scaled32 < 0 ? -pow2(30) : pow2(30) - 1)));
  ADRC_FUZZ_CHECK((f != 0) == beyond32);
  ADRC_FUZZ_CHECK(S::of(raw) == raw && S::raw(raw) == raw);
}

/// The engine's command format: Q15 <-> raw / 2^(30 - e) of U, and its rescales.
void check_command_format(FuzzedDataProvider& in) {
  namespace ai = adrc::internal;
  const int e = in.ConsumeIntegralInRange<int>(adrc::kMinCommandExp, adrc::kMaxWideCommandExp);
  const int k = 15 - e;
  const std::int16_t q = in.ConsumeIntegral<std::int16_t>();
  ADRC_FUZZ_CHECK(ai::q15_to_command(q, e) == static_cast<i128>(q) * pow2(k));
  ADRC_FUZZ_CHECK(adrc::q15_to_signal(q) == static_cast<i128>(q) * pow2(13));
  // command_to_q15: every limited command, [-2^15, 2^15 - 1] Q15 LSB (the
  // bounds are Q15 values; +2^(30 - e) itself would round to 2^15).
  const std::int32_t full = std::int32_t{1} << (30 - e);
  const std::int32_t u = in.ConsumeIntegralInRange<std::int32_t>(-full, full - (std::int32_t{1} << k));
  ADRC_FUZZ_CHECK(ai::command_to_q15(u, e) == round_div(u, k));
  // rounded_q15: any u, but u + 2^(k-1) must fit (e = 14: ((u >> 0) + 1) >> 1 overflows at INT32_MAX).
  std::int32_t any = fuzz_i32(in);
  if (k >= 1 && any > INT32_MAX - (1 << (k - 1))) any = INT32_MAX - (1 << (k - 1));
  ADRC_FUZZ_CHECK(ai::rounded_q15<true>(any, e) == round_div(any, k));
  if (k >= 1) ADRC_FUZZ_CHECK(ai::rounded_q15<false>(any, e) == round_div(any, k));
  // rescale_command: d = e_from - e_to, the state word's rules.
  const int e_from = in.ConsumeIntegralInRange<int>(0, 62), e_to = in.ConsumeIntegralInRange<int>(0, 62);
  const int d = e_from - e_to;
  const std::int32_t v = fuzz_i32(in);
  std::uint32_t f = 0;
  const i128 scaled = d <= 0 ? round_div(v, -d) : static_cast<i128>(v) * pow2(d);
  const bool beyond = d > 0 && (scaled >= pow2(30) || scaled < -pow2(30));
  ADRC_FUZZ_CHECK(ai::rescale_command(v, e_from, e_to, f) ==
                  (!beyond ? scaled : (scaled < 0 ? -pow2(30) : pow2(30) - 1)));
  ADRC_FUZZ_CHECK((f != 0) == beyond);
  // rescale_wide (|v| < 2^62, the command formats' exponents): saturated at +-2^62.
  const int wf = in.ConsumeIntegralInRange<int>(adrc::kMinCommandExp, adrc::kMaxWideCommandExp);
  const int wt = in.ConsumeIntegralInRange<int>(adrc::kMinCommandExp, adrc::kMaxWideCommandExp);
  const std::int64_t w =
      in.ConsumeIntegralInRange<std::int64_t>(-(std::int64_t{1} << 62) + 1, (std::int64_t{1} << 62) - 1);
  f = 0;
  const int dw = wf - wt;
  const i128 sw = dw <= 0 ? round_div(w, -dw) : static_cast<i128>(w) * pow2(dw);
  const bool wide_beyond = dw > 0 && (sw > pow2(62) || sw < -pow2(62));
  ADRC_FUZZ_CHECK(ai::rescale_wide(w, wf, wt, f) == (!wide_beyond ? sw : (sw < 0 ? -pow2(62) : pow2(62))));
  ADRC_FUZZ_CHECK((f != 0) == wide_beyond);
}

void check_math(FuzzedDataProvider& in) {
  using namespace adrc::internal;
  const double x = in.ConsumeBool() ? raw_double(in) : parameter(in, 1e-6, 700.0, true);
  ADRC_FUZZ_CHECK(is_finite(x) == std::isfinite(x));
  ADRC_FUZZ_CHECK(cabs(x) == std::fabs(x) || std::isnan(x));
  const int k = in.ConsumeIntegralInRange<int>(-1074, 1023);
  ADRC_FUZZ_CHECK(adrc::internal::pow2(k) == std::ldexp(1.0, k));
  if (std::isnan(x)) {
    ADRC_FUZZ_CHECK(std::isnan(cexp(x)) && std::isnan(cexpm1(x)) && std::isnan(csqrt(x)));
    return;
  }
  if (std::fabs(x) <= 700.0) {
    const double e = std::exp(x);
    ADRC_FUZZ_CHECK(ulps(cexp(x), e) <= 2.0);
    const double em1 = std::expm1(x);
    if (std::fabs(x) < 0.35 && em1 != 0.0) ADRC_FUZZ_CHECK(ulps(cexpm1(x), em1) <= 2.0);
  }
  if (x > 709.79) ADRC_FUZZ_CHECK(std::isinf(cexp(x)));
  if (x < -745.2) ADRC_FUZZ_CHECK(cexp(x) == 0.0);
  if (x >= 0.0 && std::isfinite(x) && x > 0.0) ADRC_FUZZ_CHECK(ulps(csqrt(x), std::sqrt(x)) <= 1.0);
  if (x < 0.0) ADRC_FUZZ_CHECK(std::isnan(csqrt(x)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  while (in.remaining_bytes() > 0) {
    switch (in.ConsumeIntegralInRange<int>(0, 9)) {
      case 0:
        check_gain_product(in);
        break;
      case 1:
        check_gain_tables(in);
        break;
      case 2:
        check_product_any(in);
        break;
      case 3:
        check_clamps(in);
        break;
      case 4:
        check_arithmetics(in);
        break;
      case 5:
        check_command_format(in);
        break;
      case 6:
        check_make_coefficient(in);
        break;
      case 7:
        check_make_wide_coefficient(in);
        break;
      case 8:
        check_q15_q31(in);
        break;
      default:
        check_math(in);
        break;
    }
  }
  return 0;
}
