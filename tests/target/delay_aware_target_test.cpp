// The delay-aware ADRC on the target (docs/controllers.md, "Delay-aware
// ADRC"), self-checking:
// - capacity 0 is the plain ADRC bit for bit (float, orders 1 and 2; limits,
//   rate limit, feed-forward, manual mode, set_applied_command, retune);
// - DelayAwareAdrc<float, N, 16> with d = 12 follows DelayAwareAdrc<double,
//   N, 16> (soft double where the core has no double FPU) in a closed loop
//   on a plant with 12 samples of dead time simulated in double on the MCU,
//   through a manual interval and an apply() to d = 10;
// - Q15DelayAwareAdrc<N, 16> with d = 12 on the same loop: the compile-time
//   controller of the same set (Q15Fixed, a ring of exactly 12) gives the
//   same bits, and the command stays within 3 LSB of U of the double
//   delay-aware ADRC fed the same quantised measurement;
// - prints DELAY_AWARE_STEP: the instructions of a plain tick of the Q15
//   and float ADRC of order 1 and of their delay-aware forms (d = 12), the
//   mean over 256 ticks at rest (-icount shift=0; a measurement, no check).
#include <cstdint>

#include "adrc/adrc.hpp"
#include "adrc/q15_controllers.hpp"
#include "board.hpp"
#include "adrc/board/free_counter.hpp"  // after board.hpp, whose clock it uses
#include "target_check.hpp"

