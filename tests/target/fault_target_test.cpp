// The failure path: an undefined instruction must end in the start-up's fault
// report (HardFault_Handler; RISC-V: the trap handler), which exits with
// status 3 (the test expects exactly that).
#include "adrc/board/core.hpp"
#include "board.hpp"
#include "target_check.hpp"

int main() {
  adrc::board::init();
  adrc::target_test::sh::write("fault_target_test: executing an undefined instruction\n");
  adrc::board::core::execute_undefined_instruction();
  adrc::target_test::sh::write("not reached\n");
  return 0;
}
