// tests/fuzz/q15_common.hpp: configurations and inputs for the Q15 fuzz
// targets: designs through design_q15_adrc/design_q15_pidf (arbitrary, so
// that refused ones are exercised too), coefficient sets made directly in the
// documented formats, and Q15 samples with the rails and long stuck runs.
#pragma once

#include <cstdint>

#include "adrc/fixed_point.hpp"
#include "adrc/q15_design.hpp"
#include "float_common.hpp"

namespace adrc::fuzz {

inline Q15Scaling fuzz_q15_scaling(FuzzedDataProvider& in) {
  return {adrc::YFullScale{parameter(in, 0.1, 100.0)}, adrc::UFullScale{parameter(in, 0.1, 100.0)}};
}

/// Limits in engineering units, mostly inside the command's full scale.
inline OutputLimits<double> fuzz_q15_limits(FuzzedDataProvider& in, double u_full_scale) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 0: return {};
    case 7: return fuzz_limits<double>(in);
    default: {
      OutputLimits<double> l;
      l.u_min = -u_full_scale * in.ConsumeProbability<double>() * 1.05;
      l.u_max = u_full_scale * in.ConsumeProbability<double>() * 1.05;
      if (in.ConsumeBool()) l.rate_per_s = u_full_scale * log_uniform(in, 1e-2, 1e5);
      return l;
    }
  }
}

/// A coefficient in its documented format: |mantissa| <= 32767, shift <= 62.
inline Coefficient fuzz_raw_coefficient(FuzzedDataProvider& in) {
  Coefficient c;
  c.mantissa = static_cast<std::int16_t>(in.ConsumeIntegralInRange<int>(-32767, 32767));
  c.shift = in.ConsumeIntegralInRange<std::uint8_t>(0, 62);
  return c;
}

/// Limits in a command format with frac_bits fractional bits, inside full scale.
inline Q15Limits fuzz_raw_limits(FuzzedDataProvider& in, int frac_bits) {
  const std::int32_t lsb = std::int32_t{1} << (frac_bits - 15);
  Q15Limits l;
  std::int32_t a = in.ConsumeIntegralInRange<std::int32_t>(INT16_MIN, INT16_MAX);
  std::int32_t b = in.ConsumeIntegralInRange<std::int32_t>(INT16_MIN, INT16_MAX);
  if (a > b) std::swap(a, b);
  if (a == b) {
    if (b < INT16_MAX) ++b;
    else --a;
  }
  l.u_min = a * lsb;
  l.u_max = b * lsb;
  l.max_step = in.ConsumeBool() ? 0 : in.ConsumeIntegralInRange<std::int32_t>(1, INT32_MAX);
  return l;
}

/// A design to offer a controller, and the status configure() must return.
template <typename Coefficients>
struct Made {
  Q15Design<Coefficients> design;
  Status expected = Status::kOk;
};

/// Which documented rule a made coefficient set breaks (kOk: none), so that
/// configure() must refuse it with that status.
enum class Broken { kNone, kShift, kMantissa, kExponent, kLimitsOrder, kLimitsRange, kStep };

inline Broken fuzz_broken(FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 3) != 3) return Broken::kNone;
  return static_cast<Broken>(in.ConsumeIntegralInRange<int>(1, 6));
}

inline Status broken_status(Broken b) {
  switch (b) {
    case Broken::kNone: return Status::kOk;
    case Broken::kShift:
    case Broken::kMantissa: return Status::kQ15CoefficientOverflow;
    case Broken::kExponent: return Status::kQ15StateOverflow;
    default: return Status::kInvalidLimits;
  }
}

/// Breaks `b` in a coefficient and in limits made by fuzz_raw_*.
inline void break_coefficient(FuzzedDataProvider& in, Broken b, Coefficient& c) {
  if (b == Broken::kShift) c.shift = in.ConsumeIntegralInRange<std::uint8_t>(63, 255);
  if (b == Broken::kMantissa) c.mantissa = INT16_MIN;
}
inline void break_limits(FuzzedDataProvider& in, Broken b, Q15Limits& l, int frac_bits) {
  if (b == Broken::kLimitsOrder) std::swap(l.u_min, l.u_max);
  if (b == Broken::kLimitsRange) {  // just outside [-1, 1) full scale (frac_bits <= 30)
    const std::int32_t full = std::int32_t{1} << frac_bits;
    if (in.ConsumeBool()) {
      l.u_max = full;
    } else {
      l.u_min = -full - 1;
    }
  }
  if (b == Broken::kStep) l.max_step = in.ConsumeIntegralInRange<std::int32_t>(INT32_MIN, -1);
}

/// A Q15 sample: anything, the rails more often.
inline std::int16_t fuzz_q15(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 5: return INT16_MIN;
    case 6: return INT16_MAX;
    case 7: return 0;
    default: return in.ConsumeIntegral<std::int16_t>();
  }
}

// ---- Operations every Q15 controller has, checked against its int64 model ----
// `same(c, m)` compares what the target can see of the controller and the model.

/// One tick, or (run) up to 4096 ticks with the same inputs: every output
/// equals the model's and lies in [u_min, u_max] of `l`, a command format
/// whose Q15 LSB is 2^lsb_shift.
template <typename Ctrl, typename Model, typename Same>
void q15_op_step(FuzzedDataProvider& in, bool run, Ctrl& c, Model& m, Same&& same, const Q15Limits& l,
                 int lsb_shift) {
  const std::int16_t r = fuzz_q15(in), y = fuzz_q15(in);
  const std::int16_t u_ff = in.ConsumeIntegralInRange<int>(0, 7) == 7 ? fuzz_q15(in) : std::int16_t{0};
  const int ticks = run ? in.ConsumeIntegralInRange<int>(1, 4096) : 1;
  trace("step r y u_ff", r, y, u_ff);
  if (ticks > 1) trace("ticks", ticks);
  for (int k = 0; k < ticks; ++k) {
    const Q15 u = c.step(Q15::from_raw(r), Q15::from_raw(y), Q15::from_raw(u_ff));
    ADRC_FUZZ_CHECK(u.raw() == m.step(r, y, u_ff));
    same(c, m);
    const std::int64_t scaled = std::int64_t{u.raw()} * (std::int64_t{1} << lsb_shift);
    ADRC_FUZZ_CHECK(scaled >= l.u_min && scaled <= l.u_max);
  }
}

template <typename Ctrl, typename Model, typename Same>
void q15_op_set_manual(FuzzedDataProvider& in, Ctrl& c, Model& m, Same&& same) {
  const std::int16_t u = fuzz_q15(in);
  trace("set_manual", u);
  c.set_manual(Q15::from_raw(u));
  m.set_manual(u);
  same(c, m);
}

template <typename Ctrl, typename Model>
void q15_op_set_automatic(Ctrl& c, Model& m) {
  trace("set_automatic");
  c.set_automatic();
  m.manual = false;
}

template <typename Ctrl, typename Model, typename Same>
void q15_op_set_applied_command(FuzzedDataProvider& in, Ctrl& c, Model& m, Same&& same) {
  const std::int16_t u = fuzz_q15(in);
  trace("set_applied_command", u);
  c.set_applied_command(Q15::from_raw(u));
  m.set_applied_command(u);
  same(c, m);
}

}  // namespace adrc::fuzz