namespace {

using adrc::target_test::check;
using adrc::target_test::float_bits;

/// The random samples: xorshift32 from its own seed.
struct Random : adrc::target_test::Xorshift32 {
  Random() { s = 0x9E3779B9u; }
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


constexpr adrc::Q15Scaling kQ15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{40.0}};
template <int N>
constexpr auto kQ15Set = adrc::Q15DelayAwareAdrc<N, 16>::design(design_of<N>(), kH, kQ15Scaling, {-30.0, 30.0},
                                                                 adrc::DelayCompensation{12});

template <int N>
void q15_follows_double() {
  static_assert(kQ15Set<N>.status == adrc::Status::kOk, "Q15 delay-aware set");
  adrc::Q15DelayAwareAdrc<N, 16> q;
  adrc::Q15Fixed<kQ15Set<N>> fixed;
  using D = adrc::DelayAwareAdrc<double, N, 16>;
  D d;
  // The double controller with the Q15 set's limits (on the Q15 grid).
  const double u_lo = kQ15Set<N>.coefficients.limits.u_min * 40.0 / 32768.0;
  const double u_hi = kQ15Set<N>.coefficients.limits.u_max * 40.0 / 32768.0;
  check(q.configure(kQ15Set<N>) == adrc::Status::kOk, "Q15 delay-aware configure");
  check(d.configure(D::design(design_of<N>(), kH, {u_lo, u_hi}, adrc::DelayCompensation{12})) == adrc::Status::kOk,
        "double delay-aware configure");
  Plant<N> plant;
  int differ = 0;
  double worst_lsb = 0.0;
  for (int k = 0; k < 7000; ++k) {
    if (k == 1500) {
      q.set_manual(q.applied_command());
      fixed.set_manual(fixed.applied_command());
      d.set_manual(q.applied_command().to_double() * 40.0);
    }
    if (k == 1508) {
      q.set_automatic();
      fixed.set_automatic();
      d.set_automatic();
    }
    const adrc::Q15 r = adrc::Q15::from_double(k < 2500 ? 0.5 : 0.2);
    const adrc::Q15 y = adrc::Q15::from_double(plant.output() / 2.0);
    const adrc::Q15 u = q.step(r, y);
    differ += fixed.step(r, y).raw() != u.raw() ? 1 : 0;
    const double ud = d.step(r.to_double() * 2.0, y.to_double() * 2.0);
    const double gap = (ud - u.to_double() * 40.0) / 40.0 * 32768.0;
    worst_lsb = gap > worst_lsb ? gap : (-gap > worst_lsb ? -gap : worst_lsb);
    plant.advance(u.to_double() * 40.0);
  }
  check(differ == 0, "Q15Fixed of the delay-aware set gives the run-time controller's bits");
  check(!q.saturated(), "no Q15 state left its format");
  adrc::target_test::sh::write(N == 1 ? "order 1" : "order 2");
  adrc::target_test::sh::write(": Q15 delay-aware vs double, max |u_q15 - u_d| (LSB of U) = ");
  adrc::target_test::write_double(worst_lsb);
  adrc::target_test::sh::write("\n");
  check(worst_lsb <= 3.0, "Q15 delay-aware follows double");
  const double final_error = plant.output() - 0.4;
  check(final_error < 2e-3 && final_error > -2e-3, "Q15 delay-aware loop settles at r");
}

/// The mean instructions of ctrl.step(r, y) over 256 ticks (the counter's
/// own reads subtracted; the loop's own few instructions are not).
inline std::int32_t number_of(adrc::Q15 v) { return v.raw(); }
inline float number_of(float v) { return v; }

template <typename Ctrl, typename V>
std::uint64_t step_instructions(Ctrl& ctrl, V r, V y) {
  constexpr int kTicks = 256;
  volatile decltype(number_of(V{})) sink{};
  const std::uint32_t e0 = adrc::board::free_counter::read();
  const std::uint32_t e1 = adrc::board::free_counter::read();
  const std::uint32_t empty = adrc::board::free_counter::elapsed(e0, e1);
  std::uint64_t total = 0;
  for (int k = 0; k < kTicks; ++k) {
    const std::uint32_t a = adrc::board::free_counter::read();
    sink = number_of(ctrl.step(r, y));
    const std::uint32_t b = adrc::board::free_counter::read();
    total += adrc::board::free_counter::elapsed(a, b) - empty;
  }
  (void)sink;
  constexpr auto kMilli = static_cast<std::uint64_t>(adrc::board::free_counter::kInstructionsPerCount * 1000.0 + 0.5);
  return total * kMilli / 1000U / kTicks;
}

void report_step_costs() {
  adrc::Q15Adrc<1> q_plain;
  adrc::Q15DelayAwareAdrc<1, 16> q_aware;
  adrc::Adrc<float, 1> f_plain;
  adrc::DelayAwareAdrc<float, 1, 16> f_aware;
  check(q_plain.configure(adrc::Q15Adrc<1>::design(design_of<1>(), kH, kQ15Scaling, {-30.0, 30.0})) == adrc::Status::kOk &&
            q_aware.configure(kQ15Set<1>) == adrc::Status::kOk &&
            f_plain.configure(design_of<1>(), kH, {-30.0f, 30.0f}) == adrc::Status::kOk &&
            f_aware.configure(decltype(f_aware)::design(design_of<1>(), kH, {-30.0f, 30.0f}, adrc::DelayCompensation{12})) ==
                adrc::Status::kOk,
        "step-cost controllers configure");
  // At rest (r = y = 0): every tick the plain one, inside the limits.
  const adrc::Q15 rq = adrc::Q15::from_raw(0), yq = adrc::Q15::from_raw(0);
  (void)step_instructions(q_plain, rq, yq);  // a first pass, not reported (its counts vary with what ran before)
  adrc::target_test::sh::write("DELAY_AWARE_STEP order=1 q15_plain=");
  adrc::target_test::sh::write_uint(step_instructions(q_plain, rq, yq));
  adrc::target_test::sh::write(" q15_delay_aware=");
  adrc::target_test::sh::write_uint(step_instructions(q_aware, rq, yq));
  adrc::target_test::sh::write(" float_plain=");
  adrc::target_test::sh::write_uint(step_instructions(f_plain, 0.0f, 0.0f));
  adrc::target_test::sh::write(" float_delay_aware=");
  adrc::target_test::sh::write_uint(step_instructions(f_aware, 0.0f, 0.0f));
  adrc::target_test::sh::write(" (instructions per tick, d = 12)\n");
}

}  // namespace

int main() {
  adrc::board::init();
  adrc::board::free_counter::start();
  zero_capacity_is_plain<1>();
  zero_capacity_is_plain<2>();
  float_follows_double<1>();
  float_follows_double<2>();
  q15_follows_double<1>();
  q15_follows_double<2>();
  report_step_costs();
  return adrc::target_test::finish("delay_aware_target_test");
}
