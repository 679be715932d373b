// fuzz_pidf_float: adrc::Pidf<float, 1> and <float, 2> under arbitrary
// configurations (raw gains or an ADRC design, both anti-windup modes, both
// reference paths) and input sequences (docs/reliability.md).
//
// Checked as in fuzz_adrc_float: refusals match the documented rules and
// change nothing; every command lies in [u_min, u_max] and equals
// applied_command(); a bad sample leaves the state untouched; inside the
// sensible ranges the state stays finite, no fault is raised and the rate
// limit holds; outside them an overflow raises fault() and holds the command.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "adrc/pidf.hpp"
#include "float_common.hpp"

namespace {

using adrc::AdrcDesign;
using adrc::OutputLimits;
using adrc::PidfGains;
using adrc::PidfOptions;
using adrc::ReferencePath;
using adrc::Status;
using namespace adrc::fuzz;

// Sensible ranges of raw gains (inside them float must not overflow).
constexpr double kGainLo = 1e-3, kGainHi = 1e6;
constexpr double kBLo = 1e-2, kBHi = 10.0;
constexpr double kTfLo = 1e-4, kTfHi = 1e2;
constexpr double kDLo = 0.1, kDHi = 10.0;

PidfGains fuzz_gains(FuzzedDataProvider& in) {
  PidfGains g;
  g.kp = parameter(in, kGainLo, kGainHi);
  g.ki = parameter(in, kGainLo, kGainHi);
  g.kd = parameter(in, kGainLo, kGainHi);
  g.b = parameter(in, kBLo, kBHi);
  g.tf_s = parameter(in, kTfLo, kTfHi);
  g.d = parameter(in, kDLo, kDHi);
  return g;
}

bool gains_in_envelope(const PidfGains& g, double h) {
  const auto gain = [](double v) { return v == 0.0 || in_range(v, kGainLo, kGainHi); };
  return gain(g.kp) && gain(g.ki) && gain(g.kd) && in_range(g.b, 0.0, kBHi) && in_range(g.tf_s, kTfLo, kTfHi) &&
         in_range(g.d, kDLo, kDHi) && in_range(h, 1e-8, 1e2);
}

/// validate(PidfGains, order) as documented.
Status expected_gains_status(const PidfGains& g, int order) {
  if (!std::isfinite(g.kp) || !std::isfinite(g.ki) || !std::isfinite(g.kd) || !std::isfinite(g.b) || g.b < 0.0) {
    return Status::kInvalidGain;
  }
  const bool positive = g.kp > 0.0 || g.ki > 0.0 || g.kd > 0.0;
  const bool negative = g.kp < 0.0 || g.ki < 0.0 || g.kd < 0.0;
  if (positive && negative) return Status::kMixedGainSigns;
  if (!std::isfinite(g.tf_s) || g.tf_s <= 0.0) return Status::kInvalidFilter;
  if (order == 2 && (!std::isfinite(g.d) || g.d <= 0.0)) return Status::kInvalidFilter;
  if (order == 2 && !std::isfinite(1.0 / std::fmax(g.tf_s * g.tf_s, 1e-320))) return Status::kInvalidFilter;
  return Status::kOk;
}

/// Whether a coefficient of valid gains overflows float (or h rounds to 0).
template <int N>
bool pidf_overflows(const PidfGains& g, double h, const PidfOptions<float>& o) {
  bool bad = overflows<float>(h) || static_cast<float>(h) == 0.0F || overflows<float>(g.kp) ||
             overflows<float>(g.kp * (g.b - 1.0)) || overflows<float>(g.ki * h / 2.0) || overflows<float>(g.kd) ||
             overflows<float>(o.reference_gains.kpr) || overflows<float>(o.reference_gains.kdr) ||
             overflows<float>(o.reference_gains.kdr / g.tf_s);
  if (N == 1) {
    bad = bad || overflows<float>(-std::expm1(-h / g.tf_s));
  } else {
    const adrc::SecondOrderFilter f = adrc::discretize_second_order(g.tf_s, g.d, h);
    bad = bad || overflows<float>(f.ad[0][1]) || overflows<float>(f.ad[1][1]) || overflows<float>(f.bd[0]) ||
          overflows<float>(f.bd[1]);
  }
  return bad;
}

/// configure(PidfGains, h, options) as documented: gains, h, limits, the
/// reference path, then the coefficients in float.
template <int N>
Status expected_status(const PidfGains& g, double h, const PidfOptions<float>& o) {
  Status s = expected_gains_status(g, N);
  if (s == Status::kOk && (!std::isfinite(h) || h <= 0.0)) s = Status::kInvalidSamplePeriod;
  if (s == Status::kOk) s = expected_limits_status(o.limits);
  const bool exact = o.reference_path == ReferencePath::kExact;
  if (s == Status::kOk && exact && N == 2) s = Status::kExactReferenceNeedsOrder1;
  if (s == Status::kOk && exact &&
      !(std::isfinite(o.reference_gains.kpr) && std::isfinite(o.reference_gains.kdr))) {
    s = Status::kInvalidGain;
  }
  if (s == Status::kOk && pidf_overflows<N>(g, h, o)) s = Status::kCoefficientOverflow;
  return s;
}

template <int N>
bool state_finite(const adrc::Pidf<float, N>& c) {
  return std::isfinite(c.filtered_measurement()) && std::isfinite(c.filtered_derivative()) &&
         std::isfinite(c.integral()) && std::isfinite(c.applied_command());
}

template <int N>
struct StateCopy {
  explicit StateCopy(const adrc::Pidf<float, N>& c)
      : yf(c.filtered_measurement()), dyf(c.filtered_derivative()), integral(c.integral()) {}
  bool operator==(const StateCopy& o) const { return same_bits(yf, o.yf) && same_bits(dyf, o.dyf) && same_bits(integral, o.integral); }
  float yf, dyf, integral;
};

template <int N>
void run(FuzzedDataProvider& in) {
  using Ctrl = adrc::Pidf<float, N>;
  Ctrl c;
  const AdrcDesign nominal = N == 1
                                 ? AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}}
                                 : AdrcDesign{2, adrc::Seconds{5.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}};
  double h = 1e-3;
  PidfOptions<float> options;
  options.limits = {-2.0F, 2.0F};
  ADRC_FUZZ_CHECK(c.configure(nominal, adrc::Seconds{h}, options) == Status::kOk);
  for (int k = 0; k < 3; ++k) (void)c.step(1.0F, 0.1F * static_cast<float>(k));
  OutputLimits<float> limits = options.limits;
  PidfOptions<float> current = options;  // the reference path in force, for retune()
  bool envelope = true;

  {
    PidfOptions<float> o;
    o.limits = fuzz_limits<float>(in);
    o.anti_windup = static_cast<adrc::AntiWindup>(in.ConsumeIntegralInRange<int>(0, 2));  // kTracking, kClamping, kNone
    o.reference_path = in.ConsumeIntegralInRange<int>(0, 3) == 3 ? ReferencePath::kExact : ReferencePath::kSetpointWeight;
    const Snapshot<Ctrl> before(c);
    Status s = Status::kOk;
    Status expected = Status::kOk;
    bool in_envelope = false;
    PidfOptions<float> used = o;
    if (in.ConsumeBool()) {  // from an ADRC design, through the paper's equivalence
      const AdrcDesign d = fuzz_design(in, N);
      const double hd = fuzz_sample_period(in, d);
      expected = expected_design_status(d, N, hd, adrc::Family::kPidf);
      if (expected == Status::kOk) {
        if (used.reference_path == ReferencePath::kExact) used.reference_gains = adrc::exact_reference_path(d);
        expected = expected_status<N>(adrc::pidf_equivalent(d), hd, used);
      }
      s = c.configure(d, adrc::Seconds{hd}, o);
      h = hd;
      in_envelope = design_in_envelope(d, hd) && d.b0 > 0.0;
      trace("configure design ts g b0", d.settling_time_s, d.observer_factor, d.b0);
      trace("configure design order h", d.order, hd);
    } else {
      const PidfGains g = fuzz_gains(in);
      const double hg = parameter(in, 1e-6, 1.0);
      if (o.reference_path == ReferencePath::kExact) {
        o.reference_gains = {parameter(in, kGainLo, kGainHi, true), parameter(in, 1e-4, 1e2, true)};
      }
      used = o;
      expected = expected_status<N>(g, hg, o);
      s = c.configure(g, adrc::Seconds{hg}, o);
      h = hg;
      in_envelope = gains_in_envelope(g, hg) &&
                    (o.reference_path != ReferencePath::kExact ||
                     (in_range(o.reference_gains.kpr, 0.0, kGainHi) && in_range(o.reference_gains.kdr, 0.0, 1e2)));
      trace("configure gains kp ki kd", g.kp, g.ki, g.kd);
      trace("configure gains b tf d", g.b, g.tf_s, g.d);
      trace("configure h", hg);
    }
    trace("configure limits", static_cast<double>(o.limits.u_min), static_cast<double>(o.limits.u_max),
          static_cast<double>(o.limits.rate_per_s));
    trace(adrc::to_string(s));
    ADRC_FUZZ_CHECK(s == expected);
    if (s == Status::kOk) {
      limits = o.limits;
      current = used;
      envelope = in_envelope && limits_in_envelope(o.limits);
      ADRC_FUZZ_CHECK(c.applied_command() == clamp(0.0F, limits) && !c.fault());
    } else {
      ADRC_FUZZ_CHECK(before.same_as(c));
      h = 1e-3;
    }
  }

  const double amplitude = std::pow(10.0, in.ConsumeIntegralInRange<int>(-3, 3));
  while (in.remaining_bytes() > 0) {
    const int op = in.ConsumeIntegralInRange<int>(0, 18);
    if (op <= 11) {  // step
      const float r = static_cast<float>(signal(in, amplitude));
      const float y = static_cast<float>(signal(in, amplitude));
      const float u_ff = in.ConsumeIntegralInRange<int>(0, 7) == 7 ? static_cast<float>(signal(in, amplitude)) : 0.0F;
      const bool finite = std::isfinite(r) && std::isfinite(y) && std::isfinite(u_ff);
      const bool manual = c.mode() == adrc::Mode::kManual;
      const StateCopy<N> state(c);
      const float last = c.applied_command();
      const bool fault_before = c.fault();
      const float u = c.step(r, y, u_ff);
      if (tracing()) {
        std::fprintf(stderr, "step r %.9g y %.9g u_ff %.9g -> %.9g yf %.9g dyf %.9g I %.9g\n", static_cast<double>(r),
                     static_cast<double>(y), static_cast<double>(u_ff), static_cast<double>(u),
                     static_cast<double>(c.filtered_measurement()), static_cast<double>(c.filtered_derivative()),
                     static_cast<double>(c.integral()));
      }
      ADRC_FUZZ_CHECK(within(u, limits));
      ADRC_FUZZ_CHECK(u == c.applied_command());
      if (!finite) {
        ADRC_FUZZ_CHECK(c.fault());
        ADRC_FUZZ_CHECK(StateCopy<N>(c) == state);
        ADRC_FUZZ_CHECK(u == clamp(last, limits));
      } else {
        if (manual) ADRC_FUZZ_CHECK(u == clamp(last, limits));  // manual: the manual command, limited
        envelope = envelope && bounded(r) && bounded(y) && bounded(u_ff);
        if (envelope) {
          ADRC_FUZZ_CHECK(c.fault() == fault_before);
          ADRC_FUZZ_CHECK(state_finite(c));
        }
        if (c.fault() && !fault_before) ADRC_FUZZ_CHECK(u == clamp(last, limits));  // overflow: held
        if (envelope && !manual) check_rate(u, last, limits, h);
      }
    } else if (op == 12) {
      op_set_manual(in, c, limits, envelope, amplitude);
    } else if (op == 13) {
      trace("set_automatic");
      c.set_automatic();
    } else if (op == 14) {  // retune from raw gains or a design; the limits and the reference path stay
      const bool exact = current.reference_path == ReferencePath::kExact && N == 1;
      const Snapshot<Ctrl> before(c);
      Status s = Status::kOk;
      Status expected = Status::kOk;
      double hg = h;
      bool in_envelope = false;
      if (in.ConsumeBool()) {
        const PidfGains g = fuzz_gains(in);
        hg = in.ConsumeBool() ? h : parameter(in, 1e-6, 1.0);
        s = c.retune(g, adrc::Seconds{hg});
        trace("retune kp ki kd", g.kp, g.ki, g.kd);
        trace("retune b tf d", g.b, g.tf_s, g.d);
        trace("retune h", hg, 0.0, static_cast<double>(s));
        // The exact reference path's gains belong to a design: raw gains are refused first.
        expected = exact ? Status::kReferenceGainsRequired : expected_gains_status(g, N);
        if (expected == Status::kOk && (!std::isfinite(hg) || hg <= 0.0)) expected = Status::kInvalidSamplePeriod;
        if (expected == Status::kOk && pidf_overflows<N>(g, hg, PidfOptions<float>{})) {
          expected = Status::kCoefficientOverflow;
        }
        in_envelope = gains_in_envelope(g, hg);
      } else {
        const AdrcDesign d = fuzz_design(in, N);
        hg = in.ConsumeBool() ? h : fuzz_sample_period(in, d);
        s = c.retune(d, adrc::Seconds{hg});
        trace("retune design ts g b0", d.settling_time_s, d.observer_factor, d.b0);
        trace("retune design order h", d.order, hg, static_cast<double>(s));
        expected = expected_design_status(d, N, hg, adrc::Family::kPidf);
        if (expected == Status::kOk) {
          const PidfGains g = adrc::pidf_equivalent(d);
          PidfOptions<float> ref = current;
          ref.reference_gains = exact ? adrc::exact_reference_path(d) : adrc::ReferencePathGains{};
          expected = expected_gains_status(g, N);
          if (expected == Status::kOk && pidf_overflows<N>(g, hg, ref)) expected = Status::kCoefficientOverflow;
          if (expected == Status::kOk) current.reference_gains = ref.reference_gains;
          in_envelope = design_in_envelope(d, hg) && d.b0 > 0.0;
        }
      }
      ADRC_FUZZ_CHECK(s == expected);
      if (s == Status::kOk) {
        h = hg;
        envelope = envelope && in_envelope;
      } else {
        ADRC_FUZZ_CHECK(before.same_as(c));
      }
    } else if (op == 15) {
      op_set_limits(in, c, limits, envelope);
    } else if (op == 16) {
      op_set_applied_command(in, c, envelope, amplitude);
    } else {
      op_clear_fault(c);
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
