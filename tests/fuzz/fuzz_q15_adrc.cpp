// fuzz_q15_adrc: adrc::Q15Adrc<1> and <2> against the int64 re-implementation
// of tests/fuzz/q15_model.hpp (docs/fixed-point.md), under arbitrary designs
// (design_q15_adrc, or coefficient sets made directly: in the documented
// formats, or with one rule broken, which configure() and apply() must
// refuse with the documented status) and arbitrary input sequences: step (also runs of up to 4096 ticks
// with the inputs stuck, e.g. at the rails), set_manual, set_automatic,
// apply, set_applied_command, preset, interleaved.
//
// Checked after every operation: the controller's output and states (x1, x2,
// w, applied command) equal the model's bit for bit; a refused configure or
// apply changes nothing; every output lies in [u_min, u_max] (the limits
// are whole Q15 values). UBSan aborts on any
// undefined behaviour (e.g. a signed overflow) in the library or the model.
#include <cstddef>
#include <cstdint>

#include "adrc/q15_controllers.hpp"
#include "q15_common.hpp"
#include "q15_model.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::Coefficient;
using adrc::Q15;
using adrc::Status;
using namespace adrc::fuzz;

template <int N>
Made<adrc::Q15AdrcCoefficients<N>> fuzz_q15_design(FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 3) == 3) {  // made directly: in the documented formats, or one rule broken
    const Broken broken = fuzz_broken(in);
    Made<adrc::Q15AdrcCoefficients<N>> made;
    made.expected = broken_status(broken);
    auto& c = made.design.coefficients;
    c.a12 = fuzz_raw_coefficient(in);
    c.c1 = fuzz_raw_coefficient(in);
    c.c2 = fuzz_raw_coefficient(in);
    c.l1 = fuzz_raw_coefficient(in);
    c.l2 = fuzz_raw_coefficient(in);
    c.lw = fuzz_raw_coefficient(in);
    c.kr = fuzz_raw_coefficient(in);
    c.kv = fuzz_raw_coefficient(in);
    c.sigma_exp = in.ConsumeIntegral<std::uint8_t>();
    c.tau_exp = in.ConsumeIntegralInRange<std::uint8_t>(0, 12);
    // The format: c1 tau and c2 tau are coefficients (shift >= tau_exp).
    if (c.c1.shift < c.tau_exp) c.c1.shift = c.tau_exp;
    if (c.c2.shift < c.tau_exp) c.c2.shift = c.tau_exp;
    c.limits = fuzz_raw_limits(in, adrc::kStateFracBits);
    Coefficient* all[] = {&c.a12, &c.c1, &c.c2, &c.l1, &c.l2, &c.lw, &c.kr, &c.kv};
    break_coefficient(in, broken, *all[in.ConsumeIntegralInRange<std::size_t>(0, 7)]);
    if (broken == Broken::kExponent) c.tau_exp = in.ConsumeIntegralInRange<std::uint8_t>(13, 255);
    break_limits(in, broken, c.limits, adrc::kStateFracBits);
    trace("made coefficients, expected status", static_cast<double>(made.expected));
    return made;
  }
  const AdrcDesign d = fuzz_design(in, N);
  const double h = fuzz_sample_period(in, d);
  const adrc::Q15Scaling s = fuzz_q15_scaling(in);
  const auto l = fuzz_q15_limits(in, s.u_full_scale);
  const auto q = adrc::design_q15_adrc<N>(d, adrc::Seconds{h}, s, l);
  trace("design ts g b0", d.settling_time_s, d.observer_factor, d.b0);
  trace("design order h status", d.order, h, static_cast<double>(q.status));
  return {q, q.status};
}

template <int N>
void check_same(const adrc::Q15Adrc<N>& c, const model::Adrc<N>& m) {
  ADRC_FUZZ_CHECK(c.x1() == m.x1);
  if (N == 2) ADRC_FUZZ_CHECK(c.x2() == m.x2);
  ADRC_FUZZ_CHECK(c.w() == m.w);
  ADRC_FUZZ_CHECK(c.model_command() == m.um);
  ADRC_FUZZ_CHECK(c.saturated() == m.saturated);
  ADRC_FUZZ_CHECK(c.applied_command().raw() == m.out());
}

template <int N>
void run(FuzzedDataProvider& in) {
  using Ctrl = adrc::Q15Adrc<N>;
  Ctrl c;
  model::Adrc<N> m;
  const AdrcDesign nominal = N == 1
                                 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                                 : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  const auto start = adrc::design_q15_adrc<N>(nominal, adrc::Seconds{1e-3},
                                              {adrc::YFullScale{2.0}, adrc::UFullScale{8.0}}, {-6.0, 6.0});
  ADRC_FUZZ_CHECK(c.configure(start) == Status::kOk);
  m.configure(start.coefficients);

  const auto accept = [&](const Made<adrc::Q15AdrcCoefficients<N>>& made, bool is_retune) {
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
    check_same(c, m);
  };
  accept(fuzz_q15_design<N>(in), false);

  const auto same = [](const Ctrl& a, const model::Adrc<N>& b) { check_same(a, b); };
  while (in.remaining_bytes() > 0) {
    const int op = in.ConsumeIntegralInRange<int>(0, 15);
    if (op <= 9) {  // one tick, or a run of ticks with the same inputs
      q15_op_step(in, op == 9, c, m, same, c.coefficients().limits, adrc::kStateFracBits - 15);
    } else if (op == 10) {
      q15_op_set_manual(in, c, m, same);
    } else if (op == 11) {
      q15_op_set_automatic(c, m);
    } else if (op == 12) {
      trace("retune");
      accept(fuzz_q15_design<N>(in), true);
    } else if (op == 13) {
      q15_op_set_applied_command(in, c, m, same);
    } else if (op == 14) {
      const std::int16_t y0 = fuzz_q15(in), u0 = fuzz_q15(in);
      trace("preset", y0, u0);
      c.preset(Q15::from_raw(y0), Q15::from_raw(u0));
      m.preset(y0, u0);
      check_same(c, m);
    } else {  // a new configuration while running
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
