// tests/fuzz/float_common.hpp: configurations and the documented validity
// rules of the floating-point controllers, shared by fuzz_adrc_float and
// fuzz_pidf_float.
#pragma once

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "adrc/limits.hpp"
#include "adrc/mode.hpp"
#include "adrc/status.hpp"
#include "adrc/tuning.hpp"
#include "fuzz_common.hpp"

namespace adrc::fuzz {

/// The sensible ranges of parameter(); inside them (and for signals up to
/// kMaxSignal) a float controller must never produce inf or NaN.
inline constexpr double kTsLo = 1e-3, kTsHi = 1e3;      // settling time, s
inline constexpr double kGLo = 0.5, kGHi = 100.0;       // observer factor
inline constexpr double kB0Lo = 1e-3, kB0Hi = 1e3;      // |b0|
inline constexpr double kLimitLo = 1e-3, kLimitHi = 1e3;
inline constexpr double kRateLo = 1e-3, kRateHi = 1e6;  // per s
inline constexpr double kMaxSignal = 1e3;

/// An ADRC design, sometimes of the wrong order.
inline AdrcDesign fuzz_design(FuzzedDataProvider& in, int order) {
  AdrcDesign d;
  switch (in.ConsumeIntegralInRange<int>(0, 15)) {
    case 14: d.order = 3 - order; break;
    case 15: d.order = in.ConsumeIntegral<int>(); break;
    default: d.order = order; break;
  }
  d.settling_time_s = parameter(in, kTsLo, kTsHi);
  d.observer_factor = parameter(in, kGLo, kGHi);
  d.b0 = parameter(in, kB0Lo, kB0Hi, true);
  return d;
}

/// A sample period: mostly a fraction (1e-4 .. 1.25) of the largest one the
/// design allows, so that both sides of the bound are reached; sometimes any value.
inline double fuzz_sample_period(FuzzedDataProvider& in, const AdrcDesign& d) {
  // Only where the bound is a positive finite number (no division by zero here).
  const bool usable = in_range(d.settling_time_s, 1e-200, 1e200) && d.settling_time_s > 0.0 &&
                      in_range(d.observer_factor, 1e-100, 1e100) && d.observer_factor > 0.0;
  if (!usable || in.ConsumeIntegralInRange<int>(0, 7) == 7) return parameter(in, 1e-6, 1.0);
  const double wc = (d.order == 2 ? 6.0 : 4.0) / d.settling_time_s;
  const double bound = std::fmin(max_wc_h(d.order, d.observer_factor) / wc, kMaxWoH / (d.observer_factor * wc));
  return bound * log_uniform(in, 1e-4, 1.25);
}

template <typename T>
T fuzz_limit(FuzzedDataProvider& in, double sign) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 4: return static_cast<T>(sign * std::numeric_limits<double>::infinity());
    case 5: return static_cast<T>(-sign * log_uniform(in, kLimitLo, kLimitHi));  // wrong side
    case 6: return static_cast<T>(special_double(in));
    case 7: return static_cast<T>(raw_double(in));
    default: return static_cast<T>(sign * log_uniform(in, kLimitLo, kLimitHi));
  }
}

template <typename T>
OutputLimits<T> fuzz_limits(FuzzedDataProvider& in) {
  OutputLimits<T> l;
  l.u_min = fuzz_limit<T>(in, -1.0);
  l.u_max = fuzz_limit<T>(in, 1.0);
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: l.rate_per_s = std::numeric_limits<T>::infinity(); break;
    case 1: l.rate_per_s = static_cast<T>(log_uniform(in, kRateLo, kRateHi)); break;
    default: l.rate_per_s = static_cast<T>(parameter(in, kRateLo, kRateHi, true)); break;
  }
  return l;
}

/// The rules of docs/reliability.md, written out independently of the library.
inline Status expected_design_status(const AdrcDesign& d, int order) {
  if (d.order != 1 && d.order != 2) return Status::kInvalidOrder;
  if (d.order != order) return Status::kOrderMismatch;
  if (!std::isfinite(d.settling_time_s) || d.settling_time_s <= 0.0) return Status::kInvalidSettlingTime;
  if (!std::isfinite(d.observer_factor) || d.observer_factor <= 0.0) return Status::kInvalidObserverFactor;
  if (!std::isfinite(d.b0) || d.b0 == 0.0 || !std::isfinite(1.0 / d.b0)) return Status::kInvalidB0;
  const double wc = (order == 2 ? 6.0 : 4.0) / d.settling_time_s;
  if (!std::isfinite(wc * wc)) return Status::kInvalidSettlingTime;  // the gains must be finite
  const double wo = d.observer_factor * wc;
  if (!std::isfinite(wo * wo * wo)) return Status::kInvalidObserverFactor;
  return Status::kOk;
}

