// adrc/internal/loop_response.hpp: the frequency response of a discrete ADRC
// loop on a process model with dead time, and its robustness figures, in
// float or double without the math library (float: +, -, *, / only, so the
// same bits on every core; double: the standard library on the host). What
// the relay tuner's Ms-bounded design (RelayTuner::refine) evaluates on the
// target. Not a public API.
//
// The controller is the runtime's ADRC (docs/theory.md, section 5): the
// current observer of the integrator chain with the disturbance state,
//   xp(k+1) = Phi xh(k) + Gam u(k - d),  xh(k) = xp(k) + L (y(k) - xp1(k)),
//   u(k) = (kp r(k) - K xh(k)) / b0,  K = [kp, 1] or [kp, kd, 1],
// d the delay-aware ADRC's compensation (0: the plain ADRC). With M = I - L
// e1^T, A = Phi M and z = e^(j w h), its feedback part u = Cy(z) y is
//   Cy = -(K M a + K L) / (b0 + z^-d K M g),
//   a = (z I - A)^-1 Phi L,  g = (z I - A)^-1 Gam.
// The plant behind the zero-order hold, its dead time L = (m + theta) h
// (m whole samples, 0 <= theta < 1): exact for K e^(-s L) / (T s + 1)
// (FOPDT) and K e^(-s L) / s (IPDT), the hold's input switching theta h
// into each sample period,
//   FOPDT  P = K z^-m ((1 - a1) (z - 1) + (1 - a)) / (z (z - a)),
//          a = e^(-h / T), a1 = e^(-(1 - theta) h / T),
//   IPDT   P = K h z^-m ((1 - theta) (z - 1) + 1) / (z (z - 1));
// for K e^(-s L) / (T s + 1)^2 (SOPDT) the continuous response behind the
// hold taken as e^(-s h / 2) sinc(w h / 2) (the aliases left out: within
// 1 % of |P| for w h <= 0.3 and 4 % for w h <= 1 when T >= h / 2,
// tests/tools/relay_tuner_test.cpp). The loop gain is G_loop = -Cy P.
#pragma once

#include <cmath>
#include <cstdint>

