// The numbers behind the caps on the sample period in adrc/tuning.hpp
// (kMaxWcH_Order1 = 1, kMaxWcH_Order2 = 0.75, kMaxWoH = 10), quoted in
// docs/theory.md, "How large may h be" (the caps of the margin bound; the
// margin bound itself comes from sample_period_margins.cpp).
//
// 1. The control law alone on the exact ZOH model (perfect state knowledge):
//    order 1 pole 1 - wc h; order 2 eigenvalues of Phi - Gam [KP, KD] of the
//    double integrator, as functions of x = wc h.
// 2. The complete loop: the discrete ADRC of adrc_sim (current observer, from
//    its definition) closed with the ZOH integrator chain y^(n) = b0 u; its
//    eigenvalues must be those of part 1 plus the observer poles at beta.
// 3. The observer: beta = exp(-wo h) and how far the gains are from the
//    deadbeat gains (beta = 0) at wo h = 10.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "adrc/tuning.hpp"
#include "adrc_sim/closed_loop.hpp"
#include "adrc_sim/controllers.hpp"
#include "adrc_sim/discretize.hpp"
#include "adrc_sim/plants.hpp"

namespace {

// Eigenvalues of Phi - Gam K for the double integrator with wc = 1, h = x.
Eigen::VectorXcd law_poles_order2(double x) {
  const double h = x;  // wc = 1
  Eigen::Matrix2d phi;
  phi << 1.0, h, 0.0, 1.0;
  Eigen::Vector2d gam(h * h / 2.0, h);
  Eigen::RowVector2d k(1.0, 2.0);  // KP = wc^2, KD = 2 wc
  const Eigen::Matrix2d m = phi - gam * k;
  return adrc_sim::eigenvalues(m);
}

double spectral_radius(const Eigen::VectorXcd& ev) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) r = std::max(r, std::abs(ev(i)));
  return r;
}

double min_real(const Eigen::VectorXcd& ev) {
  double r = ev(0).real();
  for (Eigen::Index i = 0; i < ev.size(); ++i) r = std::min(r, ev(i).real());
  return r;
}

double max_imag(const Eigen::VectorXcd& ev) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) r = std::max(r, std::abs(ev(i).imag()));
  return r;
}

// Bisection for the x in [lo, hi] where f changes sign (f(lo) < 0 < f(hi)).
template <class F>
double bisect(F f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void print_loop(const char* label, const adrc::AdrcDesign& d, double h) {
  const adrc_sim::StateSpace c = adrc_sim::adrc_discrete(d, h);
  const adrc_sim::StateSpace p = adrc_sim::zoh(adrc_sim::integrator_chain(d.order, d.b0), h);
  const adrc_sim::StateSpace cl = adrc_sim::close_loop(c, p);
  Eigen::VectorXcd ev = adrc_sim::eigenvalues(cl.a);
  std::vector<std::complex<double>> v(ev.data(), ev.data() + ev.size());
  std::sort(v.begin(), v.end(), [](auto a, auto b) { return a.real() < b.real(); });
  std::printf("  %s: wc h = %.3f, beta = %.6f, loop eigenvalues:", label,
              adrc::adrc_gains(d).wc_rad_s * h, adrc::discrete_observer(d, h).beta);
  for (const auto& z : v) std::printf(" %.6f%+.1ei", z.real(), z.imag());
  std::printf("\n");
}

}  // namespace

int main() {
  std::printf("1. Control law on the exact ZOH model, x = wc h\n");
  std::printf("   order 1: pole 1 - x = 0 at x = 1 (negative beyond)\n");
  std::printf("   order 2: eigenvalues of Phi - Gam [wc^2, 2 wc]\n");
  std::printf("       x     eig1        eig2        spectral radius   max |imag|\n");
  for (double x : {0.1, 0.25, 0.5, 2.0 - std::sqrt(2.0), 0.6, 0.7, 0.75, 0.8, 0.9, 1.0, 1.1}) {
    const Eigen::VectorXcd ev = law_poles_order2(x);
    std::printf("   %6.4f  %10.6f  %10.6f  %10.6f        %.1e\n", x, std::max(ev(0).real(), ev(1).real()),
                std::min(ev(0).real(), ev(1).real()), spectral_radius(ev), max_imag(ev));
  }
  const double x_zero = bisect([](double x) { return -min_real(law_poles_order2(x)); }, 0.3, 0.9);
  const double x_unit = bisect([](double x) { return spectral_radius(law_poles_order2(x)) - 1.0; }, 0.8, 1.2);
  std::printf("   smallest eigenvalue reaches 0 at x = %.12f (2 - sqrt 2 = %.12f)\n", x_zero, 2.0 - std::sqrt(2.0));
  std::printf("   spectral radius reaches 1 at x = %.12f\n", x_unit);

  std::printf("\n2. Discrete ADRC closed with the ZOH integrator chain (b0 = 1, g = 10)\n");
  print_loop("order 1", {1, adrc::Seconds{4.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 0.1);
  print_loop("order 1", {1, adrc::Seconds{4.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 1.0);
  print_loop("order 2", {2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 0.5);
  print_loop("order 2", {2, adrc::Seconds{6.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 0.75);
  print_loop("order 2", {2, adrc::Seconds{6.0}, adrc::ObserverFactor{3.0}, adrc::InputGain{1.0}}, 0.75);

  std::printf("\n3. Observer at wo h = 10\n");
  const double beta = std::exp(-10.0);
  std::printf("   beta = exp(-10) = %.4e\n", beta);
  std::printf("   error after n + 1 steps is of order beta; float epsilon = %.3e\n",
              static_cast<double>(std::numeric_limits<float>::epsilon()));
  const adrc::DiscreteObserver o1 =
      adrc::discrete_observer({1, adrc::Seconds{4.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}, 1.0);
  const adrc::DiscreteObserver o2 =
      adrc::discrete_observer({2, adrc::Seconds{6.0}, adrc::ObserverFactor{20.0}, adrc::InputGain{1.0}}, 0.5);
  const double h1 = o1.sample_period_s;
  const double h2 = o2.sample_period_s;
  std::printf("   order 1: relative distance of L from deadbeat [1, 1/h]: %.3e, %.3e\n",
              1.0 - o1.observer_gains[0], 1.0 - o1.observer_gains[1] * h1);
  std::printf("   order 2: relative distance of L from deadbeat [1, 3/(2h), 1/h^2]: %.3e, %.3e, %.3e\n",
              1.0 - o2.observer_gains[0], 1.0 - o2.observer_gains[1] * 2.0 * h2 / 3.0,
              1.0 - o2.observer_gains[2] * h2 * h2);
  // Where each entry becomes indistinguishable from its deadbeat value in float.
  std::printf("   wo h beyond which the float-rounded L equals the deadbeat L:\n");
  auto first_equal = [](auto gap) {
    double woh = 1.0;
    while (woh < 60.0 && static_cast<float>(1.0 - gap(std::exp(-woh))) != 1.0f) woh += 0.01;
    return woh;
  };
  std::printf("     order 1: L1 %.2f, L2 %.2f\n", first_equal([](double b) { return b * b; }),
              first_equal([](double b) { return 1.0 - (1.0 - b) * (1.0 - b); }));
  std::printf("     order 2: L1 %.2f, L2 %.2f, L3 %.2f\n", first_equal([](double b) { return b * b * b; }),
              first_equal([](double b) { return 1.0 - (1.0 - b) * (1.0 - b) * (1.0 + b); }),
              first_equal([](double b) { return 1.0 - (1.0 - b) * (1.0 - b) * (1.0 - b); }));
  return 0;
}
