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
// Q15, both precisions (kStandard and kExtended): designs from
// design_q15_pidf_exact(), or coefficient sets made directly (in the formats
// of either precision, or with a rule broken, which must be refused with the
// status of that rule); step (also runs of up to 4096 ticks), set_manual,
// set_automatic, set_applied_command, apply, retune, set_limits, preset,
// clear_saturation, configure. After every operation the ADRC's states it
// runs (x1, x2, w, u_model), the PID coordinates (yf, yf', the integrator,
// the feed), the applied command and the reports equal, bit for bit, the
// int64 re-implementation of tests/fuzz/q15_model.hpp; every output lies in
// [u_min, u_max], and with a rate limit an automatic tick from a command
// inside the limits moves it by at most max_step LSB; a refused configure,
// apply, retune or set_limits changes nothing.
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
using adrc::Q15Precision;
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

template <int N>
Made<adrc::Q15PidfExactCoefficients<N>> fuzz_q15_design(FuzzedDataProvider& in, bool controller_wide) {
  Made<adrc::Q15PidfExactCoefficients<N>> made;
  if (in.ConsumeIntegralInRange<int>(0, 3) == 3) {  // made directly
    auto& c = made.design.coefficients;
    auto& a = c.adrc;
    made.design.status = fuzz_status(in);
    a.precision = fuzz_precision(in);
    const bool wide = a.precision != Q15Precision::kStandard;  // the format its gains are made in
    a.command_exp = fuzz_command_exp(in, wide ? 15 : 14);
    if constexpr (N == 1) {
      a.c1 = fuzz_gain(in, wide, 0);
    } else {
      a.a12 = fuzz_gain(in, wide, 0);
      a.c2 = fuzz_gain(in, wide, 0);
      a.l2 = fuzz_gain(in, wide, 0);
      a.kv = fuzz_gain(in, wide, 0);
      a.sigma_exp = fuzz_sigma_exp(in);
    }
    a.l1 = fuzz_gain(in, wide, 2);  // check() refuses a negative one (the model's rule)
    a.lw = fuzz_gain(in, wide, 0);
    a.kr = fuzz_gain(in, wide, 0);
    a.limits = fuzz_raw_limits(in);
    // The PID coordinates: any shift 0 .. 62.
    c.inv_dc = fuzz_any_coefficient(in);
    c.preset1 = fuzz_any_coefficient(in);
    c.preset2 = fuzz_any_coefficient(in);
    c.kp = fuzz_any_coefficient(in);
    c.kd = fuzz_any_coefficient(in);
    // The copies of the ADRC's fields: mostly equal (else refused).
    const bool differ = in.ConsumeIntegralInRange<int>(0, 15) == 15;
    c.command_exp = differ && in.ConsumeBool() ? fuzz_command_exp(in, 15) : a.command_exp;
    c.limits = differ && in.ConsumeBool() ? fuzz_raw_limits(in) : a.limits;
    c.precision = differ && in.ConsumeBool() ? fuzz_precision(in) : a.precision;
    trace("made: status precision command_exp", static_cast<double>(made.design.status),
          static_cast<double>(a.precision), a.command_exp);
  } else {
    const adrc::Q15Scaling s = fuzz_q15_scaling(in);
    const auto l = fuzz_q15_limits(in, s.u_full_scale);
    trace("scaling y u", s.y_full_scale, s.u_full_scale);
    trace("limits", l.u_min, l.u_max, l.rate_per_s);
    const AdrcDesign d = fuzz_design(in, N);
    const double h = fuzz_sample_period(in, d);
    made.design = adrc::design_q15_pidf_exact<N>(d, adrc::Seconds{h}, s, l);
    const auto& q = made.design;
    trace("design ts g b0", d.settling_time_s, d.observer_factor, d.b0);
    trace("design order h status", d.order, h, static_cast<double>(q.status));
    trace("design precision command_exp", static_cast<double>(q.coefficients.precision), q.coefficients.command_exp);
    const Status e = expected_design_status(d, N, h);
    // design_q15_pidf_exact() makes only sets in the formats of their precision.
    if (q.status == Status::kOk) {
      ADRC_FUZZ_CHECK(e == Status::kOk);
      ADRC_FUZZ_CHECK(model::in_formats_of_its_precision(q, model::pidf_exact_status<N>));
    } else {
      ADRC_FUZZ_CHECK(e == Status::kOk || q.status == e);
    }
  }
  made.expected = model::pidf_exact_status<N>(made.design, controller_wide);
  return made;
}

