// fuzz_design: arbitrary doubles into the validation and design functions
// (tuning.hpp, limits.hpp, pidf.hpp, discretization.hpp, q15_design.hpp).
//
// Checked: nothing crashes, hangs or reports UB; validate() returns what
// the documented rules give (float_common.hpp); an accepted design has
// finite gains and observer gains; a Q15 design refuses what validate()
// refuses, and an accepted one has every gain in the format of its
// precision (standard: |mantissa| <= 32767, normalised, 17 <= shift <= 32;
// extended: shift - post-shift in 2 .. 62, below 2^13), command_exp in
// 2 .. 14 (the extended ADRC 15), sigma_exp <= 62, limits on whole Q15
// values with u_min < u_max, and every gain equal, to the mantissa's
// rounding, to its formula in adrc/q15_design.hpp.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "adrc/discretization.hpp"
#include "adrc/pidf.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/tuning.hpp"
#include "float_common.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Coefficient;
using adrc::OutputLimits;
using adrc::PidfGains;
using adrc::Q15Scaling;
using adrc::Status;
using namespace adrc::fuzz;

bool finite3(const std::array<double, 3>& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

/// A gain of an accepted design: in the format of its precision (after the
/// slot's post-shift) and equal to `value` (the gain before the post-shift
/// is taken out) to the rounding of a 15-bit mantissa.
void check_coefficient(const Coefficient& c, double value, int post, adrc::Q15Precision p) {
  const bool wide = p == adrc::Q15Precision::kExtended;
  if (value == 0.0) {
    ADRC_FUZZ_CHECK(c.mantissa == 0);
    return;
  }
  // A value of a subnormal's order: its product with the design's other
  // factors may underflow to 0 in the design's order of operations.
  if (std::fabs(value) < 1e-290) return;
  ADRC_FUZZ_CHECK(c.mantissa != 0 && c.mantissa >= -32767 && c.mantissa <= 32767);
  if (wide) {
    ADRC_FUZZ_CHECK(c.shift - post >= 2 && c.shift - post <= 62);
  } else {
    ADRC_FUZZ_CHECK(c.shift >= adrc::kGainMinShift && c.shift <= adrc::kGainMaxShift);
  }
  trace("  gain (mantissa shift) value", c.mantissa, c.shift, value);
  // Normalised, but where an extended gain is below 2^-47 (make_coefficient()'s
  // shift 62: fewer significant bits, the same absolute rounding).
  if (!(wide && c.shift == 62)) ADRC_FUZZ_CHECK(std::abs(int{c.mantissa}) >= 16384);
  const double v = value / std::ldexp(1.0, post);
  ADRC_FUZZ_CHECK(std::fabs(c.value() - v) <= std::fabs(v) * 3.06e-5 + std::ldexp(0.5, -c.shift));
}
/// A gain of the integrator (ki_h, track): always in the standard format.
void check_std_coefficient(const Coefficient& c, double value, int post) {
  check_coefficient(c, value, post, adrc::Q15Precision::kStandard);
}

void check_limits(const adrc::Q15Limits& l) { ADRC_FUZZ_CHECK(l.u_min < l.u_max); }

Q15Scaling fuzz_scaling(FuzzedDataProvider& in) {
  return {adrc::YFullScale{parameter(in, 1e-3, 1e3)}, adrc::UFullScale{parameter(in, 1e-3, 1e3)}};
}

Status expected_scaling_status(const Q15Scaling& s) {
  const bool ok = std::isfinite(s.y_full_scale) && s.y_full_scale > 0.0 && std::isfinite(s.u_full_scale) &&
                  s.u_full_scale > 0.0;
  return ok ? Status::kOk : Status::kInvalidScale;
}

template <int N>
void check_q15_adrc(const AdrcDesign& d, double h, const Q15Scaling& sc, const OutputLimits<double>& l) {
  const auto q = adrc::design_q15_adrc<N>(d, adrc::Seconds{h}, sc, l);
  Status before = expected_design_status(d, N, h);
  if (before == Status::kOk) before = expected_scaling_status(sc);
  if (before == Status::kOk) before = expected_limits_status(l);
  if (before != Status::kOk) {
    ADRC_FUZZ_CHECK(q.status == before);
    return;
  }
  trace("q15 adrc", static_cast<double>(q.status));
  if (q.status != Status::kOk) {
    ADRC_FUZZ_CHECK(q.status == Status::kLimitBeyondFullScale || q.status == Status::kInvalidLimits ||
                    q.status == Status::kRateLimitTooSmall || q.status == Status::kQ15CoefficientOverflow ||
                    q.status == Status::kQ15CoefficientUnderflow || q.status == Status::kQ15StateOverflow ||
                    q.status == Status::kQ15SampleRateTooHigh);
    return;
  }
  const auto& c = q.coefficients;
  const auto p = c.precision;
  ADRC_FUZZ_CHECK(p == adrc::Q15Precision::kStandard || p == adrc::Q15Precision::kExtended);
  ADRC_FUZZ_CHECK(c.command_exp >= 2 && c.command_exp <= (p == adrc::Q15Precision::kExtended ? 15 : 14));
  check_limits(c.limits);
  const double yu = sc.y_full_scale / sc.u_full_scale, b0 = d.b0;
  const double up = std::ldexp(1.0, c.command_exp - 2), down = std::ldexp(1.0, 2 - c.command_exp);
  const adrc::AdrcGains g = adrc::adrc_gains(d);
  const adrc::DiscreteObserver obs = adrc::discrete_observer(d, h);
  // The disturbance estimate's range: 2^command_exp full scales hold its bound.
  ADRC_FUZZ_CHECK(std::ldexp(1.0, c.command_exp) >= adrc::internal::adrc_disturbance_bound(N, g.wo_rad_s, yu / b0));
  if constexpr (N == 1) {
    check_coefficient(c.c1, b0 * h / yu * up, 0, p);
    check_coefficient(c.l1, obs.observer_gains[0], 2, p);
    check_coefficient(c.lw, obs.observer_gains[1] * yu / b0 * down, 0, p);
    check_coefficient(c.kr, g.k_p * yu / b0 * down, 0, p);
  } else {
    ADRC_FUZZ_CHECK(c.sigma_exp <= 62);
    const double sigma = std::ldexp(1.0, c.sigma_exp);
    check_coefficient(c.a12, h * sigma, 0, p);
    check_coefficient(c.c2, b0 * h / (yu * sigma) * up, 0, p);
    check_coefficient(c.l1, obs.observer_gains[0], 2, p);
    check_coefficient(c.l2, obs.observer_gains[1] / sigma, 0, p);
    check_coefficient(c.lw, obs.observer_gains[2] * yu / b0 * down, 0, p);
    check_coefficient(c.kr, g.k_p * yu / b0 * down, 0, p);
    check_coefficient(c.kv, g.k_d * sigma * yu / b0 * down, 0, p);
  }
}

template <int N>
void check_q15_pidf(const PidfGains& pg, double h, const Q15Scaling& sc, const OutputLimits<double>& l) {
  const auto q = adrc::design_q15_pidf<N>(pg, adrc::Seconds{h}, sc, l);
  Status before = adrc::validate(pg, N);
  if (before == Status::kOk && (!std::isfinite(h) || h <= 0.0)) before = Status::kInvalidSamplePeriod;
  if (before == Status::kOk) before = expected_scaling_status(sc);
  if (before != Status::kOk) {
    ADRC_FUZZ_CHECK(q.status == before);
    return;
  }
  trace("q15 pidf", static_cast<double>(q.status));
  if (q.status != Status::kOk) {
    ADRC_FUZZ_CHECK(q.status == Status::kLimitBeyondFullScale || q.status == Status::kInvalidLimits ||
                    q.status == Status::kInvalidRateLimit || q.status == Status::kRateLimitTooSmall ||
                    q.status == Status::kQ15CoefficientOverflow ||
                    q.status == Status::kQ15CoefficientUnderflow || q.status == Status::kQ15StateOverflow ||
                    q.status == Status::kQ15SampleRateTooHigh);
    return;
  }
  ADRC_FUZZ_CHECK(expected_limits_status(l) == Status::kOk);
  const auto& c = q.coefficients;
  const auto p = c.precision;
  ADRC_FUZZ_CHECK(p == adrc::Q15Precision::kStandard || p == adrc::Q15Precision::kExtended);
  ADRC_FUZZ_CHECK(c.command_exp >= 2 && c.command_exp <= 14 && c.error_shift <= 13);
  check_limits(c.limits);
  const double yu = sc.y_full_scale / sc.u_full_scale;
  const double down = std::ldexp(1.0, 2 - c.command_exp);
  check_std_coefficient(c.ki_h, pg.ki * h * yu / 2.0 * down * std::ldexp(1.0, c.error_shift), 0);
  check_coefficient(c.kpb, pg.kp * pg.b * yu * down, 0, p);
  check_coefficient(c.kp, pg.kp * yu * down, 0, p);
  if (c.anti_windup == adrc::AntiWindup::kTracking) {
    ADRC_FUZZ_CHECK(c.track.mantissa == 0 || adrc::coefficient_in_format(c.track));
  } else {
    ADRC_FUZZ_CHECK(c.track.mantissa == 0);
  }
  if constexpr (N == 1) {
    check_coefficient(c.fb, -std::expm1(-h / pg.tf_s), 2, p);
  } else {
    ADRC_FUZZ_CHECK(c.sigma_exp <= 62);
    const double sigma = std::ldexp(1.0, c.sigma_exp);
    const adrc::SecondOrderFilter f = adrc::discretize_second_order(pg.tf_s, pg.d, h);
    check_coefficient(c.fb, f.bd[0] / (f.ad[0][1] * sigma), 2, p);
    check_coefficient(c.a01, f.ad[0][1] * sigma, 2, p);
    check_coefficient(c.a11m1, f.ad[1][1] - 1.0, 3, p);
    check_coefficient(c.b1, f.bd[1] / sigma, 1, p);
    check_coefficient(c.kv, pg.kd * sigma * yu * down, 0, p);
  }
}

template <int N>
void run(FuzzedDataProvider& in) {
  const AdrcDesign d = fuzz_design(in, N);
  const double h = fuzz_sample_period(in, d);
  trace("design ts g b0", d.settling_time_s, d.observer_factor, d.b0);
  trace("design order h", d.order, h);
  const Status s = adrc::validate(d, adrc::Seconds{h});
  if (d.order == 1 || d.order == 2) {
    ADRC_FUZZ_CHECK(adrc::validate(d) == expected_design_status(d, d.order));
    ADRC_FUZZ_CHECK(s == expected_design_status(d, d.order, h));
  } else {
    ADRC_FUZZ_CHECK(adrc::validate(d) == Status::kInvalidOrder && s == Status::kInvalidOrder);
  }
  if (adrc::validate(d) == Status::kOk) {
    const adrc::AdrcGains g = adrc::adrc_gains(d);
    ADRC_FUZZ_CHECK(std::isfinite(g.k_p) && std::isfinite(g.k_d) && std::isfinite(g.wo_rad_s) &&
                    finite3(g.observer_gains));
  }
  if (s == Status::kOk) {
    const adrc::DiscreteObserver obs = adrc::discrete_observer(d, h);
    ADRC_FUZZ_CHECK(std::isfinite(obs.beta) && obs.beta >= 0.0 && obs.beta < 1.0 + 1e-15);
    ADRC_FUZZ_CHECK(finite3(obs.observer_gains));
    // The PIDF equivalent: finite gains that validate() accepts, or refused by it.
    const PidfGains pg = adrc::pidf_equivalent(d);
    const Status ps = adrc::validate(pg, d.order);
    if (ps == Status::kOk) {
      ADRC_FUZZ_CHECK(std::isfinite(pg.kp) && std::isfinite(pg.ki) && std::isfinite(pg.tf_s));
    } else {
      // b0 of either sign gives gains of one sign; extreme designs overflow.
      ADRC_FUZZ_CHECK(ps == Status::kInvalidGain || ps == Status::kInvalidFilter);
    }
  }

  const Q15Scaling sc = fuzz_scaling(in);
  const OutputLimits<double> l = fuzz_limits<double>(in);
  trace("scaling y u", sc.y_full_scale, sc.u_full_scale);
  trace("limits", l.u_min, l.u_max, l.rate_per_s);
  check_q15_adrc<N>(d, h, sc, l);
  // design_q15_pidf from the ADRC design: refuses what validate() refuses.
  const auto qp = adrc::design_q15_pidf<N>(d, adrc::Seconds{h}, sc, l);
  const Status pidf_expected = expected_design_status(d, N, h, adrc::Family::kPidf);  // the PIDF's own bound
  if (pidf_expected != Status::kOk) ADRC_FUZZ_CHECK(qp.status == pidf_expected);

  // Raw PIDF gains.
  PidfGains pg;
  pg.kp = parameter(in, 1e-3, 1e4);
  pg.ki = parameter(in, 1e-3, 1e4);
  pg.kd = N == 2 ? parameter(in, 1e-4, 1e2) : 0.0;
  pg.b = parameter(in, 1e-2, 10.0);
  pg.tf_s = parameter(in, 1e-4, 1e2);
  pg.d = N == 2 ? parameter(in, 0.1, 10.0) : 0.0;
  const double hp = parameter(in, 1e-6, 1.0);
  trace("pidf kp ki kd", pg.kp, pg.ki, pg.kd);
  trace("pidf b tf d", pg.b, pg.tf_s, pg.d);
  trace("pidf h", hp);
  if (adrc::validate(pg, N) == Status::kOk && std::isfinite(hp) && hp > 0.0) {
    const adrc::FirstOrderFilter f1 = adrc::discretize_first_order(pg.tf_s, hp);
    ADRC_FUZZ_CHECK(std::isfinite(f1.a) && std::isfinite(f1.b) && f1.a >= 0.0 && f1.a <= 1.0);
    // The second-order filter: finite, or NaN for an overflowing h / Tf (refused by the controllers).
    const adrc::SecondOrderFilter f2 = adrc::discretize_second_order(pg.tf_s, pg.d, hp);
    (void)f2;
  }
  check_q15_pidf<N>(pg, hp, sc, l);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  if (in.ConsumeBool()) {
    run<2>(in);
  } else {
    run<1>(in);
  }
  return 0;
}
