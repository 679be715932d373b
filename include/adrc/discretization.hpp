// adrc/discretization.hpp: exact zero-order-hold discretisation of the
// measurement filters used by the PIDF controllers, constexpr.
//
// The continuous filter x' = A x + B y is discretised with y held over each
// sample period; the controller uses the "current" form
//   x(k) = Ad x(k-1) + Bd y(k),
// so that the filtered value answers y(k) in the same tick (like the ADRC's
// current observer). Its DC gain is 1 and it tends to the continuous filter
// as h -> 0.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <limits>

#include "adrc/internal/constexpr_math.hpp"

namespace adrc {

/// First-order low-pass 1/(Tf s + 1): yf(k) = a yf(k-1) + (1 - a) y(k), a = exp(-h/Tf).
struct FirstOrderFilter {
  double a = 0.0;
  double b = 1.0;  ///< 1 - a, from expm1 so that small h/Tf keeps its digits
};

/// Second-order low-pass 1/(Tf^2 s^2 + 2 d Tf s + 1) with states [yf, yf'].
struct SecondOrderFilter {
  std::array<std::array<double, 2>, 2> ad{};
  std::array<double, 2> bd{};
};

[[nodiscard]] constexpr FirstOrderFilter discretize_first_order(double tf_s, double sample_period_s) {
  const double x = -sample_period_s / tf_s;
  return {internal::cexp(x), -internal::cexpm1(x)};
}

namespace internal {

using Mat3 = std::array<std::array<double, 3>, 3>;

constexpr Mat3 mat3_mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      for (unsigned k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

/// Matrix exponential of a 3x3 matrix by scaling and squaring with a
/// degree-18 Taylor polynomial (norm scaled below 1/2: truncation < 1e-22).
constexpr Mat3 expm3(Mat3 m) {
  double norm = 0.0;
  for (const auto& row : m) {
    double s = 0.0;
    for (double v : row) s += cabs(v);
    norm = s > norm ? s : norm;
  }
  if (!is_finite(norm)) {  // overflowing entries: no exponential (the loop below would never end)
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    return {{{kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}}};
  }
  int squarings = 0;
  while (norm > 0.5) { norm *= 0.5; ++squarings; }
  const double scale = pow2(-squarings);
  for (auto& row : m)
    for (double& v : row) v *= scale;
  Mat3 result{};
  for (unsigned i = 0; i < 3; ++i) result[i][i] = 1.0;
  for (int n = 18; n >= 1; --n) {  // Horner: I + m/1 (I + m/2 (I + ...))
    Mat3 t = mat3_mul(m, result);
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) result[i][j] = (i == j ? 1.0 : 0.0) + t[i][j] / n;
  }
  for (int s = 0; s < squarings; ++s) result = mat3_mul(result, result);
  return result;
}

}  // namespace internal

/// Exact ZOH of [yf, yf']' = [[0, 1], [-1/Tf^2, -2 d/Tf]] [yf, yf'] + [0, 1/Tf^2] y,
/// through the exponential of the augmented matrix [[A h, B h], [0, 0]].
[[nodiscard]] constexpr SecondOrderFilter discretize_second_order(double tf_s, double damping,
                                                                  double sample_period_s) {
  const double h = sample_period_s;
  const double w2 = 1.0 / (tf_s * tf_s);
  internal::Mat3 m{};
  m[0][1] = h;
  m[1][0] = -w2 * h;
  m[1][1] = -2.0 * damping / tf_s * h;
  m[1][2] = w2 * h;
  const internal::Mat3 e = internal::expm3(m);
  SecondOrderFilter f;
  f.ad = {{{e[0][0], e[0][1]}, {e[1][0], e[1][1]}}};
  f.bd = {e[0][2], e[1][2]};
  return f;
}

}  // namespace adrc