template <int N, class Ctrl>
void check_same_q15(const Ctrl& c, const model::PidfExact<N>& m) {
  const auto& s = c.raw_state();
  const auto& l = m.law;
  ADRC_FUZZ_CHECK(s.x1 == l.x1);
  if constexpr (N == 2) ADRC_FUZZ_CHECK(s.x2 == l.x2);
  ADRC_FUZZ_CHECK(s.w == l.w);
  ADRC_FUZZ_CHECK(s.u_model == l.u_model);
  ADRC_FUZZ_CHECK(c.x1() == l.A.raw(l.x1));
  ADRC_FUZZ_CHECK(c.x2() == (N == 2 ? l.A.raw(l.x2) : 0));
  ADRC_FUZZ_CHECK(c.w() == l.A.raw(l.w));
  ADRC_FUZZ_CHECK(c.model_command() == l.u_model);
  // The PID coordinates.
  ADRC_FUZZ_CHECK(c.filtered_measurement() == l.yf());
  ADRC_FUZZ_CHECK(c.filtered_derivative() == l.yd());
  ADRC_FUZZ_CHECK(c.integral() == l.integral());
  ADRC_FUZZ_CHECK(c.feed() == l.feed());
  same_engine(c, m);
}

template <int N, Q15Precision P>
void run_q15(FuzzedDataProvider& in) {
  constexpr bool kWide = P == Q15Precision::kExtended;
  using Ctrl = Probe<adrc::Q15PidfExact<N, P>>;
  Ctrl c;
  model::PidfExact<N> m(kWide);
  const auto start = adrc::design_q15_pidf_exact<N>(nominal(N), adrc::Seconds{1e-3},
                                                    {adrc::YFullScale{2.0}, adrc::UFullScale{8.0}}, {-6.0, 6.0});
  ADRC_FUZZ_CHECK(c.configure(start) == Status::kOk);
  m.configure(start.coefficients);

  const auto same = [](const Ctrl& a, const model::PidfExact<N>& b) { check_same_q15<N>(a, b); };
  q15_op_take(Take::kConfigure, fuzz_q15_design<N>(in, kWide), c, m, same);
  while (in.remaining_bytes() > 0) {
    const int op = in.ConsumeIntegralInRange<int>(0, 19);
    if (op <= 9) {
      q15_op_step(in, op == 9, c, m, same);
    } else if (op == 10) {
      q15_op_set_manual(in, c, m, same);
    } else if (op == 11) {
      q15_op_set_automatic(c, m, same);
    } else if (op == 12) {
      q15_op_set_applied_command(in, c, m, same);
    } else if (op == 13) {
      q15_op_take(Take::kApply, fuzz_q15_design<N>(in, kWide), c, m, same);
    } else if (op == 14) {
      q15_op_take(Take::kRetune, fuzz_q15_design<N>(in, kWide), c, m, same);
    } else if (op == 15) {
      q15_op_set_limits(in, c, m, same);
    } else if (op == 16) {
      const std::int16_t y0 = fuzz_q15(in), u0 = fuzz_q15(in);
      trace("preset", y0, u0);
      c.preset(Q15::from_raw(y0), Q15::from_raw(u0));
      model::preset(m, y0, u0);
      same(c, m);
    } else if (op == 17) {
      q15_op_clear_saturation(c, m, same);
    } else {
      q15_op_take(Take::kConfigure, fuzz_q15_design<N>(in, kWide), c, m, same);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0: run_float<1>(in); break;
    case 1: run_float<2>(in); break;
    case 2: run_q15<1, Q15Precision::kStandard>(in); break;
    case 3: run_q15<2, Q15Precision::kStandard>(in); break;
    case 4: run_q15<1, Q15Precision::kExtended>(in); break;
    default: run_q15<2, Q15Precision::kExtended>(in); break;
  }
  return 0;
}
