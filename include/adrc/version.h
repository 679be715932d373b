/* adrc/version.h: the library's version, for C and C++.
 *
 * The one place the version is written: CMake's project() reads it from this
 * file, and a test (tests/packaging/version_test.py) checks that every package
 * manifest and CHANGELOG.md give the same number. Semantic versioning: the
 * major number changes when a public name, a status code or the layout of a
 * coefficient set changes incompatibly.
 */
#ifndef ADRC_VERSION_H
#define ADRC_VERSION_H

/* C has no constexpr: the version is macros (NOLINTBEGIN(cppcoreguidelines-macro-usage)) */
#define ADRC_VERSION_MAJOR 0
#define ADRC_VERSION_MINOR 2
#define ADRC_VERSION_PATCH 0
#define ADRC_VERSION_STRING "0.2.0"

/* major * 10000 + minor * 100 + patch, for #if comparisons. */
#define ADRC_VERSION_NUMBER (ADRC_VERSION_MAJOR * 10000 + ADRC_VERSION_MINOR * 100 + ADRC_VERSION_PATCH)

/* The layout of the coefficient sets as the C API stores them (one byte of
 * every set's marker): a set whose tag is another is refused with
 * ADRC_STATUS_SET_VERSION_MISMATCH. Raised with every change of a set's
 * layout or meaning, so that bytes kept in flash from another library
 * version are never installed as coefficients. */
#define ADRC_SET_LAYOUT_VERSION 2
/* NOLINTEND(cppcoreguidelines-macro-usage) */

#endif /* ADRC_VERSION_H */