namespace adrc::internal {

template <typename T>
struct Complex {
  T re{}, im{};
};
template <typename T>
constexpr Complex<T> operator+(Complex<T> a, Complex<T> b) {
  return {a.re + b.re, a.im + b.im};
}
template <typename T>
constexpr Complex<T> operator-(Complex<T> a, Complex<T> b) {
  return {a.re - b.re, a.im - b.im};
}
template <typename T>
constexpr Complex<T> operator*(Complex<T> a, Complex<T> b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
template <typename T>
constexpr Complex<T> operator*(T s, Complex<T> a) {
  return {s * a.re, s * a.im};
}
template <typename T>
constexpr T norm2(Complex<T> a) {
  return a.re * a.re + a.im * a.im;
}
/// a / b; b != 0.
template <typename T>
constexpr Complex<T> operator/(Complex<T> a, Complex<T> b) {
  const T n = norm2(b);
  return {(a.re * b.re + a.im * b.im) / n, (a.im * b.re - a.re * b.im) / n};
}

/// e^(-j x): cos x - j sin x. Float: x reduced by the nearest multiple of
/// pi / 2 (the reduction's error grows as x's own rounding, about 1e-3 rad
/// at x = 1e4), then the Taylor series to degree 10 on |r| <= pi / 4 (its
/// truncation below 2e-9; float's rounding adds a few ulp). Beyond 2^30
/// quarter turns a float holds no phase (its ulp there is hundreds of
/// radians): such an x gives 1, a NaN stays NaN, never an overflowing
/// conversion. Double: std::cos, std::sin.
inline Complex<float> unit_lag(float x) {
  const float two_over_pi = 0.63661977236758134f;
  const float half_pi_hi = 1.5707963705062866f, half_pi_lo = -4.3711388286737929e-08f;
  const float k = x * two_over_pi;
  if (!(k > -1073741824.0f && k < 1073741824.0f)) return {k < 0.0f || k > 0.0f ? 1.0f : k, 0.0f};
  const auto n = static_cast<std::int32_t>(k < 0.0f ? k - 0.5f : k + 0.5f);  // the nearest quarter turn
  const float r = (x - float(n) * half_pi_hi) - float(n) * half_pi_lo;
  const float r2 = r * r;
  const float s = r * (1.0f + r2 * (-1.0f / 6 + r2 * (1.0f / 120 + r2 * (-1.0f / 5040 + r2 * (1.0f / 362880)))));
  const float c =
      1.0f + r2 * (-0.5f + r2 * (1.0f / 24 + r2 * (-1.0f / 720 + r2 * (1.0f / 40320 + r2 * (-1.0f / 3628800)))));
  float cos_x = c, sin_x = s;
  switch (n & 3) {
    case 1: cos_x = -s; sin_x = c; break;
    case 2: cos_x = -c; sin_x = -s; break;
    case 3: cos_x = s; sin_x = -c; break;
    default: break;
  }
  return {cos_x, -sin_x};
}
inline Complex<double> unit_lag(double x) { return {std::cos(x), -std::sin(x)}; }

/// The discrete ADRC of the header comment: order, h, b0, the law's kp (and
/// kd), the discrete observer's gains L and the delay compensation d.
template <typename T>
struct DiscreteAdrcLoop {
  int order = 1;
  T h{}, b0{}, kp{}, kd{};
  T l[3]{};  // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays): L, entry 2 of order 2
  std::int32_t delay_samples = 0;
};

/// The sampled process model of the loop (the header comment): kind 0
/// FOPDT, 1 SOPDT (equal lags), 2 IPDT, sampled at h; its dead time as m
/// whole samples and the fraction theta; 1 - a and 1 - a1 of the FOPDT,
/// computed where exp() is at hand (relay_tuner.hpp: sampled_process()).
template <typename T>
struct ProcessResponse {
  int kind = 0;
  T gain{}, time_constant_s{}, delay_s{};
  T h{};
  std::int32_t whole_samples = 0;  ///< m
  T fraction{};                    ///< theta in [0, 1)
  T one_minus_a{}, one_minus_a1{};
};

/// z - 1 and z on the unit circle at w h, with the digits of z - 1 for a
/// small w h: z - 1 = -2 sin^2(w h / 2) + j sin(w h) (cos(w h) - 1 would
/// lose them in float).
template <typename T>
struct UnitCirclePoint {
  Complex<T> z_minus_1, z;
};
template <typename T>
UnitCirclePoint<T> unit_circle_point(T w, T h) {
  const Complex<T> half = unit_lag(w * h / T(2)), full = unit_lag(w * h);
  const Complex<T> zm1{T(-2) * half.im * half.im, -full.im};
  return {zm1, Complex<T>{T(1) + zm1.re, zm1.im}};
}

/// Cy(e^(j w h)) of the header comment. z I - A is formed as (z - 1) I +
/// (I - A) (unit_circle_point()). Solved by Gaussian elimination without
/// pivoting: the pivots are z - 1 + (Phi L)_1 and its successors, away from
/// 0 on the unit circle (the observer's poles lie inside).
template <typename T>
Complex<T> adrc_feedback_response(const DiscreteAdrcLoop<T>& c, T w, const UnitCirclePoint<T>& zp) {
  const T h = c.h;
  const int n = c.order + 1;
  // I - Phi (Phi the integrator chain with the disturbance state: its
  // diagonal is 1) and Gam.
  T i_phi[3][3] = {};  // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays)
  T gam[3] = {};       // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays)
  T phi_l[3] = {};     // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays)
  if (c.order == 1) {
    i_phi[0][1] = -h;
    gam[0] = c.b0 * h;
    phi_l[0] = c.l[0] + h * c.l[1];
    phi_l[1] = c.l[1];
  } else {
    i_phi[0][1] = -h;
    i_phi[0][2] = -h * h / T(2);
    i_phi[1][2] = -h;
    gam[0] = c.b0 * h * h / T(2);
    gam[1] = c.b0 * h;
    phi_l[0] = c.l[0] + h * c.l[1] + h * h / T(2) * c.l[2];
    phi_l[1] = c.l[1] + h * c.l[2];
    phi_l[2] = c.l[2];
  }
  const Complex<T> z_minus_1 = zp.z_minus_1;
  // m = (z - 1) I + I - Phi (I - L e1^T): column 0 gains Phi L.
  Complex<T> m[3][3] = {};  // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays)
  Complex<T> rhs[3][2] = {};  // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays): Phi L, Gam
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) m[i][j] = Complex<T>{i_phi[i][j] + (j == 0 ? phi_l[i] : T(0)), T(0)};
    m[i][i] = m[i][i] + z_minus_1;
    rhs[i][0] = Complex<T>{phi_l[i], T(0)};
    rhs[i][1] = Complex<T>{gam[i], T(0)};
  }
  // One reciprocal per pivot (one real division each: soft float's
  // dearest operation), then products only.
  Complex<T> inverse_pivot[3] = {};  // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays)
  for (int p = 0; p < n; ++p) {
    const T scale = T(1) / norm2(m[p][p]);
    inverse_pivot[p] = Complex<T>{m[p][p].re * scale, -m[p][p].im * scale};
    for (int i = p + 1; i < n; ++i) {
      const Complex<T> f = m[i][p] * inverse_pivot[p];
      for (int j = p; j < n; ++j) m[i][j] = m[i][j] - f * m[p][j];
      for (int r = 0; r < 2; ++r) rhs[i][r] = rhs[i][r] - f * rhs[p][r];
    }
  }
  Complex<T> a[3] = {}, g[3] = {};  // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays)
  for (int i = n - 1; i >= 0; --i) {
    Complex<T> sa = rhs[i][0], sg = rhs[i][1];
    for (int j = i + 1; j < n; ++j) {
      sa = sa - m[i][j] * a[j];
      sg = sg - m[i][j] * g[j];
    }
    a[i] = sa * inverse_pivot[i];
    g[i] = sg * inverse_pivot[i];
  }
  // K M = K less (K L) e1^T.
  const T k[3] = {c.kp, c.order == 1 ? T(1) : c.kd, T(1)};  // NOLINT(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays)
  T kl = T(0);
  for (int i = 0; i < n; ++i) kl += k[i] * c.l[i];
  T kma_re = kl, kma_im = T(0), kmg_re = T(0), kmg_im = T(0);
  for (int i = 0; i < n; ++i) {
    const T km = i == 0 ? k[0] - kl : k[i];
    kma_re += km * a[i].re;
    kma_im += km * a[i].im;
    kmg_re += km * g[i].re;
    kmg_im += km * g[i].im;
  }
  const Complex<T> delayed = unit_lag(w * h * T(c.delay_samples)) * Complex<T>{kmg_re, kmg_im};
  const Complex<T> cy = Complex<T>{kma_re, kma_im} / (Complex<T>{c.b0, T(0)} + delayed);
  return {-cy.re, -cy.im};
}

