// fuzz_design: arbitrary doubles into the validation and design functions
// (tuning.hpp, limits.hpp, pidf.hpp, discretization.hpp, q15_design.hpp).
//
// Checked: nothing crashes, hangs or reports UB; validate() returns what
// the documented rules give (float_common.hpp); an accepted design has
// finite gains and observer gains; a Q15 design refuses what validate()
// refuses, and an accepted one has every coefficient in its documented
// format (|mantissa| <= 32767, normalised, shift <= 62, tau_exp <= 12,
// command_exp <= 13, limits on whole Q15 values inside full scale) and equal,
// to the mantissa's rounding, to the formula of docs/fixed-point.md.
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

/// A coefficient of an accepted design: in its format and equal to `value`
/// to the rounding of a 15-bit mantissa.
void check_coefficient(const Coefficient& c, double value) {
  ADRC_FUZZ_CHECK(c.shift <= 62);
  ADRC_FUZZ_CHECK(c.mantissa >= -32767 && c.mantissa <= 32767);
  if (value == 0.0) {
    ADRC_FUZZ_CHECK(c.mantissa == 0);
    return;
  }
  ADRC_FUZZ_CHECK(c.shift == 0 || std::abs(int{c.mantissa}) >= 16384);  // normalised
  ADRC_FUZZ_CHECK(std::fabs(c.value() - value) <= std::fabs(value) * 3.06e-5 + std::ldexp(0.5, -c.shift));
}

void check_limits(const adrc::Q15Limits& l, int frac_bits) {
  const std::int64_t lsb = std::int64_t{1} << (frac_bits - 15);
  const std::int64_t full = std::int64_t{1} << frac_bits;
  ADRC_FUZZ_CHECK(l.u_min < l.u_max);
  ADRC_FUZZ_CHECK(l.u_min >= -full && l.u_max <= full - lsb);
  ADRC_FUZZ_CHECK(l.u_min % lsb == 0 && l.u_max % lsb == 0);
  ADRC_FUZZ_CHECK(l.max_step >= 0);
}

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
  ADRC_FUZZ_CHECK(c.tau_exp <= 12);
  check_limits(c.limits, adrc::kStateFracBits);
  const double yu = sc.y_full_scale / sc.u_full_scale, b0 = d.b0;
  const double tau = std::ldexp(1.0, c.tau_exp), sigma = std::ldexp(1.0, c.sigma_exp);
  const adrc::AdrcGains g = adrc::adrc_gains(d);
  const adrc::DiscreteObserver obs = adrc::discrete_observer(d, h);
  if (N == 1) {
    check_coefficient(c.c1, b0 * h / yu);
    check_coefficient(c.l1, obs.observer_gains[0]);
    check_coefficient(c.lw, obs.observer_gains[1] * yu / (b0 * tau));
    check_coefficient(c.kr, g.k_p * yu / b0);
  } else {
    check_coefficient(c.a12, h * sigma);
    check_coefficient(c.c1, b0 * h * h / (2.0 * yu));
    check_coefficient(c.c2, b0 * h / (yu * sigma));
    check_coefficient(c.l1, obs.observer_gains[0]);
    check_coefficient(c.l2, obs.observer_gains[1] / sigma);
    check_coefficient(c.lw, obs.observer_gains[2] * yu / (b0 * tau));
    check_coefficient(c.kr, g.k_p * yu / b0);
    check_coefficient(c.kv, g.k_d * yu * sigma / b0);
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
  ADRC_FUZZ_CHECK(c.command_exp <= 13);
  check_limits(c.limits, adrc::kStateFracBits - c.command_exp);
  const double yu = sc.y_full_scale / sc.u_full_scale;
  const double cs = std::ldexp(1.0, -c.command_exp), sigma = std::ldexp(1.0, c.sigma_exp);
  check_coefficient(c.kih, pg.ki * h * yu / 2.0 * cs);
  check_coefficient(c.kpb, pg.kp * pg.b * yu * cs);
  check_coefficient(c.kp, pg.kp * yu * cs);
  if (N == 1) {
    check_coefficient(c.fb, -std::expm1(-h / pg.tf_s));
  } else {
    const adrc::SecondOrderFilter f = adrc::discretize_second_order(pg.tf_s, pg.d, h);
    check_coefficient(c.fb, f.bd[0]);
    check_coefficient(c.a01, f.ad[0][1] * sigma);
    check_coefficient(c.a11m1, f.ad[1][1] - 1.0);
    check_coefficient(c.b1, f.bd[1] / sigma);
    check_coefficient(c.kv, pg.kd * sigma * yu * cs);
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
