// adrc/internal/ieee754_required.hpp: refuses builds that let the compiler
// assume there are no NaNs or infinities, or reassociate floating-point
// arithmetic. Included first by every public header.
//
// The library's protection against bad samples rests on IEEE 754: the
// finiteness tests of limits.hpp (x - x == 0, and a sum of such terms), the
// NaN checks of every validate(), the fast path's NaN gate in
// internal/float_controller.hpp (every comparison with NaN is false) and the
// infinite defaults that mean "no limit". -ffinite-math-only (part of
// -ffast-math and -Ofast) lets the compiler fold all of them away, and
// -fassociative-math (part of -funsafe-math-optimizations, which -ffast-math
// also sets) folds x - x to 0: one NaN sample then makes every later command
// NaN, with fault() false. Such a build stops here instead (docs/reliability.md,
// section 8). GCC and Clang announce -ffast-math and -ffinite-math-only by
// macros; GCC also -fassociative-math (__ASSOCIATIVE_MATH__), Clang 14 does not.
#pragma once

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__ > 0) || \
    defined(__ASSOCIATIVE_MATH__)
#error "adrc needs IEEE 754 NaN and infinity semantics: this translation unit is compiled with -ffast-math, -Ofast, -ffinite-math-only, -funsafe-math-optimizations or -fassociative-math (__FAST_MATH__, __FINITE_MATH_ONLY__ > 0 or __ASSOCIATIVE_MATH__ is defined), under which the controllers' NaN and infinity checks are compiled away. Compile the files that include adrc without these flags (docs/reliability.md, section 8)."
#endif
