// fuzz_pidf_exact: the exact discrete PIDs, adrc::PidfExact<float, 1/2> and
// adrc::Q15PidfExact<1/2>, under arbitrary configurations and input
// sequences (docs/reliability.md).
//
// Float, checked after every operation: a refused configure() has the
// documented status and changes no byte; every command lies in [u_min, u_max]
// of the limits in force and equals applied_command(); a non-finite r, y or
// u_ff leaves the state untouched, raises fault() and returns the last
// command; inside the sensible ranges (float_common.hpp) with finite inputs
// the state stays finite and no fault is raised.
//
// Q15: designs from design_q15_pidf_exact(), or coefficient sets made
// directly (in the documented formats, or with one rule broken, which must be
// refused with its status); every output equals, bit for bit, the int64
// re-implementation of tests/fuzz/q15_model.hpp and lies in [u_min, u_max];
// a refused configure() changes nothing.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "adrc/pidf_exact.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "q15_common.hpp"
#include "q15_model.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Coefficient;
using adrc::OutputLimits;
using adrc::Q15;
using adrc::Status;
using adrc::WideCoefficient;
using namespace adrc::fuzz;

AdrcDesign nominal(int order) {
  return order == 1 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                    : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
}

// ---- float --------------------------------------------------------------------

template <int N>
bool state_finite(const adrc::PidfExact<float, N>& c) {
  return std::isfinite(c.filtered_measurement()) && std::isfinite(c.integral()) && std::isfinite(c.applied_command());
}

template <int N>
void run_float(FuzzedDataProvider& in) {
  using Ctrl = adrc::PidfExact<float, N>;
  Ctrl c;
  OutputLimits<float> limits{-2.0F, 2.0F};
  ADRC_FUZZ_CHECK(c.configure(nominal(N), adrc::Seconds{1e-3}, limits) == Status::kOk);
  for (int k = 0; k < 3; ++k) (void)c.step(1.0F, 0.1F * static_cast<float>(k));
  bool envelope = true;

  const auto configure = [&] {
    const AdrcDesign d = fuzz_design(in, N);
    const double h = fuzz_sample_period(in, d);
    const OutputLimits<float> l = fuzz_limits<float>(in);
    const Status design_status = expected_design_status(d, N, h);
    const Snapshot<Ctrl> before(c);
    const Status s = c.configure(d, adrc::Seconds{h}, l);
    trace("configure ts g b0", d.settling_time_s, d.observer_factor, d.b0);
    trace("configure order h status", d.order, h, static_cast<double>(s));
    // The design's rules first, then the limits; a valid design outside the
    // sensible ranges may then still not fit in float.
    if (design_status != Status::kOk) {
      ADRC_FUZZ_CHECK(s == design_status);
    } else if (s == Status::kCoefficientOverflow) {
      ADRC_FUZZ_CHECK(expected_limits_status(l) == Status::kOk && !design_in_envelope(d, h));
    } else {
      ADRC_FUZZ_CHECK(s == expected_limits_status(l));
    }
    if (s == Status::kOk) {
      limits = l;
      envelope = design_in_envelope(d, h) && limits_in_envelope(l);
      ADRC_FUZZ_CHECK(c.applied_command() == clamp(0.0F, l) && !c.fault());
    } else {
      ADRC_FUZZ_CHECK(before.same_as(c));
    }
  };
  configure();

  const double amplitude = std::pow(10.0, in.ConsumeIntegralInRange<int>(-3, 3));
  while (in.remaining_bytes() > 0) {
    const int op = in.ConsumeIntegralInRange<int>(0, 17);
    if (op <= 11) {
      const float r = static_cast<float>(signal(in, amplitude));
      const float y = static_cast<float>(signal(in, amplitude));
      const float u_ff = in.ConsumeIntegralInRange<int>(0, 7) == 0 ? static_cast<float>(signal(in, amplitude)) : 0.0F;
      const bool finite = std::isfinite(r) && std::isfinite(y) && std::isfinite(u_ff);
      const float yf = c.filtered_measurement(), integral = c.integral(), last = c.applied_command();
      const bool fault_before = c.fault();
      const float u = c.step(r, y, u_ff);
      trace("step r y u_ff", static_cast<double>(r), static_cast<double>(y), static_cast<double>(u_ff));
      ADRC_FUZZ_CHECK(within(u, limits));
      ADRC_FUZZ_CHECK(u == c.applied_command());
      if (!finite) {
        ADRC_FUZZ_CHECK(c.fault());
        ADRC_FUZZ_CHECK(same_bits(c.filtered_measurement(), yf) && same_bits(c.integral(), integral));
        ADRC_FUZZ_CHECK(u == clamp(last, limits));
      } else {
        envelope = envelope && bounded(r) && bounded(y) && bounded(u_ff);
        if (envelope) ADRC_FUZZ_CHECK(c.fault() == fault_before && state_finite(c));
        if (c.fault() && !fault_before) ADRC_FUZZ_CHECK(u == clamp(last, limits));  // overflow: held
      }
    } else if (op == 12) {
      op_set_manual(in, c, limits, envelope, amplitude);
    } else if (op == 13) {
      trace("set_automatic");
      c.set_automatic();
    } else if (op == 14) {
      op_set_limits(in, c, limits, envelope);
    } else if (op == 15) {
      op_set_applied_command(in, c, envelope, amplitude);
    } else if (op == 16) {
      trace("configure");
      configure();
    } else {
      op_clear_fault(c);
    }
  }
}

// ---- Q15 ----------------------------------------------------------------------