template <typename T>
Complex<T> adrc_feedback_response(const DiscreteAdrcLoop<T>& c, T w) {
  return adrc_feedback_response(c, w, unit_circle_point(w, c.h));
}

/// The sampled plant P(e^(j w h)) of the header comment.
template <typename T>
Complex<T> process_response(const ProcessResponse<T>& p, T w, const UnitCirclePoint<T>& zp) {
  const T h = p.h;
  if (p.kind != 1) {
    const Complex<T> delay = unit_lag(w * h * T(p.whole_samples));  // z^-m
    Complex<T> num{}, den{};
    if (p.kind == 0) {
      num = Complex<T>{p.gain * (p.one_minus_a1 * zp.z_minus_1.re + p.one_minus_a), p.gain * p.one_minus_a1 * zp.z_minus_1.im};
      den = zp.z * Complex<T>{zp.z_minus_1.re + p.one_minus_a, zp.z_minus_1.im};
    } else {
      const T k = p.gain * h, r = T(1) - p.fraction;
      num = Complex<T>{k * (r * zp.z_minus_1.re + T(1)), k * r * zp.z_minus_1.im};
      den = zp.z * zp.z_minus_1;
    }
    return delay * (num / den);
  }
  const T x = w * h / T(2);
  const T sinc = x < T(1e-4) ? T(1) - x * x / T(6) : [&] {
    const Complex<T> e = unit_lag(x);
    return -e.im / x;  // sin(x) / x
  }();
  const Complex<T> lag = Complex<T>{p.gain, T(0)} / Complex<T>{T(1), w * p.time_constant_s};
  const Complex<T> g = lag / Complex<T>{T(1), w * p.time_constant_s};
  return sinc * (unit_lag(w * (p.delay_s + h / T(2))) * g);
}

