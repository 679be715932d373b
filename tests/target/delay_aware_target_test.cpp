// The delay-aware ADRC on the target (docs/controllers.md, "Delay-aware
// ADRC"), self-checking:
// - capacity 0 is the plain ADRC bit for bit (float, orders 1 and 2; limits,
//   rate limit, feed-forward, manual mode, set_applied_command, retune);
// - DelayAwareAdrc<float, N, 16> with d = 12 follows DelayAwareAdrc<double,
//   N, 16> (soft double where the core has no double FPU) in a closed loop
//   on a plant with 12 samples of dead time simulated in double on the MCU,
//   through a manual interval and an apply() to d = 10.
#include <cstdint>

#include "adrc/adrc.hpp"
#include "board.hpp"
#include "target_check.hpp"

namespace {

using adrc::target_test::check;
using adrc::target_test::float_bits;

/// xorshift32.
struct Random {
  std::uint32_t s = 0x9E3779B9u;
  std::uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  float uniform(float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(next() >> 8) * (1.0f / 16777216.0f);
  }
};

template <int N>
constexpr adrc::AdrcDesign design_of() {
  return {N, adrc::Seconds{N == 1 ? 0.3 : 1.0}, adrc::ObserverFactor{5.0}, adrc::InputGain{N == 1 ? 2.0 : 4.0}};
}
constexpr adrc::Seconds kH{1e-3};

template <int N>
void zero_capacity_is_plain() {
  adrc::Adrc<float, N> plain;
  adrc::DelayAwareAdrc<float, N, 0> aware;
  const adrc::OutputLimits<float> lim{-0.8f, 0.8f, adrc::PerSecond{40.0}};
  check(plain.configure(design_of<N>(), kH, lim) == adrc::Status::kOk, "plain configure");
  check(aware.configure(decltype(aware)::design(design_of<N>(), kH, lim)) == adrc::Status::kOk, "aware configure");
  Random rng;
  int differ = 0;
  for (int k = 0; k < 2000; ++k) {
    const float r = (k / 250) % 2 == 0 ? 0.5f : -0.3f;
    const float y = rng.uniform(-0.2f, 0.2f) + 0.001f * static_cast<float>(k % 300);
    const float ff = rng.uniform(-0.05f, 0.05f);
    if (k == 700) {
      plain.set_manual(0.1f);
      aware.set_manual(0.1f);
    }
    if (k == 760) {
      plain.set_automatic();
      aware.set_automatic();
    }
    if (k == 1400) {
      const adrc::AdrcDesign re{N, adrc::Seconds{N == 1 ? 0.25 : 0.8}, adrc::ObserverFactor{6.0},
                                adrc::InputGain{N == 1 ? 2.2 : 4.4}};
      (void)plain.retune(re, kH);
      (void)aware.retune(re, kH);
    }
    const float a = plain.step(r, y, ff);
    const float b = aware.step(r, y, ff);
    differ += float_bits(a) != float_bits(b) ? 1 : 0;
    if (k % 17 == 3) {
      plain.set_applied_command(0.9f * a);
      aware.set_applied_command(0.9f * a);
    }
  }
  check(differ == 0, N == 1 ? "order 1: capacity 0 is the plain ADRC bit for bit" : "order 2: capacity 0 is the plain ADRC bit for bit");
}

/// A plant K / (T s + 1)^N, T = 0.1 s, exact ZOH at 1 ms (order 2 as two
/// first-order lags), with a dead time of `dead` samples.
template <int N>
struct Plant {
  static constexpr int kDead = 12;
  double x1 = 0.0, x2 = 0.0;
  double line[kDead] = {};
  int head = 0;
  static constexpr double kA = 0.99004983374916805;  // exp(-h / T), h = 1 ms, T = 0.1 s
  double output() const { return N == 1 ? x1 : x2; }
  void advance(double u) {
    const double u_in = line[head];
    line[head] = u;
    head = head + 1 == kDead ? 0 : head + 1;
    const double gain = N == 1 ? 0.2 : 0.04;  // b0 = K / T^N = 2 or 4
    x1 = kA * x1 + (1.0 - kA) * gain * u_in;
    if (N == 2) x2 = kA * x2 + (1.0 - kA) * x1;
  }
};

template <int N>
void float_follows_double() {
  using F = adrc::DelayAwareAdrc<float, N, 16>;
  using D = adrc::DelayAwareAdrc<double, N, 16>;
  F f;
  D d;
  const auto set_f = F::design(design_of<N>(), kH, {-30.0f, 30.0f}, adrc::DelayCompensation{12});
  const auto set_d = D::design(design_of<N>(), kH, {-30.0, 30.0}, adrc::DelayCompensation{12});
  check(set_f.status == adrc::Status::kOk && set_d.status == adrc::Status::kOk, "delay-aware designs");
  check(f.configure(set_f) == adrc::Status::kOk && d.configure(set_d) == adrc::Status::kOk, "delay-aware configure");
  Plant<N> pf, pd;
  double worst = 0.0, scale = 1.0;
  for (int k = 0; k < 7000; ++k) {
    if (k == 1500) {
      f.set_manual(f.applied_command());
      d.set_manual(d.applied_command());
    }
    if (k == 1508) {
      f.set_automatic();
      d.set_automatic();
    }
    if (k == 3000) {
      const bool ok = f.apply(F::design(design_of<N>(), kH, {-30.0f, 30.0f}, adrc::DelayCompensation{10})) ==
                          adrc::Status::kOk &&
                      d.apply(D::design(design_of<N>(), kH, {-30.0, 30.0}, adrc::DelayCompensation{10})) ==
                          adrc::Status::kOk;
      check(ok, "apply to d = 10");
    }
    const double r = k < 2500 ? 1.0 : 0.4;
    const float uf = f.step(static_cast<float>(r), static_cast<float>(pf.output()));
    const double ud = d.step(r, pd.output());
    pf.advance(static_cast<double>(uf));
    pd.advance(ud);
    const double e = pf.output() - pd.output();
    worst = e > worst ? e : (-e > worst ? -e : worst);
    const double y = pd.output() < 0.0 ? -pd.output() : pd.output();
    scale = y > scale ? y : scale;
  }
  check(f.delay_samples() == 10, "d in force after apply");
  adrc::target_test::sh::write(N == 1 ? "order 1" : "order 2");
  adrc::target_test::sh::write(": delay-aware float vs double, max |y_f - y_d| / max(|r|, |y|) = ");
  adrc::target_test::write_double(worst / scale);
  adrc::target_test::sh::write("\n");
  check(worst / scale < 1e-4, "delay-aware float follows double");
  // The loop settled at the reference (the dead time compensated, no offset).
  const double final_error = pd.output() - 0.4;
  adrc::target_test::sh::write("final y - r = ");
  adrc::target_test::write_double(final_error);
  adrc::target_test::sh::write("\n");
  check(final_error < 1e-3 && final_error > -1e-3, "delay-aware loop settles at r");
}

}  // namespace

int main() {
  adrc::board::init();
  zero_capacity_is_plain<1>();
  zero_capacity_is_plain<2>();
  float_follows_double<1>();
  float_follows_double<2>();
  return adrc::target_test::finish("delay_aware_target_test");
}
