// fuzz_q15_pidf: adrc::Q15Pidf<1> and <2> against the int64 re-implementation
// of tests/fuzz/q15_model.hpp (docs/fixed-point.md), under arbitrary designs
// (design_q15_pidf from raw gains or from an ADRC design, both anti-windup
// modes, or coefficient sets made directly: in the documented formats, or
// with one rule broken, which must be refused with its status) and
// arbitrary input sequences: step (also runs of up to 4096 ticks with the
// inputs stuck), set_manual, set_automatic, retune, set_applied_command.
//
// Checked after every operation: output, filtered measurement, integrator and
// applied command equal the model's bit for bit; a refused configure or
// retune changes nothing; every output lies in [u_min, u_max].
#include <cstddef>
#include <cstdint>

#include "adrc/q15_controllers.hpp"
#include "q15_common.hpp"
#include "q15_model.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Coefficient;
using adrc::PidfGains;
using adrc::Q15;
using adrc::Status;
using namespace adrc::fuzz;

template <int N>
Made<adrc::Q15PidfCoefficients<N>> fuzz_q15_design(FuzzedDataProvider& in) {
  const int kind = in.ConsumeIntegralInRange<int>(0, 3);
  const auto anti_windup = static_cast<adrc::AntiWindup>(in.ConsumeIntegralInRange<int>(0, 2));  // kTracking, kClamping, kNone
  if (kind == 3) {  // made directly: in the documented formats, or one rule broken
    const Broken broken = fuzz_broken(in);
    Made<adrc::Q15PidfCoefficients<N>> made;
    made.expected = broken_status(broken);
    auto& c = made.design.coefficients;
    c.fb = fuzz_raw_coefficient(in);
    c.a01 = fuzz_raw_coefficient(in);
    c.a11m1 = fuzz_raw_coefficient(in);
    c.b1 = fuzz_raw_coefficient(in);
    c.kih = fuzz_raw_coefficient(in);
    c.kpb = fuzz_raw_coefficient(in);
    c.kp = fuzz_raw_coefficient(in);
    c.kv = fuzz_raw_coefficient(in);
    c.sigma_exp = in.ConsumeIntegral<std::uint8_t>();
    c.command_exp = in.ConsumeIntegralInRange<std::uint8_t>(0, 13);
    c.anti_windup = anti_windup;
    c.track = fuzz_raw_coefficient(in);
    c.limits = fuzz_raw_limits(in, adrc::kStateFracBits - c.command_exp);
    Coefficient* all[] = {&c.fb, &c.a01, &c.a11m1, &c.b1, &c.kih, &c.kpb, &c.kp, &c.kv};
    break_coefficient(in, broken, *all[in.ConsumeIntegralInRange<std::size_t>(0, 7)]);
    break_limits(in, broken, c.limits, adrc::kStateFracBits - c.command_exp);
    if (broken == Broken::kExponent) c.command_exp = in.ConsumeIntegralInRange<std::uint8_t>(14, 255);
    trace("made coefficients, expected status", static_cast<double>(made.expected));
    return made;
  }
  const adrc::Q15Scaling s = fuzz_q15_scaling(in);
  const auto l = fuzz_q15_limits(in, s.u_full_scale);
  if (kind == 2) {  // raw gains
    PidfGains g;
    g.kp = parameter(in, 1e-2, 1e2);
    g.ki = parameter(in, 1e-2, 1e3);
    g.kd = N == 2 ? parameter(in, 1e-4, 1.0) : 0.0;
    g.b = parameter(in, 1e-2, 2.0);
    g.tf_s = parameter(in, 1e-3, 1.0);
    g.d = N == 2 ? parameter(in, 0.3, 3.0) : 0.0;
    const double h = parameter(in, 1e-5, 1e-2);
    const auto q = adrc::design_q15_pidf<N>(g, adrc::Seconds{h}, s, l, anti_windup);
    trace("gains kp ki kd", g.kp, g.ki, g.kd);
    trace("gains b tf d", g.b, g.tf_s, g.d);
    trace("h status", h, static_cast<double>(q.status));
    return {q, q.status};
  }
  const AdrcDesign d = fuzz_design(in, N);
  const double h = fuzz_sample_period(in, d);
  const auto q = adrc::design_q15_pidf<N>(d, adrc::Seconds{h}, s, l, anti_windup);
  trace("design ts g b0", d.settling_time_s, d.observer_factor, d.b0);
  trace("design order h status", d.order, h, static_cast<double>(q.status));
  return {q, q.status};
}

template <int N>
void check_same(const adrc::Q15Pidf<N>& c, const model::Pidf<N>& m) {
  ADRC_FUZZ_CHECK(c.filtered_measurement() == m.yf);
  ADRC_FUZZ_CHECK(c.integral() == m.integral);
  ADRC_FUZZ_CHECK(c.saturated() == m.saturated);
  ADRC_FUZZ_CHECK(c.applied_command().raw() == m.out());
}

template <int N>
void run(FuzzedDataProvider& in) {
  using Ctrl = adrc::Q15Pidf<N>;
  Ctrl c;
  model::Pidf<N> m;
  const AdrcDesign nominal = N == 1
                                 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                                 : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const auto start = adrc::design_q15_pidf<N>(nominal, adrc::Seconds{1e-3},
                                              {adrc::YFullScale{2.0}, adrc::UFullScale{8.0}}, {-6.0, 6.0});
  ADRC_FUZZ_CHECK(c.configure(start) == Status::kOk);
  m.configure(start.coefficients);
  adrc::Q15Limits limits = start.coefficients.limits;
  int command_exp = start.coefficients.command_exp;

  const auto accept = [&](const Made<adrc::Q15PidfCoefficients<N>>& made, bool is_retune) {
    const auto& q = made.design;
    const Snapshot<Ctrl> before(c);
    const Status s = is_retune ? c.apply(q) : c.configure(q);  // apply(): the set with its limits, as the model
    ADRC_FUZZ_CHECK(s == made.expected);
    if (s != Status::kOk) {
      ADRC_FUZZ_CHECK(before.same_as(c));
      return;
    }
    if (is_retune) {
      m.retune(q.coefficients);
    } else {
      m.configure(q.coefficients);
    }
    limits = q.coefficients.limits;
    command_exp = q.coefficients.command_exp;
    check_same(c, m);
  };
  accept(fuzz_q15_design<N>(in), false);

  const auto same = [](const Ctrl& a, const model::Pidf<N>& b) { check_same(a, b); };
  while (in.remaining_bytes() > 0) {
    const int op = in.ConsumeIntegralInRange<int>(0, 14);
    if (op <= 9) {
      q15_op_step(in, op == 9, c, m, same, limits, adrc::kStateFracBits - 15 - command_exp);
    } else if (op == 10) {
      q15_op_set_manual(in, c, m, same);
    } else if (op == 11) {
      q15_op_set_automatic(c, m);
    } else if (op == 12) {
      trace("retune");
      accept(fuzz_q15_design<N>(in), true);
    } else if (op == 13) {
      q15_op_set_applied_command(in, c, m, same);
    } else {
      trace("configure");
      accept(fuzz_q15_design<N>(in), false);
    }
  }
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
