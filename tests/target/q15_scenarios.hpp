// Fixed input sequences for the Q15 controllers, shared by the host test
// (tests/core/q15_bit_exact_test.cpp) and the firmware test
// (tests/target/q15_bit_exact_target_test.cpp): the same integer inputs must
// give the same output bits on x86-64, Cortex-M4F and Cortex-M0+. Designs are
// constexpr, so the coefficients are the compiler's, identical everywhere.
#pragma once

#include <array>
#include <cstdint>

#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"

namespace adrc::q15_scenarios {

inline constexpr double kH = 0.001;
inline constexpr Q15Scaling kScaling{adrc::YFullScale{2.0}, adrc::UFullScale{8.0}};
inline constexpr OutputLimits<double> kLimits{-3.0, 3.0, adrc::PerSecond{2000.0}};  // |u| <= 3, 2 units per tick
inline constexpr AdrcDesign kOrder1{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
inline constexpr AdrcDesign kOrder2{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
inline constexpr auto kAdrc1 = design_q15_adrc<1>(kOrder1, adrc::Seconds{kH}, kScaling, kLimits);
inline constexpr auto kAdrc2 = design_q15_adrc<2>(kOrder2, adrc::Seconds{kH}, kScaling, kLimits);
inline constexpr auto kPidf1 = design_q15_pidf<1>(kOrder1, adrc::Seconds{kH}, kScaling, kLimits);
inline constexpr auto kPidf2 = design_q15_pidf<2>(kOrder2, adrc::Seconds{kH}, kScaling, kLimits);
inline constexpr auto kExact1 = design_q15_pidf_exact<1>(kOrder1, adrc::Seconds{kH}, kScaling, kLimits);
inline constexpr auto kExact2 = design_q15_pidf_exact<2>(kOrder2, adrc::Seconds{kH}, kScaling, kLimits);
/// The order-2 ADRC at h = 0.1 ms (wo h = 1.2e-3): x1 and x2 summed exactly (kExtended).
inline constexpr auto kAdrc2Fast =
    design_q15_adrc<2>(kOrder2, adrc::Seconds{1e-4}, kScaling, {-3.0, 3.0, adrc::PerSecond{20000.0}});
static_assert(kAdrc2Fast.status == Status::kOk && kAdrc2Fast.coefficients.precision == adrc::Q15Precision::kExtended);
static_assert(kAdrc2.coefficients.precision == adrc::Q15Precision::kStandard);
static_assert(kExact1.status == Status::kOk && kExact2.status == Status::kOk);
static_assert(kAdrc1.status == Status::kOk && kAdrc2.status == Status::kOk);
static_assert(kPidf1.status == Status::kOk && kPidf2.status == Status::kOk);

inline constexpr int kTicks = 3000;

/// FNV-1a over 16-bit words.
struct Hash {
  std::uint32_t value = 2166136261U;
  void add(std::int32_t v) {
    for (int i = 0; i < 4; ++i) {
      value ^= (static_cast<std::uint32_t>(v) >> (8 * i)) & 0xFFU;
      value *= 16777619U;
    }
  }
};

/// Steps the controller over a scenario mixing set-point steps, ramps, noise, a feed-forward,
/// sensor codes stuck at the rails, a manual interval and an external clamp;
/// hashes every output and the final state.
template <typename Ctrl>
std::uint32_t run(Ctrl& c, std::uint32_t seed) {
  Hash hash;
  std::uint32_t lcg = seed;
  std::int32_t y = 0;
  for (int k = 0; k < kTicks; ++k) {
    lcg = lcg * 1664525U + 1013904223U;
    const auto noise = static_cast<std::int32_t>((lcg >> 16) & 0x3FFU) - 512;
    const std::int32_t r = (k / 500) % 2 == 0 ? 12000 : -8000;
    y += ((r - y) >> 6) + noise;  // a crude plant: tracks r with noise
    if (y > 32767) y = 32767;
    if (y < -32768) y = -32768;
    std::int32_t y_in = y;
    if (k >= 1200 && k < 1300) y_in = 32767;  // stuck at the upper rail
    if (k >= 1300 && k < 1350) y_in = -32768;  // stuck at the lower rail
    if (k == 2000) c.set_manual(Q15::from_raw(5000));
    if (k == 2200) c.set_automatic();
    // Feed-forward from tick 800 to 1800 (a step, then a ramp down).
    const std::int32_t u_ff = k < 800 || k >= 1800 ? 0 : (k < 1300 ? 1500 : 1500 - 4 * (k - 1300));
    const Q15 u = c.step(Q15::from_raw(static_cast<std::int16_t>(r)), Q15::from_raw(static_cast<std::int16_t>(y_in)),
                         Q15::from_raw(static_cast<std::int16_t>(u_ff)));
    if (k >= 2500 && k < 2600 && u.raw() > 4000) c.set_applied_command(Q15::from_raw(4000));  // external clamp
    hash.add(u.raw());
  }
  return hash.value;
}

/// Hashes of the controllers: ADRC 1, ADRC 2, PIDF 1, PIDF 2, exact PID 1, 2,
/// and ADRC 2 at the extended precision.
inline std::array<std::uint32_t, 7> run_all() {
  std::array<std::uint32_t, 7> out{};
  Q15Adrc<1> a1;
  Q15Adrc<2> a2;
  Q15Pidf<1> p1;
  Q15Pidf<2> p2;
  Q15PidfExact<1> e1;
  Q15PidfExact<2> e2;
  Q15Adrc<2, Q15Precision::kExtended> a2f;
  if (a2f.configure(kAdrc2Fast) != Status::kOk) return out;
  if (a1.configure(kAdrc1) != Status::kOk || a2.configure(kAdrc2) != Status::kOk ||
      p1.configure(kPidf1) != Status::kOk || p2.configure(kPidf2) != Status::kOk ||
      e1.configure(kExact1) != Status::kOk || e2.configure(kExact2) != Status::kOk) {
    return out;
  }
  out[0] = run(a1, 1U);
  out[1] = run(a2, 2U);
  out[2] = run(p1, 3U);
  out[3] = run(p2, 4U);
  out[4] = run(e1, 5U);
  out[5] = run(e2, 6U);
  out[6] = run(a2f, 7U);
  return out;
}

/// The same scenarios with the compile-time controllers (Q15Fixed: the set a
/// template argument, every gain an immediate): the same hashes.
inline std::array<std::uint32_t, 7> run_all_fixed() {
  std::array<std::uint32_t, 7> out{};
  Q15Fixed<kAdrc1> a1;
  Q15Fixed<kAdrc2> a2;
  Q15Fixed<kPidf1> p1;
  Q15Fixed<kPidf2> p2;
  Q15Fixed<kExact1> e1;
  Q15Fixed<kExact2> e2;
  Q15Fixed<kAdrc2Fast> a2f;
  out[0] = run(a1, 1U);
  out[1] = run(a2, 2U);
  out[2] = run(p1, 3U);
  out[3] = run(p2, 4U);
  out[4] = run(e1, 5U);
  out[5] = run(e2, 6U);
  out[6] = run(a2f, 7U);
  return out;
}

}  // namespace adrc::q15_scenarios
