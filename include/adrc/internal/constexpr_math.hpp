// adrc/internal/constexpr_math.hpp: exp, sqrt and friends usable in constant
// expressions (C++17's std::exp and std::sqrt are not constexpr).
//
// Accuracy, in double, tested against std:: in tests/sim/constexpr_math_test.cpp:
// - cexp(x): within 2 ulp for -700 <= x <= 700 (Cody-Waite reduction by ln 2,
//   degree-22 Taylor polynomial on |r| <= ln2/2, exact scaling by 2^k);
//   returns 0 below -745 and +infinity above 709.78.
// - cexpm1(x): e^x - 1 within 2 ulp for |x| < 0.35, else cexp(x) - 1.
// - csqrt(x): within 1 ulp for 0 <= x (scaling by powers of 4, Newton).
// NaN in gives NaN out where a result is defined; these are design-time
// helpers, not per-tick code.
#pragma once

#include <limits>
#include <type_traits>

namespace adrc::internal {

// The helpers below are templates of the real type R: double for the
// design functions (at compile time or in main), float for the designs a
// target without a double FPU makes itself (the relay tuner's Q15
// hand-over), so that neither pulls in the other's arithmetic.

/// True for every finite R; false for NaN and +-infinity. Constexpr.
template <typename R>
[[nodiscard]] constexpr bool is_finite(R x) {
  static_assert(std::is_floating_point_v<R>, "is_finite of a floating-point value");
  return x == x && x <= std::numeric_limits<R>::max() && x >= -std::numeric_limits<R>::max();
}

template <typename R>
[[nodiscard]] constexpr R cabs(R x) {
  return x < R(0) ? -x : x;
}
template <typename R>
[[nodiscard]] constexpr R cmax(R a, R b) {
  return a < b ? b : a;
}

/// 2^k exactly, for -1074 <= k <= 1023 (double; float: -149 <= k <= 127).
template <typename R = double>
[[nodiscard]] constexpr R pow2(int k) {
  R result = R(1);
  R factor = k >= 0 ? R(2) : R(0.5);
  int n = k >= 0 ? k : -k;
  while (n > 0) {  // binary powering: exact, since every factor is a power of two
    if ((n & 1) != 0) result *= factor;
    factor *= factor;
    n >>= 1;
  }
  return result;
}

/// e^x (see the accuracy note at the top of the file).
[[nodiscard]] constexpr double cexp(double x) {
  if (x != x) return x;
  if (x > 709.782712893384) return std::numeric_limits<double>::infinity();
  if (x < -745.2) return 0.0;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 0x3FE62E42FEE00000: exact k*hi
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  const double kd = x * kInvLn2;
  const int k = static_cast<int>(kd < 0.0 ? kd - 0.5 : kd + 0.5);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  // Taylor series of e^r, Horner form, |r| <= 0.3466: the degree-22 term is < 1e-33.
  double sum = 1.0;
  for (int n = 22; n >= 1; --n) sum = 1.0 + sum * r / n;
  // Scale in two steps so that results near the subnormal range stay exact.
  if (k < -1000) return sum * pow2(k + 200) * pow2(-200);
  if (k > 1000) return sum * pow2(k - 200) * pow2(200);
  return sum * pow2(k);
}

/// e^x - 1, accurate also for small |x| (Taylor series for |x| < 0.35).
[[nodiscard]] constexpr double cexpm1(double x) {
  if (x != x) return x;
  if (cabs(x) >= 0.35) return cexp(x) - 1.0;
  double sum = 1.0;  // (e^x - 1)/x = sum x^n/(n+1)!, degree 20: < 1e-30 left over
  for (int n = 21; n >= 2; --n) sum = 1.0 + sum * x / n;
  return x * sum;
}

/// Square root; NaN for negative input.
[[nodiscard]] constexpr double csqrt(double x) {
  if (x != x || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0 || x > std::numeric_limits<double>::max()) return x;
  // Bring m = x / 4^e into [0.25, 1), so that sqrt(x) = sqrt(m) * 2^e.
  double m = x;
  int e = 0;
  while (m >= 1.0) { m *= 0.25; ++e; }
  while (m < 0.25) { m *= 4.0; --e; }
  double s = 0.5 + 0.5 * m;  // > sqrt(m) on the interval: Newton converges from above
  for (int i = 0; i < 8; ++i) s = 0.5 * (s + m / s);
  double r = s * pow2(e);
  // One correction step on the full-size value rounds to the nearest neighbour.
  r = 0.5 * (r + x / r);
  return r;
}

}  // namespace adrc::internal
