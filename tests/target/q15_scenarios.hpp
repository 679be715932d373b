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
/// An order-2 PIDF whose derivative kick the standard command word cannot
/// hold (Tset 0.5 s, g 10, U = 4: kd yf' of a full-scale step near 2^15 U):
/// the extended precision.
inline constexpr auto kPidf2Wide =
    design_q15_pidf<2>(AdrcDesign{2, adrc::Seconds{0.5}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                       adrc::Seconds{kH}, Q15Scaling{adrc::YFullScale{2.0}, adrc::UFullScale{4.0}}, kLimits);
static_assert(kPidf2Wide.status == Status::kOk && kPidf2Wide.coefficients.precision == adrc::Q15Precision::kExtended);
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

/// The scenarios: each controller on its own design (the standard precision,
/// and the extended one where the design needs it), then the extended
/// controllers on the standard designs (they take every set: the 64-bit
/// arithmetic on the same inputs).
inline constexpr int kScenarios = 11;
inline constexpr const char* kNames[kScenarios] = {
    "adrc1",          "adrc2",          "pidf1",          "pidf2",          "pidf-exact1",
    "pidf-exact2",    "adrc2 extended (h = 0.1 ms)",      "pidf2 extended (its gains)",
    "adrc1 extended", "pidf1 extended", "pidf-exact2 extended"};
using Hashes = std::array<std::uint32_t, kScenarios>;

/// Runs the controller on the set; 0 where configure() refuses it.
template <typename Ctrl, typename Set>
std::uint32_t run_set(const Set& set, std::uint32_t seed) {
  Ctrl c;
  return c.configure(set) == Status::kOk ? run(c, seed) : 0U;
}

inline Hashes run_all() {
  constexpr Q15Precision kX = Q15Precision::kExtended;
  return {run_set<Q15Adrc<1>>(kAdrc1, 1U),          run_set<Q15Adrc<2>>(kAdrc2, 2U),
          run_set<Q15Pidf<1>>(kPidf1, 3U),          run_set<Q15Pidf<2>>(kPidf2, 4U),
          run_set<Q15PidfExact<1>>(kExact1, 5U),    run_set<Q15PidfExact<2>>(kExact2, 6U),
          run_set<Q15Adrc<2, kX>>(kAdrc2Fast, 7U),  run_set<Q15Pidf<2, kX>>(kPidf2Wide, 8U),
          run_set<Q15Adrc<1, kX>>(kAdrc1, 9U),      run_set<Q15Pidf<1, kX>>(kPidf1, 10U),
          run_set<Q15PidfExact<2, kX>>(kExact2, 11U)};
}

/// The same scenarios with the compile-time controllers (Q15Fixed: the set a
/// template argument, every gain an immediate, the precision the set's):
/// the same hashes for the sets' own precision (the first eight).
template <const auto& Set>
std::uint32_t run_fixed(std::uint32_t seed) {
  Q15Fixed<Set> c;
  return run(c, seed);
}
inline std::array<std::uint32_t, 8> run_all_fixed() {
  return {run_fixed<kAdrc1>(1U),  run_fixed<kAdrc2>(2U),  run_fixed<kPidf1>(3U),      run_fixed<kPidf2>(4U),
          run_fixed<kExact1>(5U), run_fixed<kExact2>(6U), run_fixed<kAdrc2Fast>(7U), run_fixed<kPidf2Wide>(8U)};
}

}  // namespace adrc::q15_scenarios
