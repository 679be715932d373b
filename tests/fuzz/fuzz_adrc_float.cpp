// fuzz_adrc_float: adrc::Adrc<float, 1> and <float, 2> under arbitrary
// configurations and input sequences (docs/reliability.md).
//
// Input: a selector (order), a configuration (refused ones must match the
// documented rules and leave the object unchanged), then operations: step,
// set_manual, set_automatic, retune, set_limits, set_applied_command,
// preset, clear_fault, interleaved.
// Checked after every operation:
// - the returned command equals applied_command() and lies in [u_min, u_max]
//   of the limits in force (so never NaN);
// - a non-finite r, y or u_ff leaves the state untouched, raises fault() and
//   returns the last command;
// - inside the sensible ranges (float_common.hpp) with finite inputs: the
//   command and the state are finite, no fault is raised, and a rate-limited
//   step moves by at most rate * h from a command inside the limits;
// - outside them, an overflow raises fault() and holds the command.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "adrc/adrc.hpp"
#include "float_common.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::OutputLimits;
using adrc::Status;
using namespace adrc::fuzz;

template <int N>
bool state_finite(const adrc::Adrc<float, N>& c) {
  for (float v : c.state()) {
    if (!std::isfinite(v)) return false;
  }
  return std::isfinite(c.applied_command());
}

template <int N>
void run(FuzzedDataProvider& in) {
  using Ctrl = adrc::Adrc<float, N>;
  Ctrl c;
  // A valid start, so that refused configurations are checked on a running controller.
  const AdrcDesign nominal = N == 1
                                 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                                 : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  double h = 1e-3;
  OutputLimits<float> limits{-2.0F, 2.0F};
  ADRC_FUZZ_CHECK(c.configure(nominal, adrc::Seconds{h}, limits) == Status::kOk);
  for (int k = 0; k < 3; ++k) (void)c.step(1.0F, 0.1F * static_cast<float>(k));
  bool envelope = true;  // every accepted configuration and input so far in the sensible ranges

  {
    const AdrcDesign d = fuzz_design(in, N);
    const double hd = fuzz_sample_period(in, d);
    const OutputLimits<float> l = fuzz_limits<float>(in);
    Status expected = expected_design_status(d, N, hd);  // the design first, then the limits
    if (expected == Status::kOk && adrc_overflows<float>(d, hd)) expected = Status::kCoefficientOverflow;
    if (expected == Status::kOk) expected = expected_limits_status(l);
    const Snapshot<Ctrl> before(c);
    const Status s = c.configure(d, adrc::Seconds{hd}, l);
    if (tracing()) {
      std::fprintf(stderr, "configure order %d ts %.17g g %.17g b0 %.17g h %.17g limits %.9g %.9g %.9g: %s\n", d.order,
                   d.settling_time_s, d.observer_factor, d.b0, hd, static_cast<double>(l.u_min),
                   static_cast<double>(l.u_max), static_cast<double>(l.rate_per_s), adrc::to_string(s));
    }
    ADRC_FUZZ_CHECK(s == expected);
    if (s == Status::kOk) {
      h = hd;
      limits = l;
      envelope = design_in_envelope(d, hd) && limits_in_envelope(l);
      ADRC_FUZZ_CHECK(c.applied_command() == clamp(0.0F, l) && !c.fault());
    } else {
      ADRC_FUZZ_CHECK(before.same_as(c));
    }
  }

  const double amplitude = std::pow(10.0, in.ConsumeIntegralInRange<int>(-3, 3));
  while (in.remaining_bytes() > 0) {
    const int op = in.ConsumeIntegralInRange<int>(0, 19);
    if (op <= 11) {  // step
      const float r = static_cast<float>(signal(in, amplitude));
      const float y = static_cast<float>(signal(in, amplitude));
      const float u_ff = in.ConsumeIntegralInRange<int>(0, 7) == 0 ? static_cast<float>(signal(in, amplitude)) : 0.0F;
      const bool finite = std::isfinite(r) && std::isfinite(y) && std::isfinite(u_ff);
      const bool manual = c.mode() == adrc::Mode::kManual;
      const auto state = c.state();
      const float last = c.applied_command();
      const bool fault_before = c.fault();
      const float u = c.step(r, y, u_ff);
      if (tracing()) {
        std::fprintf(stderr, "step r %.9g y %.9g u_ff %.9g -> %.9g state", static_cast<double>(r), static_cast<double>(y),
                     static_cast<double>(u_ff), static_cast<double>(u));
        for (float v : c.state()) std::fprintf(stderr, " %.9g", static_cast<double>(v));
        std::fprintf(stderr, "\n");
      }
      ADRC_FUZZ_CHECK(within(u, limits));
      ADRC_FUZZ_CHECK(u == c.applied_command());
      if (!finite) {
        ADRC_FUZZ_CHECK(c.fault());
        ADRC_FUZZ_CHECK(same_bits(c.state(), state));
        ADRC_FUZZ_CHECK(u == clamp(last, limits));
      } else {
        envelope = envelope && bounded(r) && bounded(y) && bounded(u_ff);
        if (envelope) ADRC_FUZZ_CHECK(c.fault() == fault_before);  // no overflow in the sensible ranges
        if (c.fault() && !fault_before) ADRC_FUZZ_CHECK(u == clamp(last, limits));  // overflow: held
        if (envelope && !manual) check_rate(u, last, limits, h);
        if (envelope) ADRC_FUZZ_CHECK(state_finite(c));
      }
    } else if (op == 12) {
      op_set_manual(in, c, limits, envelope, amplitude);
    } else if (op == 13) {
      trace("set_automatic");
      c.set_automatic();
    } else if (op == 14) {  // retune: same rules as configure, limits kept
      const AdrcDesign d = fuzz_design(in, N);
      const double hd = fuzz_sample_period(in, d);
      const Snapshot<Ctrl> before(c);
      const Status s = c.retune(d, adrc::Seconds{hd});
      trace("retune ts g b0", d.settling_time_s, d.observer_factor, d.b0);
      trace("retune order h", d.order, hd);
      Status expected = expected_design_status(d, N, hd);
      if (expected == Status::kOk && adrc_overflows<float>(d, hd)) expected = Status::kCoefficientOverflow;
      ADRC_FUZZ_CHECK(s == expected);
      if (s == Status::kOk) {
        h = hd;
        envelope = envelope && design_in_envelope(d, hd);
      } else {
        ADRC_FUZZ_CHECK(before.same_as(c));
      }
    } else if (op == 15) {
      op_set_limits(in, c, limits, envelope);
    } else if (op == 16) {
      op_set_applied_command(in, c, envelope, amplitude);
    } else if (op == 17) {
      const float y0 = static_cast<float>(signal(in, amplitude));
      const float u0 = static_cast<float>(signal(in, amplitude));
      const auto state = c.state();
      const float last = c.applied_command();
      trace("preset", static_cast<double>(y0), static_cast<double>(u0));
      c.preset(y0, u0);
      if (std::isfinite(y0) && std::isfinite(u0)) {
        ADRC_FUZZ_CHECK(c.state()[0] == y0 && c.applied_command() == u0);
        envelope = envelope && bounded(y0) && bounded(u0);
      } else {  // a bad preset is a bad input like any other
        ADRC_FUZZ_CHECK(c.fault() && same_bits(c.state(), state) && same_bits(c.applied_command(), last));
      }
    } else {
      op_clear_fault(c);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  if (in.ConsumeBool()) {
    run<1>(in);
  } else {
    run<2>(in);
  }
  return 0;
}
