// fuzz_fixed_point: the fixed-point primitives of adrc/fixed_point.hpp and
// the Q15 helpers of adrc/q15_controllers.hpp against straightforward models
// in __int128 and long double (docs/fixed-point.md states the arithmetic), and
// the constexpr math of adrc/internal/constexpr_math.hpp against <cmath>.
//
// Every case consumes a selector and its operands; a mismatch aborts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "adrc/fixed_point.hpp"
#include "adrc/internal/constexpr_math.hpp"
#include "adrc/q15_controllers.hpp"
#include "fuzz_common.hpp"

namespace {

using adrc::Coefficient;
using adrc::Q15;
using adrc::Q31;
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

/// docs/fixed-point.md: round(x m / 2^s) to nearest, ties up, saturated to int32.
std::int32_t model_mul_coefficient(std::int16_t m, int s, std::int32_t x) {
  const i128 p = static_cast<i128>(x) * m;
  const i128 q = s == 0 ? p : floor_div_pow2(p + (static_cast<i128>(1) << (s - 1)), s);
  return static_cast<std::int32_t>(saturate(q, kI32Min, kI32Max));
}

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
    case 5: return INT32_MIN;
    case 6: return INT32_MAX;
    case 7: return in.ConsumeIntegralInRange<std::int32_t>(-70000, 70000);
    default: return in.ConsumeIntegral<std::int32_t>();
  }
}

/// |a - b| in units in the last place of b (b finite, non-zero).
double ulps(double a, double b) { return std::fabs(a - b) / (std::nextafter(std::fabs(b), HUGE_VAL) - std::fabs(b)); }

void check_mul_coefficient(FuzzedDataProvider& in) {
  const Coefficient c = fuzz_coefficient(in, false);
  const std::int32_t x = fuzz_i32(in);
  const std::int32_t want = model_mul_coefficient(c.mantissa, c.shift, x);
  ADRC_FUZZ_CHECK(adrc::mul_coefficient(c, x) == want);
  ADRC_FUZZ_CHECK(adrc::internal::mul_coefficient_wide(c, x) == want);
  ADRC_FUZZ_CHECK(adrc::internal::mul_coefficient_split(c, x) == want);
}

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

void check_state_format(FuzzedDataProvider& in) {
  constexpr int kShift = adrc::kStateFracBits - 15;
  const std::int16_t q = in.ConsumeIntegral<std::int16_t>();
  ADRC_FUZZ_CHECK(adrc::q15_to_state(q) == static_cast<i128>(q) * (static_cast<i128>(1) << kShift));
  const std::int32_t s = fuzz_i32(in);
  const std::int32_t t = fuzz_i32(in);
  // state_to_q15: round to nearest (ties up), saturate.
  ADRC_FUZZ_CHECK(adrc::state_to_q15(s) ==
                  saturate(floor_div_pow2(static_cast<i128>(s) + (static_cast<i128>(1) << (kShift - 1)), kShift),
                           INT16_MIN, INT16_MAX));
  ADRC_FUZZ_CHECK(adrc::state_add(s, t) == saturate(static_cast<i128>(s) + t, kI32Min, kI32Max));
  ADRC_FUZZ_CHECK(adrc::state_sub(s, t) == saturate(static_cast<i128>(s) - t, kI32Min, kI32Max));
  const int k = in.ConsumeIntegralInRange<int>(0, 31);
  ADRC_FUZZ_CHECK(adrc::internal::scale_pow2(s, k) == saturate(static_cast<i128>(s) * (static_cast<i128>(1) << k), kI32Min, kI32Max));
  // command_to_q15: a command format with frac_bits fractional bits to Q15.
  // Its domain: |u| <= 2^frac_bits, the command format's full scale.
  const int frac_bits = in.ConsumeIntegralInRange<int>(16, 30);
  const int sh = frac_bits - 15;
  const std::int32_t full = std::int32_t{1} << frac_bits;
  const std::int32_t u = s < -full ? -full : (s > full ? full : s);
  ADRC_FUZZ_CHECK(adrc::internal::command_to_q15(u, frac_bits).raw() ==
                  saturate(floor_div_pow2(static_cast<i128>(u) + (static_cast<i128>(1) << (sh - 1)), sh), INT16_MIN,
                           INT16_MAX));
}

void check_limit_command(FuzzedDataProvider& in) {
  adrc::Q15Limits l;
  l.u_min = fuzz_i32(in);
  l.u_max = fuzz_i32(in);
  if (l.u_min > l.u_max) std::swap(l.u_min, l.u_max);
  l.max_step = in.ConsumeBool() ? 0 : in.ConsumeIntegralInRange<std::int32_t>(0, INT32_MAX);
  std::int32_t u_prev = fuzz_i32(in);
  if (in.ConsumeBool()) u_prev = u_prev < l.u_min ? l.u_min : (u_prev > l.u_max ? l.u_max : u_prev);
  const std::int32_t u = fuzz_i32(in);
  // Rate (in exact arithmetic), then magnitude.
  i128 v = u;
  if (l.max_step != 0) {
    const i128 du = static_cast<i128>(u) - u_prev;
    if (du > l.max_step) v = static_cast<i128>(u_prev) + l.max_step;
    if (du < -static_cast<i128>(l.max_step)) v = static_cast<i128>(u_prev) - l.max_step;
  }
  v = saturate(v, l.u_min, l.u_max);
  ADRC_FUZZ_CHECK(adrc::internal::limit_command(u, u_prev, l) == v);
}

void check_math(FuzzedDataProvider& in) {
  using namespace adrc::internal;
  const double x = in.ConsumeBool() ? raw_double(in) : parameter(in, 1e-6, 700.0, true);
  ADRC_FUZZ_CHECK(is_finite(x) == std::isfinite(x));
  ADRC_FUZZ_CHECK(cabs(x) == std::fabs(x) || std::isnan(x));
  const int k = in.ConsumeIntegralInRange<int>(-1074, 1023);
  ADRC_FUZZ_CHECK(pow2(k) == std::ldexp(1.0, k));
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
    switch (in.ConsumeIntegralInRange<int>(0, 5)) {
      case 0: check_mul_coefficient(in); break;
      case 1: check_make_coefficient(in); break;
      case 2: check_q15_q31(in); break;
      case 3: check_state_format(in); break;
      case 4: check_limit_command(in); break;
      default: check_math(in); break;
    }
  }
  return 0;
}
