// adrc/tuning.hpp: bandwidth tuning of linear ADRC (order 1 and 2), the
// equivalent PIDF gains, and the discrete current observer of Herbst.
//
// All functions are constexpr and allocation-free, usable at compile time
// (static_assert a configuration) and at run time. They compute in double.
// Design functions assume a design that validate() accepted; call it first.
// Formulas and their derivation: docs/theory.md.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

#include <array>
#include <cstddef>
#include <cstdint>

#include "adrc/internal/command_history.hpp"
#include "adrc/internal/constexpr_math.hpp"
#include "adrc/status.hpp"
#include "adrc/units.hpp"

namespace adrc {

/// What the user chooses: the three numbers of bandwidth tuning and the order.
/// Built from named quantities, so that two of them cannot be swapped:
///   AdrcDesign{1, 1.0_s, ObserverFactor{10}, InputGain{1}}
/// (brace-initialisation from bare doubles does not compile). The fields
/// stay plain doubles, in SI units, for the code that reads them.
struct AdrcDesign {
  /// The defaults: order 1, settling time 1 s, g = 10, b0 = 1.
  constexpr AdrcDesign() = default;
  /// Order n (1 or 2), the desired 2 % settling time, the observer factor g
  /// and the input gain b0 (ranges below; validate() checks them).
  constexpr AdrcDesign(int n, Seconds settling_time, ObserverFactor g, InputGain input_gain)
      : order(n), settling_time_s(settling_time.value()), observer_factor(g.value()), b0(input_gain.value()) {}