/// The bound on h: the margin table's wc h (adrc::max_wc_h, which the
/// test sim_sample_period_margins_test checks against the loop's margins;
/// a table cannot be written out twice) and wo h <= 10. `family` is the
/// controller's (adrc::Pidf checks Family::kPidf once pidf.hpp passes it).
inline Status expected_design_status(const AdrcDesign& d, int order, double h, Family family = Family::kAdrc) {
  const Status s = expected_design_status(d, order);
  if (s != Status::kOk) return s;
  if (!std::isfinite(h) || h <= 0.0) return Status::kInvalidSamplePeriod;
  const double wc = (order == 2 ? 6.0 : 4.0) / d.settling_time_s;
  const double h_max = std::fmin(max_wc_h(order, d.observer_factor, family) / wc, kMaxWoH / (d.observer_factor * wc));
  if (h > h_max) return Status::kSamplePeriodTooLarge;
  return Status::kOk;
}

template <typename T>
Status expected_limits_status(const OutputLimits<T>& l) {
  const double lo = static_cast<double>(l.u_min), hi = static_cast<double>(l.u_max);
  if (std::isnan(lo) || std::isnan(hi) || !(lo < hi)) return Status::kInvalidLimits;
  if (lo == std::numeric_limits<double>::infinity() || hi == -std::numeric_limits<double>::infinity()) {
    return Status::kInvalidLimits;
  }
  const double rate = static_cast<double>(l.rate_per_s);
  if (std::isnan(rate) || rate <= 0.0) return Status::kInvalidRateLimit;
  return Status::kOk;
}

/// True when x converted to T is infinite or NaN.
template <typename T>
bool overflows(double x) {
  return !std::isfinite(static_cast<T>(x));
}

/// Whether a valid ADRC design has a coefficient that T cannot hold (the
/// controllers refuse it with kCoefficientOverflow), computed independently.
template <typename T>
bool adrc_overflows(const AdrcDesign& d, double h) {
  const bool o2 = d.order == 2;
  const double wc = (o2 ? 6.0 : 4.0) / d.settling_time_s;
  const double kp = o2 ? wc * wc : wc;
  const double kd = o2 ? 2.0 * wc : 0.0;
  bool bad = overflows<T>(h) || static_cast<T>(h) == T(0) || overflows<T>(d.b0) || static_cast<T>(d.b0) == T(0) || overflows<T>(1.0 / d.b0) ||
             overflows<T>(kp / d.b0) || overflows<T>(kd / d.b0) || overflows<T>(d.b0 * h);
  // The observer's coefficients as the runtime holds them (docs/controllers.md,
  // "Keeping the digits"): beta^n (never overflows), the gain of y' as it is,
  // the gain of the disturbance w = f / b0 divided by b0.
  const auto l = discrete_observer(d, h).observer_gains;
  if (o2) bad = bad || overflows<T>(d.b0 * h * h / 2.0) || overflows<T>(l[1]) || overflows<T>(l[2] / d.b0);
  else bad = bad || overflows<T>(l[1] / d.b0);
  return bad;
}

/// Inside the sensible ranges, where float must not overflow.
inline bool design_in_envelope(const AdrcDesign& d, double h) {
  return in_range(d.settling_time_s, kTsLo, kTsHi) && in_range(d.observer_factor, kGLo, kGHi) &&
         in_range(d.b0, kB0Lo, kB0Hi) && h >= 1e-8;
}

template <typename T>
bool limits_in_envelope(const OutputLimits<T>& l) {
  const auto ok = [](T v) { return std::isinf(v) || in_range(static_cast<double>(v), 0.0, kLimitHi); };
  return ok(l.u_min) && ok(l.u_max) &&
         (std::isinf(l.rate_per_s) || in_range(static_cast<double>(l.rate_per_s), kRateLo, kRateHi));
}