WideCoefficient fuzz_raw_wide_coefficient(FuzzedDataProvider& in) {
  WideCoefficient c;
  c.mantissa = in.ConsumeIntegral<std::int32_t>();
  c.shift = in.ConsumeIntegralInRange<std::uint8_t>(16, 62);  // the format: |c| < 2^15
  return c;
}

template <int N>
Made<adrc::Q15PidfExactCoefficients<N>> fuzz_q15_design(FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 3) == 3) {  // made directly
    const Broken broken = fuzz_broken(in);
    Made<adrc::Q15PidfExactCoefficients<N>> made;
    made.expected = broken_status(broken);
    auto& c = made.design.coefficients;
    for (unsigned i = 0; i < static_cast<unsigned>(N); ++i) {
      for (unsigned j = 0; j < static_cast<unsigned>(N); ++j) c.af[i][j] = fuzz_raw_wide_coefficient(in);
      c.bf[i] = fuzz_raw_wide_coefficient(in);
      c.gf[i] = fuzz_raw_wide_coefficient(in);
    }
    Coefficient* narrow[] = {&c.ki_h, &c.gi, &c.kp, &c.kd, &c.kr, &c.preset, &c.inv_dc};
    for (Coefficient* k : narrow) *k = fuzz_raw_coefficient(in);
    c.sigma_exp = in.ConsumeIntegral<std::uint8_t>();
    c.command_exp = in.ConsumeIntegralInRange<std::uint8_t>(0, 13);
    c.limits = fuzz_raw_limits(in, adrc::kStateFracBits - c.command_exp);
    if (broken == Broken::kShift && in.ConsumeBool()) {  // a wide coefficient's shift: above 62 or below 16
      c.bf[0].mantissa = c.bf[0].mantissa == 0 ? 1 : c.bf[0].mantissa;
      c.bf[0].shift = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint8_t>(63, 255)
                                       : in.ConsumeIntegralInRange<std::uint8_t>(0, 15);
    } else {
      break_coefficient(in, broken, *narrow[in.ConsumeIntegralInRange<std::size_t>(0, 6)]);
    }
    break_limits(in, broken, c.limits, adrc::kStateFracBits - c.command_exp);
    if (broken == Broken::kExponent) c.command_exp = in.ConsumeIntegralInRange<std::uint8_t>(14, 255);
    trace("made coefficients, expected status", static_cast<double>(made.expected));
    return made;
  }
  const adrc::Q15Scaling s = fuzz_q15_scaling(in);
  const auto l = fuzz_q15_limits(in, s.u_full_scale);
  const AdrcDesign d = fuzz_design(in, N);
  const double h = fuzz_sample_period(in, d);
  const auto q = adrc::design_q15_pidf_exact<N>(d, adrc::Seconds{h}, s, l);
  trace("design ts g b0", d.settling_time_s, d.observer_factor, d.b0);
  trace("design order h status", d.order, h, static_cast<double>(q.status));
  if (q.status == Status::kOk) {  // design_q15_pidf_exact() makes only sets in the formats
    ADRC_FUZZ_CHECK(expected_design_status(d, N, h) == Status::kOk);
  } else {
    const Status e = expected_design_status(d, N, h);
    ADRC_FUZZ_CHECK(e == Status::kOk || q.status == e);
  }
  return {q, q.status};
}

template <int N>
void run_q15(FuzzedDataProvider& in) {
  using Ctrl = adrc::Q15PidfExact<N>;
  Ctrl c;
  model::PidfExact<N> m;
  const auto start = adrc::design_q15_pidf_exact<N>(nominal(N), adrc::Seconds{1e-3},
                                                    {adrc::YFullScale{2.0}, adrc::UFullScale{8.0}}, {-6.0, 6.0});
  ADRC_FUZZ_CHECK(c.configure(start) == Status::kOk);
  m.configure(start.coefficients);
  adrc::Q15Limits limits = start.coefficients.limits;
  int command_exp = start.coefficients.command_exp;

  const auto configure = [&] {
    const auto made = fuzz_q15_design<N>(in);
    const Snapshot<Ctrl> before(c);
    const Status s = c.configure(made.design);
    ADRC_FUZZ_CHECK(s == made.expected);
    if (s != Status::kOk) {
      ADRC_FUZZ_CHECK(before.same_as(c));
      return;
    }
    m.configure(made.design.coefficients);
    limits = made.design.coefficients.limits;
    command_exp = made.design.coefficients.command_exp;
    ADRC_FUZZ_CHECK(c.applied_command().raw() == m.out());
  };
  const auto same = [](const Ctrl& a, const model::PidfExact<N>& b) {
    ADRC_FUZZ_CHECK(a.applied_command().raw() == b.out());
    ADRC_FUZZ_CHECK(a.saturated() == b.saturated);
  };
  configure();

  while (in.remaining_bytes() > 0) {
    const int op = in.ConsumeIntegralInRange<int>(0, 14);
    if (op <= 9) {
      q15_op_step(in, op == 9, c, m, same, limits, adrc::kStateFracBits - 15 - command_exp);
    } else if (op == 10) {
      q15_op_set_manual(in, c, m, same);
    } else if (op == 11) {
      q15_op_set_automatic(c, m);
    } else if (op == 12) {
      q15_op_set_applied_command(in, c, m, same);
    } else {
      trace("configure");
      configure();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: run_float<1>(in); break;
    case 1: run_float<2>(in); break;
    case 2: run_q15<1>(in); break;
    default: run_q15<2>(in); break;
  }
  return 0;
}