  int order = 1;                 ///< 1 or 2: order of the integrator-chain model
  double settling_time_s = 1.0;  ///< desired 2 % settling time of the closed loop, s, > 0
  double observer_factor = 10.0; ///< g: observer poles g times faster than the loop, > 0
  double b0 = 1.0;               ///< input gain of the model y^(n) = f + b0 u, non-zero
};

/// Continuous-time ADRC gains from bandwidth tuning.
struct AdrcGains {
  double k_p = 0.0;         ///< KP (order 1: 1/s; order 2: 1/s^2)
  double k_d = 0.0;         ///< KD (order 2 only, 1/s; 0 for order 1)
  double wc_rad_s = 0.0;    ///< closed-loop bandwidth
  double wo_rad_s = 0.0;    ///< observer bandwidth, g * wc
  std::array<double, 3> observer_gains{};  ///< continuous L; entry 2 is 0 for order 1
};

/// Gains of the equivalent PI (order 1) or PID (order 2) with set-point
/// weight b and a low-pass on the measurement:
/// u = kp (b r - yf) + ki int(r - yf) dt - kd d(yf)/dt.
/// Set the members by name (`g.kp = 2.0; g.tf_s = 0.01;`): the explicit
/// default constructor makes PidfGains no aggregate, so positional braces
/// (`PidfGains{2.0, 0.5, ...}`, six doubles easy to swap) do not compile.
struct PidfGains {
  explicit constexpr PidfGains() = default;
  double kp = 0.0;    ///< proportional gain, units of u per unit of y
  double ki = 0.0;    ///< integral gain, per second
  double kd = 0.0;    ///< derivative gain, seconds (0 for order 1)
  double tf_s = 0.0;  ///< filter time constant
  double d = 0.0;     ///< filter damping (order 2; 0 means "first-order filter")
  double b = 1.0;     ///< set-point weight on the proportional term (may exceed 1)
};

/// Order 1: the exact reference path Cr(s) = (kpr + ki/s + kdr s) / (Tf s + 1).
struct ReferencePathGains {
  double kpr = 0.0;
  double kdr = 0.0;  ///< seconds
};

/// Herbst's discrete current observer: all error poles at beta = exp(-wo h).
struct DiscreteObserver {
  double sample_period_s = 0.0;
  double beta = 0.0;
  std::array<double, 3> observer_gains{};  ///< discrete L; entry 2 is 0 for order 1
};

/// Which controller a sample-period bound is for. Adrc and PidfExact run
/// the same discrete loop (exact equivalence, docs/theory.md section 9) and
/// share one bound; Pidf, the paper's PIDF discretised on its own, has its own.
enum class Family : std::uint8_t { kAdrc, kPidf, kPidfExact };

/// The computation delay between sampling y(k) and applying u(k).
enum class Latency : std::uint8_t {
  kNone,       ///< u(k) applied at t = k h (computed right after the sample, small against h)
  kOneSample,  ///< u(k) applied at t = (k + 1) h (computed during the tick, written at the next one)
};

/// The observer bound: wo h <= 10 (beyond, the observer is deadbeat and g loses its meaning).
inline constexpr double kMaxWoH = 10.0;
/// The caps of the state feedback on the exact ZOH integrator chain, kept
/// from the pole placement (docs/theory.md, section 5): order 1's pole
/// 1 - wc h stays >= 0, order 2's negative pole stays above -0.371 (it
/// reaches -1 at wc h = 1, at the plant's ZOH zero z = -1, where no margin
/// of the loop gain sees it). The margin bound max_wc_h() never exceeds them.
inline constexpr double kMaxWcH_Order1 = 1.0;
inline constexpr double kMaxWcH_Order2 = 0.75;

/// The dead-time compensation of a delay-aware ADRC (DelayAwareAdrc,
/// Q15DelayAwareAdrc): the observer is driven by the command of `samples`
/// ticks ago, the whole samples of the plant's dead time
/// (delay_samples_for()). 0: the plain ADRC.
struct DelayCompensation {
  int samples = 0;
};

/// d = the whole samples of a dead time L at sample period h (floor of L / h,
/// with a margin of 1e-9 for a dead time given as a multiple of h), plus the
/// firmware's latency in samples. A negative or non-finite L gives -1 (refused
/// by design()).
[[nodiscard]] constexpr int delay_samples_for(Seconds dead_time, Seconds sample_period, int latency_samples = 0) {
  const double ratio = dead_time.value() / sample_period.value() + 1e-9;
  if (!(ratio >= 0.0) || !(ratio < double(internal::kMaxDelayCapacity) + 1.0)) return -1;
  return static_cast<int>(ratio) + latency_samples;
}

namespace internal {

/// The margin bound on wc h (docs/theory.md, section 5): the largest wc h at
/// which the loop on the model plant y^(n) = b0 u keeps a gain margin >= 2
/// (and a lower gain margin <= 1/2) and a phase margin >= 30 deg for every
/// smaller h, at the observer factors kBoundG. Measured by
/// sim/experiments/sample_period_margins, multiplied by 0.97 (the
/// interpolation between nodes is within 1 % of the truth) and rounded down.
/// [family: 0 Adrc/PidfExact, 1 Pidf][order - 1][latency][node].
inline constexpr int kBoundNodes = 33;
// NOLINTNEXTLINE(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays): a constexpr table indexed by int in max_wc_h()
inline constexpr double kBoundG[kBoundNodes] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.75, 2, 2.5, 3, 4, 5, 7, 10, 15, 20, 30, 50, 70, 100, 150, 200, 300, 500};
// NOLINTNEXTLINE(cppcoreguidelines-avoid-c-arrays,hicpp-avoid-c-arrays,modernize-avoid-c-arrays): [family][order - 1][latency][node], constexpr
inline constexpr double kBoundWcH[2][2][2][kBoundNodes] = {
    // Adrc / PidfExact
    {{{1.655, 1.48, 1.355, 1.257, 1.178, 1.112, 1.055, 1.006, 0.9622, 0.923, 0.8876, 0.8555, 0.8262, 0.7993, 0.7744, 0.7197, 0.6735, 0.5993, 0.542, 0.4582, 0.3994, 0.3214, 0.2521, 0.1889, 0.1529, 0.1125, 0.07562, 0.05786, 0.04337, 0.0311, 0.0245, 0.01744, 0.01131},
     {1.94, 1.285, 0.921, 0.7371, 0.6069, 0.515, 0.4523, 0.4069, 0.3727, 0.3461, 0.3247, 0.3072, 0.2926, 0.2801, 0.2694, 0.248, 0.2318, 0.2083, 0.1914, 0.1659, 0.1425, 0.1117, 0.08469, 0.0605, 0.04709, 0.03264, 0.02023, 0.01466, 0.01037, 0.00698, 0.005258, 0.003521, 0.00212}},
    {{0.97, 0.97, 0.97, 0.97, 0.97, 0.97, 0.97, 0.97, 0.97, 0.9004, 0.836, 0.756, 0.6537, 0.587, 0.5407, 0.472, 0.4362, 0.4012, 0.3843, 0.3665, 0.3562, 0.3341, 0.298, 0.2711, 0.2618, 0.258, 0.194, 0.1385, 0.097, 0.06466, 0.0485, 0.03233, 0.0194},
     {0.97, 0.6397, 0.3079, 0.1737, 0.1087, 0.07403, 0.05454, 0.04336, 0.03701, 0.03359, 0.03198, 0.03154, 0.03185, 0.03264, 0.03373, 0.03711, 0.04074, 0.0474, 0.05276, 0.06001, 0.06405, 0.06694, 0.06579, 0.05594, 0.04668, 0.03513, 0.02355, 0.01772, 0.01293, 0.008924, 0.006813, 0.004624, 0.002816}}},
    // Pidf
    {{{5.554, 3.152, 2.345, 1.924, 1.657, 1.469, 1.327, 1.215, 1.124, 1.048, 0.9839, 0.9279, 0.8788, 0.8353, 0.7965, 0.7151, 0.6502, 0.5524, 0.4815, 0.3848, 0.3212, 0.2421, 0.1772, 0.1226, 0.09387, 0.06389, 0.039, 0.02806, 0.01976, 0.01323, 0.009948, 0.006647, 0.003995},
     {2.544, 1.385, 0.9679, 0.7424, 0.6101, 0.524, 0.4638, 0.4195, 0.3857, 0.3589, 0.3373, 0.3193, 0.3042, 0.2912, 0.2799, 0.2571, 0.2395, 0.2134, 0.1944, 0.1633, 0.1388, 0.1072, 0.08028, 0.05669, 0.04384, 0.03018, 0.0186, 0.01344, 0.009495, 0.006374, 0.004798, 0.00321, 0.001931}},
    {{1.707, 1.078, 0.7499, 0.5538, 0.4279, 0.3441, 0.2876, 0.2498, 0.2249, 0.2089, 0.199, 0.1931, 0.1897, 0.1878, 0.187, 0.1867, 0.1869, 0.1859, 0.1828, 0.1734, 0.1629, 0.1437, 0.1213, 0.09651, 0.08041, 0.06074, 0.04134, 0.0316, 0.02352, 0.01664, 0.01294, 0.00902, 0.005671},
     {1.046, 0.4466, 0.2365, 0.1413, 0.09203, 0.06454, 0.04864, 0.03937, 0.0341, 0.03131, 0.03011, 0.02994, 0.03043, 0.03136, 0.03256, 0.03612, 0.03984, 0.04651, 0.0517, 0.05832, 0.06162, 0.06331, 0.06137, 0.056, 0.05111, 0.0436, 0.03364, 0.0272, 0.02109, 0.01539, 0.01216, 0.008618, 0.005497}}}};

/// The bound's tables in R (float: converted at compile time, so that a
/// float caller reads float constants and runs no double code).
template <typename R>
struct BoundTables {
  std::array<R, kBoundNodes> g{};
  std::array<std::array<std::array<std::array<R, kBoundNodes>, 2>, 2>, 2> wc_h{};
};
template <typename R>
constexpr BoundTables<R> bound_tables() {
  BoundTables<R> t{};
  for (std::size_t i = 0; i < t.g.size(); ++i) {
    t.g[i] = static_cast<R>(kBoundG[i]);
    for (std::size_t f = 0; f < 2; ++f) {
      for (std::size_t o = 0; o < 2; ++o) {
        for (std::size_t l = 0; l < 2; ++l) t.wc_h[f][o][l][i] = static_cast<R>(kBoundWcH[f][o][l][i]);
      }
    }
  }
  return t;
}
template <typename R>
inline constexpr BoundTables<R> kBoundTables = bound_tables<R>();

/// max_wc_h() in R: the same interpolation on the tables in R.
template <typename R>
constexpr R max_wc_h_in(int order, R g, Family family = Family::kAdrc, Latency latency = Latency::kNone) {
  const BoundTables<R>& b = kBoundTables<R>;
  const auto& t = b.wc_h[family == Family::kPidf ? 1U : 0U][order == 2 ? 1U : 0U][latency == Latency::kOneSample ? 1U : 0U];
  const R cap = static_cast<R>(order == 2 ? kMaxWcH_Order2 : kMaxWcH_Order1);
  constexpr std::size_t kLast = kBoundNodes - 1;
  R x = t[0];
  if (g >= b.g[kLast]) {
    x = t[kLast] * (b.g[kLast] / g);
  } else if (g > b.g[0]) {
    std::size_t i = 0;
    while (g >= b.g[i + 1]) ++i;
    const R s = (R(1) / b.g[i] - R(1) / g) / (R(1) / b.g[i] - R(1) / b.g[i + 1]);
    x = t[i] + s * (t[i + 1] - t[i]);
  }
  return x < cap ? x : cap;
}

}  // namespace internal

