// The failure path: a failed check must make the image exit non-zero (1).
// Registered as an expected failure; with -DADRC_TARGET_DELIBERATE_FAILURE=ON
// also as an ordinary test, which must then make ctest fail.
#include "board.hpp"
#include "target_check.hpp"

int main() {
  adrc::board::init();
  adrc::target_test::check_rel(1.0 + 1e-9, 1.0, 1e-12, "deliberately failing check");
  return adrc::target_test::finish("failing_target_test");
}
