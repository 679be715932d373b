// Checks for the target tests: count failures, report through semihosting,
// and turn the result into the image's exit status (0 = all passed).
#pragma once

#include <cstdint>
#include <cstring>

#include "adrc/board/semihosting.hpp"

namespace adrc::target_test {

namespace sh = adrc::board::semihosting;

inline int g_checks = 0;
inline int g_failures = 0;

/// Writes v as d.ddddddddddddddddde[+-]xx (17 significant digits, for the
/// log; the scaling by 10 may change the last digit).
inline void write_double(double v) {
  if (v != v) return sh::write("nan");
  if (v < 0.0) {
    sh::write("-");
    v = -v;
  }
  int exponent = 0;
  if (v != 0.0) {
    for (; v >= 10.0; ++exponent) v /= 10.0;
    for (; v < 1.0; --exponent) v *= 10.0;
  }
  char text[20];
  char* p = text;
  for (int i = 0; i < 17; ++i) {
    const int digit = static_cast<int>(v);
    *p++ = static_cast<char>('0' + digit);
    if (i == 0) *p++ = '.';
    v = (v - digit) * 10.0;
  }
  *p = '\0';
  sh::write(text);
  sh::write(exponent < 0 ? "e-" : "e+");
  sh::write_int(exponent < 0 ? -exponent : exponent);
}

/// xorshift32 (Marsaglia's 13, 17, 5): the same integer sequence on every
/// core and in every image, whatever its floating point.
struct Xorshift32 {
  std::uint32_t s = 0x2545F491u;
  std::uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  /// Uniform in [lo, hi), from the top 24 bits (exact in float and double).
  template <typename R>
  R uniform(R lo, R hi) {
    return lo + (hi - lo) * static_cast<R>(next() >> 8) * static_cast<R>(1.0 / 16777216.0);
  }
  bool chance(std::uint32_t one_in) { return next() % one_in == 0; }
};

inline std::uint32_t float_bits(float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof(bits));
  return bits;
}

inline bool check(bool ok, const char* what) {
  ++g_checks;
  if (!ok) {
    ++g_failures;
    sh::write("FAIL ");
    sh::write(what);
    sh::write("\n");
  }
  return ok;
}

/// |got - want| <= rel_tol * |want|.
inline bool check_rel(double got, double want, double rel_tol, const char* what) {
  const double error = got > want ? got - want : want - got;
  const double scale = want < 0.0 ? -want : want;
  const bool ok = error <= rel_tol * scale;
  sh::write(ok ? "ok   " : "FAIL ");
  sh::write(what);
  sh::write(" = ");
  write_double(got);
  if (!ok) {
    sh::write(", expected ");
    write_double(want);
  }
  sh::write("\n");
  ++g_checks;
  g_failures += ok ? 0 : 1;
  return ok;
}

/// Bit-exact float: the same IEEE-754 operations give the same bits.
inline bool check_bits(float got, std::uint32_t want_bits, const char* what) {
  const bool ok = float_bits(got) == want_bits;
  sh::write(ok ? "ok   " : "FAIL ");
  sh::write(what);
  sh::write(" bits ");
  sh::write_hex(float_bits(got));
  if (!ok) {
    sh::write(", expected ");
    sh::write_hex(want_bits);
  }
  sh::write("\n");
  ++g_checks;
  g_failures += ok ? 0 : 1;
  return ok;
}

/// Prints the summary; returns the exit status for main().
inline int finish(const char* test) {
  sh::write(test);
  sh::write(g_failures == 0 ? ": PASS, " : ": FAIL, ");
  sh::write_int(g_checks);
  sh::write(" checks, ");
  sh::write_int(g_failures);
  sh::write(" failed\n");
  return g_failures == 0 ? 0 : 1;
}

}  // namespace adrc::target_test