/// The largest wc h of the margin bound for a design of this order and
/// observer factor g (finite, > 0), for a family and latency: between the
/// nodes of the table linear in 1/g (exact for a constant wo h), below the
/// first node the first node's value, above the last a constant wo h; never
/// above kMaxWcH_Order1 / kMaxWcH_Order2. Order other than 2 reads as order 1.
[[nodiscard]] constexpr double max_wc_h(int order, double g, Family family = Family::kAdrc,
                                        Latency latency = Latency::kNone) {
  return internal::max_wc_h_in<double>(order, g, family, latency);
}

/// Checks the continuous design: order, settling time, g, b0, and that the
/// derived gains are finite.
[[nodiscard]] constexpr Status validate(const AdrcDesign& design) {
  using internal::is_finite;
  if (design.order != 1 && design.order != 2) return Status::kInvalidOrder;
  if (!is_finite(design.settling_time_s) || design.settling_time_s <= 0.0) {
    return Status::kInvalidSettlingTime;
  }
  if (!is_finite(design.observer_factor) || design.observer_factor <= 0.0) {
    return Status::kInvalidObserverFactor;
  }
  if (!is_finite(design.b0) || design.b0 == 0.0 || !is_finite(1.0 / design.b0)) {
    return Status::kInvalidB0;
  }
  const double wc = (design.order == 1 ? 4.0 : 6.0) / design.settling_time_s;
  if (!is_finite(wc * wc)) return Status::kInvalidSettlingTime;
  const double wo = design.observer_factor * wc;
  if (!is_finite(wo * wo * wo)) return Status::kInvalidObserverFactor;
  return Status::kOk;
}

