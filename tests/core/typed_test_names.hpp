// The name generator of the typed test suites: the type's index, as
// GoogleTest's default one names them (so the test names stay the same).
// Passed explicitly because TYPED_TEST_SUITE(Suite, Types) without it leaves
// the macro's variadic argument empty, which Clang's -Wpedantic reports
// (-Wgnu-zero-variadic-macro-arguments).
#pragma once

#include <string>

namespace adrc::test {

struct TypeIndexNames {
  template <typename T>
  static std::string GetName(int index) {
    return std::to_string(index);
  }
};

}  // namespace adrc::test