/// The margins' tests between two neighbouring points of the grid (G_loop
/// at each): a crossing of the negative real axis between -2 and -1/2
/// fails (a gain margin below 2 above, or above 1/2 below), and so does a
/// gain crossover outside [-150, 0] deg.
template <typename T>
bool crossings_hold(Complex<T> prev, Complex<T> loop) {
  if ((prev.im < T(0)) != (loop.im < T(0))) {  // the real axis
    const T t = prev.im / (prev.im - loop.im);
    const T re = prev.re + t * (loop.re - prev.re);
    if (re > T(-2) && re < T(-0.5)) return false;
  }
  const T mp = norm2(prev) - T(1), mc = norm2(loop) - T(1);
  if ((mp < T(0)) != (mc < T(0))) {  // |G_loop| = 1
    const T t = mp / (mp - mc);
    const Complex<T> x{T(1) + prev.re + t * (loop.re - prev.re), prev.im + t * (loop.im - prev.im)};
    const T pm_min = T(0.26794919);  // (2 sin 15 deg)^2
    if (!(norm2(x) >= pm_min) || x.im > T(0)) return false;  // x = 1 + G_loop: G_loop's phase in [-150, 0] deg
  }
  return true;
}

/// The robustness of a loop on a frequency grid from w_low to pi / h: true
/// when |1 + G_loop| >= 1 / ms_max at every point (Ms <= ms_max), every
/// crossing of the negative real axis has |G_loop| <= 1/2 or >= 2 (gain
/// margins), and at every gain crossover the phase of G_loop lies in [-150,
/// 0] deg (phase margin >= 30 deg as adrc check counts it, wrap(arg + 180):
/// |1 + G_loop|^2 >= 0.268 and Im G_loop <= 0; a leading G_loop is kept
/// below 0.95 in magnitude everywhere, so that a peak the grid or the hold's
/// approximation puts just below 1 does not pass), each crossing placed by
/// linear interpolation between points.
/// The points are 10 % apart, closer where |G_loop| > 0.3 so that the dead
/// time turns the loop by at most 0.2 rad per step; a grid of more than
/// `max_points` points is not robust (bounded work). `points` counts the
/// evaluations.
template <typename T>
bool loop_is_robust(const DiscreteAdrcLoop<T>& c, const ProcessResponse<T>& p, T w_low, T ms_max, int max_points,
                    int& points) {
  const T w_high = T(3.14159265358979) / c.h;
  const T s_min = T(1) / (ms_max * ms_max);
  const T delay = p.delay_s + c.h;
  Complex<T> prev{};
  bool first = true;
  for (T w = w_low;; ) {
    if (++points > max_points) return false;
    const UnitCirclePoint<T> zp = unit_circle_point(w, c.h);
    const Complex<T> lg = adrc_feedback_response(c, w, zp) * process_response(p, w, zp);
    const Complex<T> loop{-lg.re, -lg.im};
    const Complex<T> one_plus{T(1) + loop.re, loop.im};
    if (!(norm2(one_plus) >= s_min)) return false;  // a NaN fails too
    // A leading loop near |G_loop| = 1 is a crossover of a negative phase
    // margin by adrc check's count, or within the hold's approximation of one.
    if (loop.im > T(0) && norm2(loop) > T(0.9025)) return false;
    if (!first && !crossings_hold(prev, loop)) return false;
    prev = loop;
    first = false;
    if (w >= w_high) return true;
    T step = T(0.1);
    if (norm2(loop) > T(0.09) && w * delay * step > T(0.2)) step = T(0.2) / (w * delay);
    w = w * (T(1) + step);
    if (w > w_high) w = w_high;
  }
}

}  // namespace adrc::internal
