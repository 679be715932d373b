// tests/fuzz/fuzz_common.hpp: what every libFuzzer target of adrc shares:
// turning fuzz bytes into numbers that reach both the refused and the
// accepted configurations, and a check that aborts (libFuzzer then saves the
// input as a crash).
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace adrc::fuzz {

/// Aborts with a message; libFuzzer reports the input that got here.
[[noreturn]] inline void fail(const char* file, int line, const char* what) {
  std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", file, line, what);
  std::abort();
}

#define ADRC_FUZZ_CHECK(cond)                                   \
  do {                                                          \
    if (!(cond)) ::adrc::fuzz::fail(__FILE__, __LINE__, #cond); \
  } while (false)

/// ADRC_FUZZ_TRACE=1 in the environment: the targets print what they do
/// (for reading a crash input).
inline bool tracing() {
  static const bool on = std::getenv("ADRC_FUZZ_TRACE") != nullptr;
  return on;
}

/// Prints one operation and up to three arguments when tracing.
inline void trace(const char* what, double a = 0.0, double b = 0.0, double c = 0.0) {
  if (tracing()) std::fprintf(stderr, "%s %.17g %.17g %.17g\n", what, a, b, c);
}

/// Any bit pattern: NaN, infinities, subnormals, signed zeros, huge values.
inline double raw_double(FuzzedDataProvider& in) {
  const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
  double d = 0.0;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

/// The values at the edges of every validity rule.
inline double special_double(FuzzedDataProvider& in) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kValues[] = {0.0,
                                       -0.0,
                                       1.0,
                                       -1.0,
                                       kInf,
                                       -kInf,
                                       std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::denorm_min(),
                                       -std::numeric_limits<double>::denorm_min(),
                                       std::numeric_limits<double>::min(),
                                       std::numeric_limits<double>::max(),
                                       -std::numeric_limits<double>::max(),
                                       static_cast<double>(std::numeric_limits<float>::max()),
                                       static_cast<double>(std::numeric_limits<float>::min()),
                                       1e-300,
                                       1e300,
                                       0.75,
                                       10.0,
                                       32767.0,
                                       1.0 / 32768.0};
  return kValues[in.ConsumeIntegralInRange<std::size_t>(0, sizeof kValues / sizeof kValues[0] - 1)];
}

/// x in [lo, hi] (lo > 0), spread evenly over the decades.
inline double log_uniform(FuzzedDataProvider& in, double lo, double hi) {
  const double t = in.ConsumeProbability<double>();
  return lo * std::pow(hi / lo, t);
}

/// A configuration parameter: mostly in the sensible range [lo, hi] (with
/// the sign chosen by the input when `signed_value`), sometimes a value at a
/// rule's edge, sometimes any bit pattern. (FuzzedDataProvider returns 0
/// once the input is used up: selector 0 is the common case everywhere.)
inline double parameter(FuzzedDataProvider& in, double lo, double hi, bool signed_value = false) {
  switch (in.ConsumeIntegralInRange<int>(0, 7)) {
    case 6: return special_double(in);
    case 7: return raw_double(in);
    default: {
      const double v = log_uniform(in, lo, hi);
      return signed_value && in.ConsumeBool() ? -v : v;
    }
  }
}

/// True when x lies in [lo, hi] in magnitude (the sensible range of parameter()).
inline bool in_range(double x, double lo, double hi) {
  const double a = std::fabs(x);
  return a >= lo && a <= hi;
}

/// A signal sample of magnitude up to `amplitude`, sometimes a non-finite or
/// huge value (the bad inputs the controllers must survive).
inline double signal(FuzzedDataProvider& in, double amplitude) {
  switch (in.ConsumeIntegralInRange<int>(0, 31)) {
    case 29: return in.ConsumeBool() ? amplitude : -amplitude;  // the rails
    case 30: return special_double(in);
    case 31: return raw_double(in);
    default: return amplitude * (2.0 * in.ConsumeProbability<double>() - 1.0);
  }
}

}  // namespace adrc::fuzz
