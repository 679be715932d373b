// Limits that change every tick, as a bus voltage does in a current loop:
// the float controllers' set_limits() (magnitude and rate) and the Q15
// controllers' set_limits(Q15Limits) (raw Q15 values) called before every
// step, from compile-time sets. Built with NO_SOFT_DOUBLE: the image links
// no double-precision routine, so set_limits() does no double arithmetic at
// run time. Each command must lie within the limits of its tick, and move
// by no more than the rate allows.
#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_design.hpp"
#include "target_check.hpp"

namespace {

using adrc::AdrcDesign;

constexpr double kH = 1e-3;
constexpr AdrcDesign kDesign1{1, adrc::Seconds{0.2}, adrc::ObserverFactor{10.0}, adrc::InputGain{5.0}};
constexpr AdrcDesign kDesign2{2, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
constexpr auto kAdrcSet = adrc::Adrc1f::design(kDesign1, adrc::Seconds{kH});
constexpr auto kPidfSet = adrc::Pidf2f::design(kDesign2, adrc::Seconds{kH});
constexpr adrc::Q15Scaling kScaling{adrc::YFullScale{2.0}, adrc::UFullScale{10.0}};
constexpr auto kQ15AdrcSet = adrc::Q15Adrc<1>::design(kDesign1, adrc::Seconds{kH}, kScaling);
constexpr auto kQ15PidfSet = adrc::Q15Pidf<2>::design(kDesign2, adrc::Seconds{kH}, kScaling);
static_assert(kAdrcSet.status == adrc::Status::kOk && kPidfSet.status == adrc::Status::kOk);
static_assert(kQ15AdrcSet.status == adrc::Status::kOk && kQ15PidfSet.status == adrc::Status::kOk);

// A first-order plant y' = (u - y) / tau in float (explicit Euler).
struct Plant {
  float y = 0.0F;
  void advance(float u) { y += 0.01F * (u - y); }
};

/// The bus "voltage" of tick k: a ramp-and-ripple pattern between 0.3 and 1.0.
float bus_limit(int k) {
  const int phase = k % 400;
  const float ramp = phase < 200 ? static_cast<float>(phase) / 200.0F : static_cast<float>(400 - phase) / 200.0F;
  return 0.3F + 0.7F * ramp;
}

template <typename Ctrl>
bool float_loop(Ctrl& c, const char* name) {
  Plant p;
  bool ok = true;
  int limited = 0;
  float u_last = c.applied_command();
  for (int k = 0; k < 4000; ++k) {
    const float lim = bus_limit(k);
    const float rate = 200.0F + static_cast<float>(k % 7) * 50.0F;  // units/s: 0.2 .. 0.5 per tick
    adrc::OutputLimits<float> l{-lim, lim};
    l.rate_per_s = 0.0F;  // refused (kInvalidRateLimit), and nothing changes
    ok = adrc::target_test::check(c.set_limits(l) == adrc::Status::kInvalidRateLimit, name) && ok;
    l.rate_per_s = rate;  // in float: no double on the way either
    ok = adrc::target_test::check(c.set_limits(l) == adrc::Status::kOk, name) && ok;
    const float u = c.step((k / 500) % 2 == 0 ? 1.5F : -1.5F, p.y);
    const float step_max = rate * static_cast<float>(kH) * 1.0001F;
    if (!(u <= lim && u >= -lim && u - u_last <= step_max && u_last - u <= step_max)) {
      ok = adrc::target_test::check(false, name);
      break;
    }
    limited += c.limited() ? 1 : 0;
    u_last = u;
    p.advance(u);
  }
  ok = adrc::target_test::check(limited > 100, name) && ok;  // the limits did act
  return ok;
}

template <typename Ctrl>
bool q15_loop(Ctrl& c, const char* name) {
  Plant p;
  bool ok = true;
  int limited = 0;
  std::int32_t u_last = c.applied_command().raw();
  for (int k = 0; k < 4000; ++k) {
    // The limit in raw Q15 of U, as an ADC reading scaled would give it.
    const auto lim = static_cast<std::int16_t>(bus_limit(k) * 3276.0F);  // 0.03 .. 0.1 U
    adrc::Q15Limits l;
    l.u_min = static_cast<std::int16_t>(-lim);
    l.u_max = lim;
    l.max_step = static_cast<std::uint16_t>(200 + (k % 5) * 40);
    ok = adrc::target_test::check(c.set_limits(l) == adrc::Status::kOk, name) && ok;
    adrc::Q15Limits crossed = l;
    crossed.u_min = crossed.u_max;
    ok = adrc::target_test::check(c.set_limits(crossed) == adrc::Status::kInvalidLimits, name) && ok;
    const auto r = adrc::Q15::from_raw((k / 500) % 2 == 0 ? 12000 : -12000);
    const auto y = adrc::Q15::from_raw(static_cast<std::int16_t>(p.y * 3276.8F));
    const std::int32_t u = c.step(r, y).raw();
    const std::int32_t du = u - u_last;
    if (!(u <= l.u_max && u >= l.u_min && du <= l.max_step && -du <= l.max_step)) {
      ok = adrc::target_test::check(false, name);
      break;
    }
    limited += c.limited() ? 1 : 0;
    u_last = u;
    p.advance(static_cast<float>(u) / 3276.8F);
  }
  ok = adrc::target_test::check(limited > 100, name) && ok;
  return ok;
}

}  // namespace

int main() {
  adrc::Adrc1f adrc_f;
  adrc::Pidf2f pidf_f;
  adrc::Q15Adrc<1> adrc_q;
  adrc::Q15Pidf<2> pidf_q;
  adrc::target_test::check(adrc_f.configure(kAdrcSet) == adrc::Status::kOk, "configure Adrc1f");
  adrc::target_test::check(pidf_f.configure(kPidfSet) == adrc::Status::kOk, "configure Pidf2f");
  adrc::target_test::check(adrc_q.configure(kQ15AdrcSet) == adrc::Status::kOk, "configure Q15Adrc<1>");
  adrc::target_test::check(pidf_q.configure(kQ15PidfSet) == adrc::Status::kOk, "configure Q15Pidf<2>");
  float_loop(adrc_f, "Adrc1f: set_limits every tick");
  float_loop(pidf_f, "Pidf2f: set_limits every tick");
  q15_loop(adrc_q, "Q15Adrc<1>: set_limits(Q15Limits) every tick");
  q15_loop(pidf_q, "Q15Pidf<2>: set_limits(Q15Limits) every tick");
  return adrc::target_test::finish("limits_per_tick_target_test");
}