/// The largest sample period, s, that validate(design, h, family, latency)
/// accepts: min(max_wc_h(...) / wc, kMaxWoH / wo). The design must be valid.
[[nodiscard]] constexpr double max_sample_period_s(const AdrcDesign& design, Family family = Family::kAdrc,
                                                   Latency latency = Latency::kNone) {
  const double wc = (design.order == 1 ? 4.0 : 6.0) / design.settling_time_s;
  const double by_loop = max_wc_h(design.order, design.observer_factor, family, latency) / wc;
  const double by_observer = kMaxWoH / (design.observer_factor * wc);
  return by_loop < by_observer ? by_loop : by_observer;
}

/// Checks the design for a sample period h of a controller family with a
/// computation latency: h finite and > 0, and h <= max_sample_period_s(),
/// so that the loop on the model plant keeps a gain margin >= 2 and a phase
/// margin >= 30 deg (docs/theory.md, section 5). Else kSamplePeriodTooLarge.
[[nodiscard]] constexpr Status validate(const AdrcDesign& design, Seconds sample_period, Family family,
                                        Latency latency = Latency::kNone) {
  const double sample_period_s = sample_period.value();
  const Status status = validate(design);
  if (status != Status::kOk) return status;
  if (!internal::is_finite(sample_period_s) || sample_period_s <= 0.0) {
    return Status::kInvalidSamplePeriod;
  }
  if (sample_period_s > max_sample_period_s(design, family, latency)) return Status::kSamplePeriodTooLarge;
  return Status::kOk;
}

/// The ADRC's (and PidfExact's) bound with a computation latency.
[[nodiscard]] constexpr Status validate(const AdrcDesign& design, Seconds sample_period, Latency latency) {
  return validate(design, sample_period, Family::kAdrc, latency);
}

/// The ADRC's (and PidfExact's) bound without latency: what Adrc and
/// PidfExact's configure() check.
[[nodiscard]] constexpr Status validate(const AdrcDesign& design, Seconds sample_period) {
  return validate(design, sample_period, Family::kAdrc, Latency::kNone);
}

/// validate(design, h, family, latency) for a controller of order
/// `controller_order`: a design of the other supported order is
/// kOrderMismatch (an unsupported order stays kInvalidOrder).
[[nodiscard]] constexpr Status validate_for_order(const AdrcDesign& design, Seconds sample_period,
                                                  int controller_order, Family family = Family::kAdrc,
                                                  Latency latency = Latency::kNone) {
  if ((design.order == 1 || design.order == 2) && design.order != controller_order) return Status::kOrderMismatch;
  return validate(design, sample_period, family, latency);
}

