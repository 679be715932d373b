// adrc/limits.hpp: output magnitude and rate limits shared by all controllers.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <cstdint>
#include <limits>

#include "adrc/internal/constexpr_math.hpp"
#include "adrc/status.hpp"
#include "adrc/units.hpp"

namespace adrc {

/// Limits on the command a controller applies. Infinite values switch a limit
/// off; the defaults impose none. Built as `{}` (none), `{lo, hi}` (bounds
/// only) or `{lo, hi, PerSecond{r}}`: the rate is named, so that a bare
/// number (a per-tick step, say) does not compile in its place.
template <typename T>
struct OutputLimits {
  /// No limits.
  constexpr OutputLimits() = default;
  /// Magnitude bounds lo < hi, units of u; no rate limit.
  constexpr OutputLimits(T lo, T hi) : u_min(lo), u_max(hi) {}
  /// Magnitude bounds and a rate limit in units of u per second (rounded once to T).
  constexpr OutputLimits(T lo, T hi, PerSecond rate)
      : u_min(lo), u_max(hi), rate_per_s(static_cast<T>(rate.value())) {}

  T u_min = -std::numeric_limits<T>::infinity();       ///< lowest command, units of u
  T u_max = std::numeric_limits<T>::infinity();        ///< highest command, > u_min
  T rate_per_s = std::numeric_limits<T>::infinity();   ///< largest |du/dt|, units of u per second, > 0
};

/// kInvalidLimits for a NaN bound or u_min >= u_max; kInvalidRateLimit for a
/// NaN or non-positive rate limit. Infinite bounds and rates are accepted.
/// Compares in T only (no conversion to double: a float controller's
/// set_limits() runs it in the tick's arithmetic).
template <typename T>
[[nodiscard]] constexpr Status validate(const OutputLimits<T>& limits) {
  const T lo = limits.u_min;
  const T hi = limits.u_max;
  const T rate = limits.rate_per_s;
  if (lo != lo || hi != hi || !(lo < hi)) return Status::kInvalidLimits;
  if (lo == std::numeric_limits<T>::infinity()) return Status::kInvalidLimits;
  if (hi == -std::numeric_limits<T>::infinity()) return Status::kInvalidLimits;
  if (rate != rate || !(rate > T(0))) return Status::kInvalidRateLimit;
  return Status::kOk;
}

/// Limits as a float controller's tick applies them, part of every float
/// coefficient set: the bounds, the rate as configured and its per-tick step
/// rate_per_s h (computed in double by the design function, so that apply()
/// needs no double arithmetic; infinity: no rate limit).
template <typename T>
struct TickLimits {
  T u_min = -std::numeric_limits<T>::infinity();
  T u_max = std::numeric_limits<T>::infinity();
  T rate_per_s = std::numeric_limits<T>::infinity();
  T max_step = std::numeric_limits<T>::infinity();  ///< rate_per_s h, units of u per tick
};

/// Validates limits (validate()) and computes their per-tick step for sample period h.
template <typename T>
[[nodiscard]] constexpr Designed<TickLimits<T>> design_tick_limits(const OutputLimits<T>& limits, double h) {
  Designed<TickLimits<T>> out;
  out.status = validate(limits);
  if (out.status != Status::kOk) return out;
  const double per_tick = static_cast<double>(limits.rate_per_s) * h;
  const bool limited = internal::is_finite(per_tick);
  out.coefficients = {limits.u_min, limits.u_max, limits.rate_per_s,
                      limited ? static_cast<T>(per_tick) : std::numeric_limits<T>::infinity()};
  return out;
}

/// Validates limits (validate()) and computes their per-tick step
/// rate_per_s h in T, for a controller's set_limits() at run time: O(1), no
/// double arithmetic (the float product is within half an ulp of float of
/// the exact one, and may differ by one ulp from design_tick_limits(), which
/// rounds the product of the double h once). An infinite or overflowing
/// product: no rate limit.
template <typename T>
[[nodiscard]] constexpr Designed<TickLimits<T>> tick_limits_in_type(const OutputLimits<T>& limits,
                                                                    T sample_period_s) {
  Designed<TickLimits<T>> out;
  out.status = validate(limits);
  if (out.status != Status::kOk) return out;
  const T per_tick = limits.rate_per_s * sample_period_s;
  const bool limited = per_tick - per_tick == T(0);  // finite (IEEE: never built with -ffast-math)
  out.coefficients = {limits.u_min, limits.u_max, limits.rate_per_s,
                      limited ? per_tick : std::numeric_limits<T>::infinity()};
  return out;
}

namespace internal {

/// True when all three are finite, in one comparison: x - x is 0 for every
/// finite x and NaN for NaN and +-infinity, and a NaN survives the sum (IEEE
/// arithmetic; the library is never built with -ffast-math).
#if defined(__arm__) && !defined(__ARM_FP)
// Soft-float cores (Cortex-M0+): test the exponent bits as integers instead,
// a few instructions where three library subtractions cost hundreds.
template <typename T>
[[nodiscard]] constexpr bool finite_bits(T x) {
  if constexpr (sizeof(T) == 4) {
    return ((__builtin_bit_cast(std::uint32_t, x) >> 23) & 0xFFU) != 0xFFU;
  } else {
    return ((__builtin_bit_cast(std::uint64_t, x) >> 52) & 0x7FFU) != 0x7FFU;
  }
}
template <typename T>
[[nodiscard]] constexpr bool finite_samples(T a, T b, T c) {
  return finite_bits(a) & finite_bits(b) & finite_bits(c);
}
template <typename T>
[[nodiscard]] constexpr bool finite_samples(T a, T b) {
  return finite_bits(a) & finite_bits(b);
}
#else
template <typename T>
[[nodiscard]] constexpr bool finite_samples(T a, T b, T c) {
  return (a - a) + (b - b) + (c - c) == T(0);
}
template <typename T>
[[nodiscard]] constexpr bool finite_samples(T a, T b) {
  return (a - a) + (b - b) == T(0);
}
#endif

/// True when x is neither NaN nor infinite; cheap enough for every tick
/// (a subtraction and a comparison with an FPU, an integer test without).
template <typename T>
[[nodiscard]] constexpr bool finite_sample(T x) {
#if defined(__arm__) && !defined(__ARM_FP)
  return finite_bits(x);
#else
  return x - x == T(0);
#endif
}

}  // namespace internal
}  // namespace adrc
