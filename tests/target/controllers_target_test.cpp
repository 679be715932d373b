// Every runtime controller (ADRC and PIDF, order 1 and 2, float and Q15)
// linked into firmware and stepped in closed loop with the paper's nominal
// plant, simulated on the MCU in float: each must settle at the reference.
#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "target_check.hpp"

namespace {

using adrc::AdrcDesign;

/// K/(T s + 1) or K/(T^2 s^2 + 2 D T s + 1) with K = T = D = 1, exact ZOH in float.
struct Plant {
  int order;
  float a00, a01, a10, a11, b0, b1;
  float x0 = 0.0F, x1 = 0.0F;
  Plant(int n, double h) : order(n) {
    if (n == 1) {
      const auto f = adrc::discretize_first_order(1.0, h);
      a00 = static_cast<float>(f.a); a01 = a10 = a11 = 0.0F;
      b0 = static_cast<float>(f.b); b1 = 0.0F;
    } else {
      const auto f = adrc::discretize_second_order(1.0, 1.0, h);
      a00 = static_cast<float>(f.ad[0][0]); a01 = static_cast<float>(f.ad[0][1]);
      a10 = static_cast<float>(f.ad[1][0]); a11 = static_cast<float>(f.ad[1][1]);
      b0 = static_cast<float>(f.bd[0]); b1 = static_cast<float>(f.bd[1]);
    }
  }
  void advance(float u) {
    const float n0 = a00 * x0 + a01 * x1 + b0 * u;
    x1 = a10 * x0 + a11 * x1 + b1 * u;
    x0 = n0;
  }
};

constexpr double kH = 0.001;

template <typename Step>
float settle(int order, int ticks, Step&& step) {
  Plant p(order, kH);
  for (int k = 0; k < ticks; ++k) p.advance(step(p.x0));
  return p.x0;
}

}  // namespace

int main() {
  using namespace adrc::target_test;
  const AdrcDesign d1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
      d2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const adrc::Q15Scaling scaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}};

  adrc::Adrc1f a1;
  check(a1.configure(d1, adrc::Seconds{kH}) == adrc::Status::kOk, "adrc1 float configures");
  check_rel(static_cast<double>(settle(1, 4000, [&](float y) { return a1.step(1.0F, y); })), 1.0, 1e-3, "adrc1 float settles");
  adrc::Adrc2f a2;
  check(a2.configure(d2, adrc::Seconds{kH}) == adrc::Status::kOk, "adrc2 float configures");
  check_rel(static_cast<double>(settle(2, 20000, [&](float y) { return a2.step(1.0F, y); })), 1.0, 1e-3, "adrc2 float settles");
  adrc::Pidf1f p1;
  check(p1.configure(d1, adrc::Seconds{kH}) == adrc::Status::kOk, "pidf1 float configures");
  check_rel(static_cast<double>(settle(1, 4000, [&](float y) { return p1.step(1.0F, y); })), 1.0, 1e-3, "pidf1 float settles");
  adrc::Pidf2f p2;
  check(p2.configure(d2, adrc::Seconds{kH}) == adrc::Status::kOk, "pidf2 float configures");
  check_rel(static_cast<double>(settle(2, 20000, [&](float y) { return p2.step(1.0F, y); })), 1.0, 1e-3, "pidf2 float settles");

  // Non-finite input on the target's own float arithmetic (soft-float on the
  // Cortex-M0+ tests the exponent bits): the last command comes back, the fault is raised.
  const float nan = __builtin_nanf("");
  const float inf = __builtin_inff();
  const float last = a1.applied_command();
  check(a1.step(1.0F, nan) == last && a1.fault(), "adrc1 float rejects NaN");
  a1.clear_fault();
  check(a2.step(inf, 0.5F) == a2.applied_command() && a2.fault(), "adrc2 float rejects infinity");
  check(p1.step(1.0F, -inf) == p1.applied_command() && p1.fault(), "pidf1 float rejects -infinity");
  check(p2.step(1.0F, 0.5F, nan) == p2.applied_command() && p2.fault(), "pidf2 float rejects a NaN feed-forward");
  const float u_next = a1.step(1.0F, 1.0F);
  check(u_next == u_next && u_next - u_next == 0.0F && !a1.fault(), "adrc1 float recovers with a finite command");

  const adrc::Q15 r = adrc::Q15::from_double(1.0 / scaling.y_full_scale);
  auto q15_step = [&](auto& ctrl) {
    return [&](float y) {
      return static_cast<float>(ctrl.step(r, adrc::Q15::from_double(static_cast<double>(y) / scaling.y_full_scale)).to_double() *
                                scaling.u_full_scale);
    };
  };
  adrc::Q15Adrc<1> qa1;
  check(qa1.configure(adrc::design_q15_adrc<1>(d1, adrc::Seconds{kH}, scaling)) == adrc::Status::kOk,
        "adrc1 q15 configures");
  check_rel(static_cast<double>(settle(1, 4000, q15_step(qa1))), 1.0, 1e-3, "adrc1 q15 settles");
  adrc::Q15Adrc<2> qa2;
  check(qa2.configure(adrc::design_q15_adrc<2>(d2, adrc::Seconds{kH}, scaling)) == adrc::Status::kOk,
        "adrc2 q15 configures");
  check_rel(static_cast<double>(settle(2, 20000, q15_step(qa2))), 1.0, 1e-3, "adrc2 q15 settles");
  adrc::Q15Pidf<1> qp1;
  check(qp1.configure(adrc::design_q15_pidf<1>(d1, adrc::Seconds{kH}, scaling)) == adrc::Status::kOk,
        "pidf1 q15 configures");
  check_rel(static_cast<double>(settle(1, 4000, q15_step(qp1))), 1.0, 1e-3, "pidf1 q15 settles");
  adrc::Q15Pidf<2> qp2;
  check(qp2.configure(adrc::design_q15_pidf<2>(d2, adrc::Seconds{kH}, scaling)) == adrc::Status::kOk,
        "pidf2 q15 configures");
  check_rel(static_cast<double>(settle(2, 20000, q15_step(qp2))), 1.0, 1e-3, "pidf2 q15 settles");
  return finish("controllers_target_test");
}
