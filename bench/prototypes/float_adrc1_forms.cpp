// bench/prototypes: the float ADRC forms measured for docs/controllers.md
// ("Keeping the digits"). Build and run on the host:
//   g++ -O2 -std=c++17 bench/prototypes/float_adrc1_forms.cpp -o /tmp/f1 && /tmp/f1
// Float ADRC order 1 (Tset 1, g 10, b0 1, plant 1/(s+1)) against double at high rates: plain,
// Kahan on f, Kahan on both states, deviation form z = x1 - y with Kahan on f, deviation form alone.
// Prints max |y_float - y_double| over 2 s (and at the end) per sample period.
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <initializer_list>
struct Plant { double a, b, x = 0; double y() const { return x; } void adv(double u) { x = a * x + b * u; } };
template <typename T, int Mode>  // 0 plain, 1 kahan f, 2 kahan both, 3 deviation z + kahan f
struct A1 {
  T h, g, l0, l1, kr, kf, b0;
  T x0 = 0, f = 0, cf = 0, c0 = 0, u = 0, z = 0, yp = 0;
  void init(double wc, double wo, double b0d, double hd) {
    const double beta = std::exp(-wo * hd);
    h = T(hd); g = T(b0d * hd); l0 = T(1 - beta * beta); l1 = T((1 - beta) * (1 - beta) / hd); kr = T(wc / b0d); kf = T(1 / b0d); b0 = T(b0d);
  }
  static void kadd(T& s, T& c, T d) { T y = d - c; T t = s + y; c = (t - s) - y; s = t; }
  T step(T r, T y) {
    if (Mode == 3 || Mode == 4) {
      const T q = z + (yp - y) + h * f + g * u;  // p0 - y
      const T e = -q;
      z = q + l0 * e;  // x0 - y
      yp = y;
      if (Mode == 3) kadd(f, cf, l1 * e); else f = f + l1 * e;
      u = kr * ((r - y) - z) - kf * f;
      return u;
    }
    const T p0 = x0 + h * f + g * u;
    const T e = y - p0;
    if (Mode == 2) { x0 = p0; kadd(x0, c0, l0 * e); } else x0 = p0 + l0 * e;
    if (Mode >= 1) kadd(f, cf, l1 * e); else f = f + l1 * e;
    u = kr * (r - x0) - kf * f;
    return u;
  }
};
int main() {
  const double tset = 1, gg = 10, b0 = 1, wc = 4 / tset, wo = gg * wc;
  for (double h : {1e-3, 1e-4, 2e-5, 1e-5, 2.5e-6}) {
    const long n = long(2.0 / h);
    double worst[5] = {0, 0, 0, 0, 0}, endd[5] = {0, 0, 0, 0, 0};
    A1<double, 0> ref; ref.init(wc, wo, b0, h);
    A1<float, 0> m0; m0.init(wc, wo, b0, h);
    A1<float, 1> m1; m1.init(wc, wo, b0, h);
    A1<float, 2> m2; m2.init(wc, wo, b0, h);
    A1<float, 3> m3; m3.init(wc, wo, b0, h);
    A1<float, 4> m4; m4.init(wc, wo, b0, h);
    Plant pr{std::exp(-h), 1 - std::exp(-h)}, p0 = pr, p1 = pr, p2 = pr, p3 = pr, p4 = pr;
    for (long k = 0; k < n; ++k) {
      pr.adv(ref.step(1.0, pr.y()));
      p0.adv(m0.step(1.0f, float(p0.y())));
      p1.adv(m1.step(1.0f, float(p1.y())));
      p2.adv(m2.step(1.0f, float(p2.y())));
      p3.adv(m3.step(1.0f, float(p3.y())));
      p4.adv(m4.step(1.0f, float(p4.y())));
      const double d[5] = {std::fabs(p0.y() - pr.y()), std::fabs(p1.y() - pr.y()), std::fabs(p2.y() - pr.y()), std::fabs(p3.y() - pr.y()), std::fabs(p4.y() - pr.y())};
      for (int i = 0; i < 5; ++i) { worst[i] = std::fmax(worst[i], d[i]); endd[i] = d[i]; }
    }
    std::printf("h %-8g wo h %-8g plain %.2e (end %.2e) kahan-f %.2e (%.2e) kahan-both %.2e (%.2e) dev+kahan-f %.2e (%.2e) dev-only %.2e (%.2e)\n", h, wo * h, worst[0], endd[0], worst[1], endd[1], worst[2], endd[2], worst[3], endd[3], worst[4], endd[4]);
  }
}
