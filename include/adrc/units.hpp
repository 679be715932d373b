// adrc/units.hpp: the named quantities a configuration is made of.
//
// Every number a user chooses when configuring a controller has a type of
// its own, so that a mistake in the order of the arguments, a bare double
// where a duration is expected, or a rate given per tick where it is per
// second, does not compile (docs/controllers.md, "Named quantities";
// tests/core/compile_checks/named_quantities.cpp proves it):
//
//   Seconds         a duration: settling time, sample period, tracking time
//   ObserverFactor  g, the observer's poles g times faster than the loop's
//   InputGain       b0 of the model y^(n) = f + b0 u
//   PerSecond       a rate limit, units of u per second
//   YFullScale      the Q15 full scale of y and r, engineering units
//   UFullScale      the Q15 full scale of u, engineering units
//
// Each has an explicit constexpr constructor from double and value() to read
// it back; none converts to double or to another of them implicitly. They
// hold one double, are trivially copyable and literal types (usable in
// constexpr designs), and carry no checks: validate() and the design
// functions refuse out-of-range values as before. Durations have literals in
// adrc::literals: 1_ms, 0.5_s, 50_us (integer and floating forms). No other
// header is needed (the IEEE 754 guard every public header starts with
// aside); no allocation, any context.
#pragma once

#include "adrc/internal/ieee754_required.hpp"  // first: stops -ffast-math builds

namespace adrc {

/// A duration, seconds. Any finite or non-finite value may be held; the
/// functions that take one state its valid range (sample period: > 0).
class Seconds {
 public:
  /// Zero seconds (a placeholder: no configuration accepts a zero sample period).
  constexpr Seconds() = default;
  /// `seconds` seconds.
  explicit constexpr Seconds(double seconds) : value_(seconds) {}
  /// The duration in seconds.
  [[nodiscard]] constexpr double value() const { return value_; }

 private:
  double value_ = 0.0;
};

/// The observer factor g of bandwidth tuning: wo = g wc (> 0; 3 to 10 usual).
class ObserverFactor {
 public:
  explicit constexpr ObserverFactor(double g) : value_(g) {}
  /// g, dimensionless.
  [[nodiscard]] constexpr double value() const { return value_; }

 private:
  double value_;
};

/// The input gain b0 of the model y^(n) = f + b0 u, units of y per second^n
/// per unit of u (non-zero; negative for a reverse-acting plant).
class InputGain {
 public:
  explicit constexpr InputGain(double b0) : value_(b0) {}
  /// b0.
  [[nodiscard]] constexpr double value() const { return value_; }

 private:
  double value_;
};

/// A rate, units of u per second (a rate limit: > 0, infinity for none).
/// Never per tick: the design functions multiply it by the sample period.
class PerSecond {
 public:
  explicit constexpr PerSecond(double per_second) : value_(per_second) {}
  /// The rate, units per second.
  [[nodiscard]] constexpr double value() const { return value_; }

 private:
  double value_;
};

/// The full scale of the measurement and the reference of a Q15 controller:
/// Q15 value 1.0 is this many engineering units of y (> 0).
class YFullScale {
 public:
  explicit constexpr YFullScale(double units_of_y) : value_(units_of_y) {}
  /// The full scale, units of y.
  [[nodiscard]] constexpr double value() const { return value_; }

 private:
  double value_;
};

/// The full scale of the command of a Q15 controller: Q15 value 1.0 is this
/// many engineering units of u (> 0).
class UFullScale {
 public:
  explicit constexpr UFullScale(double units_of_u) : value_(units_of_u) {}
  /// The full scale, units of u.
  [[nodiscard]] constexpr double value() const { return value_; }

 private:
  double value_;
};

/// Duration literals: `using namespace adrc::literals;` then 1_ms, 0.5_s,
/// 50_us. The integer forms are exact to the double: n_ms is n / 1000.0 and
/// n_us is n / 1e6, correctly rounded (1_ms == Seconds{0.001}, 50_us ==
/// Seconds{50e-6}); the floating forms round the literal to double first,
/// then divide (within an ulp of the decimal value).
namespace literals {

[[nodiscard]] constexpr Seconds operator""_s(long double seconds) {
  return Seconds{static_cast<double>(seconds)};
}
[[nodiscard]] constexpr Seconds operator""_s(unsigned long long seconds) {
  return Seconds{static_cast<double>(seconds)};
}
[[nodiscard]] constexpr Seconds operator""_ms(long double milliseconds) {
  return Seconds{static_cast<double>(milliseconds) / 1e3};
}
[[nodiscard]] constexpr Seconds operator""_ms(unsigned long long milliseconds) {
  return Seconds{static_cast<double>(milliseconds) / 1e3};
}
[[nodiscard]] constexpr Seconds operator""_us(long double microseconds) {
  return Seconds{static_cast<double>(microseconds) / 1e6};
}
[[nodiscard]] constexpr Seconds operator""_us(unsigned long long microseconds) {
  return Seconds{static_cast<double>(microseconds) / 1e6};
}

}  // namespace literals
}  // namespace adrc