/// The object's bytes, to prove that a refused call changed nothing.
template <typename C>
struct Snapshot {
  static_assert(std::is_trivially_copyable_v<C>);
  explicit Snapshot(const C& c) { std::memcpy(bytes, &c, sizeof(C)); }
  [[nodiscard]] bool same_as(const C& c) const { return std::memcmp(bytes, &c, sizeof(C)) == 0; }
  unsigned char bytes[sizeof(C)];
};

/// |x| <= kMaxSignal.
template <typename T>
bool bounded(T x) {
  return std::fabs(static_cast<double>(x)) <= kMaxSignal;
}

/// Bit-for-bit equality (NaN equals itself).
template <typename V>
bool same_bits(const V& a, const V& b) {
  return std::memcmp(&a, &b, sizeof(V)) == 0;
}

template <typename T>
T clamp(T u, const OutputLimits<T>& l) {
  return u < l.u_min ? l.u_min : (u > l.u_max ? l.u_max : u);
}

template <typename T>
bool within(T u, const OutputLimits<T>& l) {
  return u >= l.u_min && u <= l.u_max;  // false for NaN
}

// ---- Operations every floating-point controller has, with their checks ------
// `limits` and `envelope` are the fuzz target's record of the limits in force
// and of whether everything so far lay in the sensible ranges.

/// set_manual(u): finite u goes to manual mode with the command u, limited;
/// a non-finite one raises fault() and changes no command.
template <typename Ctrl>
void op_set_manual(FuzzedDataProvider& in, Ctrl& c, const OutputLimits<float>& limits, bool& envelope,
                   double amplitude) {
  const float u = static_cast<float>(signal(in, amplitude));
  trace("set_manual", static_cast<double>(u));
  const float last = c.applied_command();
  c.set_manual(u);
  if (std::isfinite(u)) {
    ADRC_FUZZ_CHECK(c.mode() == adrc::Mode::kManual && c.applied_command() == clamp(u, limits));
  } else {
    ADRC_FUZZ_CHECK(c.fault() && same_bits(c.applied_command(), last));
  }
  envelope = envelope && (!std::isfinite(u) || bounded(u));
}

/// set_limits(l): the documented status; a refusal changes no byte.
template <typename Ctrl>
void op_set_limits(FuzzedDataProvider& in, Ctrl& c, OutputLimits<float>& limits, bool& envelope) {
  const OutputLimits<float> l = fuzz_limits<float>(in);
  const Snapshot<Ctrl> before(c);
  const Status s = c.set_limits(l);
  trace("set_limits", static_cast<double>(l.u_min), static_cast<double>(l.u_max), static_cast<double>(l.rate_per_s));
  ADRC_FUZZ_CHECK(s == expected_limits_status(l));
  if (s == Status::kOk) {
    limits = l;
    envelope = envelope && limits_in_envelope(l);
  } else {
    ADRC_FUZZ_CHECK(before.same_as(c));
  }
}

/// set_applied_command(u): a finite u is recorded as it is; a non-finite one
/// raises fault() and changes nothing.
template <typename Ctrl>
void op_set_applied_command(FuzzedDataProvider& in, Ctrl& c, bool& envelope, double amplitude) {
  const float u = static_cast<float>(signal(in, amplitude));
  trace("set_applied_command", static_cast<double>(u));
  const float last = c.applied_command();
  c.set_applied_command(u);
  if (std::isfinite(u)) {
    ADRC_FUZZ_CHECK(c.applied_command() == u);
    envelope = envelope && bounded(u);
  } else {
    ADRC_FUZZ_CHECK(c.fault() && same_bits(c.applied_command(), last));
  }
}

template <typename Ctrl>
void op_clear_fault(Ctrl& c) {
  trace("clear_fault");
  c.clear_fault();
  ADRC_FUZZ_CHECK(!c.fault());
}

/// An automatic step from a command inside the limits moves by at most rate h
/// (float's rounding of rate h and of the sum allowed).
inline void check_rate(float u, float last, const OutputLimits<float>& limits, double h) {
  if (!std::isfinite(limits.rate_per_s) || !within(last, limits)) return;
  const double max_step = static_cast<double>(static_cast<float>(static_cast<double>(limits.rate_per_s) * h));
  ADRC_FUZZ_CHECK(std::fabs(static_cast<double>(u) - static_cast<double>(last)) <=
                  max_step * (1.0 + 1e-6) + 1e-6 * std::fabs(static_cast<double>(last)));
}

}  // namespace adrc::fuzz
