// The failure path: an undefined instruction must end in HardFault_Handler,
// which reports and exits with status 3 (the test expects exactly that).
#include "board.hpp"
#include "target_check.hpp"

int main() {
  adrc::board::init();
  adrc::target_test::sh::write("fault_target_test: executing an undefined instruction\n");
  asm volatile("udf #0");
  adrc::target_test::sh::write("not reached\n");
  return 0;
}