/// Bandwidth tuning: order 1 KP = wc = 4/Tset, L = [2 wo, wo^2];
/// order 2 wc = 6/Tset, KP = wc^2, KD = 2 wc, L = [3 wo, 3 wo^2, wo^3].
[[nodiscard]] constexpr AdrcGains adrc_gains(const AdrcDesign& design) {
  AdrcGains gains;
  if (design.order == 1) {
    gains.wc_rad_s = 4.0 / design.settling_time_s;
    gains.k_p = gains.wc_rad_s;
    gains.wo_rad_s = design.observer_factor * gains.wc_rad_s;
    gains.observer_gains = {2.0 * gains.wo_rad_s, gains.wo_rad_s * gains.wo_rad_s, 0.0};
  } else {
    gains.wc_rad_s = 6.0 / design.settling_time_s;
    gains.k_p = gains.wc_rad_s * gains.wc_rad_s;
    gains.k_d = 2.0 * gains.wc_rad_s;
    const double wo = design.observer_factor * gains.wc_rad_s;
    gains.wo_rad_s = wo;
    gains.observer_gains = {3.0 * wo, 3.0 * wo * wo, wo * wo * wo};
  }
  return gains;
}

/// The PIDF equivalent of the paper (formulas in docs/theory.md, section 2).
[[nodiscard]] constexpr PidfGains pidf_equivalent(const AdrcDesign& design) {
  const double g = design.observer_factor;
  const double ts = design.settling_time_s;
  const double b0 = design.b0;
  PidfGains p;
  if (design.order == 1) {
    p.kp = 4.0 * g * (g + 2.0) / (b0 * ts * (2.0 * g + 1.0));
    p.ki = 16.0 * g * g / (b0 * ts * ts * (2.0 * g + 1.0));
    p.kd = 0.0;
    p.tf_s = ts / (4.0 * (2.0 * g + 1.0));
    p.d = 0.0;
    p.b = (2.0 * g + 1.0) / (g * (g + 2.0));
  } else {
    const double q = 3.0 * g * g + 6.0 * g + 1.0;
    const double sq = internal::csqrt(q);
    p.kp = 36.0 * g * g * (2.0 * g + 3.0) / (b0 * ts * ts * q);
    p.ki = 216.0 * g * g * g / (b0 * ts * ts * ts * q);
    p.kd = 6.0 * g * (g * g + 6.0 * g + 3.0) / (b0 * ts * q);
    p.tf_s = ts / (6.0 * sq);
    p.d = (3.0 * g + 2.0) / (2.0 * sq);
    p.b = q / (g * g * (2.0 * g + 3.0));
  }
  return p;
}

/// Order 1 only: the gains of the exact reference path.
[[nodiscard]] constexpr ReferencePathGains exact_reference_path(const AdrcDesign& design) {
  const double g = design.observer_factor;
  return {8.0 * g / (design.b0 * design.settling_time_s * (2.0 * g + 1.0)),
          1.0 / (design.b0 * (2.0 * g + 1.0))};
}

/// Herbst's current observer for sample period h (formulas in docs/theory.md):
/// order 1 L = [1 - beta^2, (1 - beta)^2 / h];
/// order 2 L = [1 - beta^3, 3 (1 - beta)^2 (1 + beta) / (2 h), (1 - beta)^3 / h^2].
[[nodiscard]] constexpr DiscreteObserver discrete_observer(const AdrcDesign& design,
                                                           double sample_period_s) {
  const double h = sample_period_s;
  const double wo = adrc_gains(design).wo_rad_s;
  DiscreteObserver obs;
  obs.sample_period_s = h;
  // 1 - beta from expm1, so that small wo*h keeps its digits.
  const double one_minus = -internal::cexpm1(-wo * h);
  obs.beta = internal::cexp(-wo * h);
  const double beta = obs.beta;
  // The gains from q = (1 - beta) / h (about wo when wo h is small), not from
  // a division by h * h, which underflows to 0 for a tiny h (NaN gains).
  const double q = one_minus / h;
  if (design.order == 1) {
    obs.observer_gains = {one_minus * (1.0 + beta), q * one_minus, 0.0};
  } else {
    obs.observer_gains = {one_minus * (1.0 + beta + beta * beta),
                          1.5 * q * one_minus * (1.0 + beta),
                          q * q * one_minus};
  }
  return obs;
}

}  // namespace adrc
