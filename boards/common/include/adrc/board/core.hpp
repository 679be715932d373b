// adrc/board/core.hpp: the few core-level calls that the target tests and the
// benchmark firmware need, the same names on Cortex-M and on RISC-V, so that
// one test source serves every core: sleep until an interrupt, the stack
// pointer, an undefined instruction (for the fault test), the tick
// interrupt's handler as a plain function, and an empty function in
// assembly (what a timed call minus an empty call subtracts).
#pragma once

#include <cstdint>

#if defined(__arm__)
#include "adrc/board/cortex_m.hpp"
#include "adrc/board/vectors.hpp"
#elif defined(__riscv)
#include "adrc/board/riscv.hpp"
#else
#error "adrc/board/core.hpp: a Cortex-M or RISC-V target only"
#endif

namespace adrc::board::core {

/// Sleeps the core until the next interrupt (WFI on both architectures).
inline void wait_for_interrupt() {
#if defined(__arm__)
  cortex_m::wfi();
#else
  riscv::wfi();
#endif
}

/// The current stack pointer.
inline std::uintptr_t stack_pointer() {
  std::uintptr_t sp = 0;
#if defined(__arm__)
  asm volatile("mov %0, sp" : "=r"(sp));
#else
  asm volatile("mv %0, sp" : "=r"(sp));
#endif
  return sp;
}

/// Executes an undefined instruction: HardFault on Cortex-M, an
/// illegal-instruction exception on RISC-V; both end in the start-up's fault
/// report and exit status 3.
inline void execute_undefined_instruction() {
#if defined(__arm__)
  asm volatile("udf #0");
#else
  asm volatile("unimp");
#endif
}

/// The tick interrupt's handler as a plain function (no trap entry or
/// exception stacking): SysTick_Handler on Cortex-M, the machine-timer
/// handler that the RISC-V trap handler calls.
using TickInterruptHandler = void (*)();
#if defined(__arm__)
inline constexpr TickInterruptHandler kTickInterruptHandler = SysTick_Handler;
#else
extern "C" void adrc_machine_timer_handler() noexcept;
inline constexpr TickInterruptHandler kTickInterruptHandler = adrc_machine_timer_handler;
#endif

}  // namespace adrc::board::core

/// Defines an extern "C" function `name` that only returns (one `bx lr` or
/// one `ret`), in assembly so that no compiler adds to it; declare it with the
/// signature its callers use. At namespace scope.
#if defined(__arm__)
#define ADRC_BOARD_EMPTY_FUNCTION(name)                   \
  asm(".pushsection .text." #name ",\"ax\",%progbits\n" \
      ".syntax unified\n.thumb\n.balign 4\n"              \
      ".global " #name "\n.type " #name ", %function\n"   \
      ".thumb_func\n" #name ":\n  bx lr\n"                \
      ".size " #name ", . - " #name "\n.popsection\n")
#else
#define ADRC_BOARD_EMPTY_FUNCTION(name)                   \
  asm(".pushsection .text." #name ",\"ax\",@progbits\n" \
      ".balign 4\n"                                       \
      ".global " #name "\n.type " #name ", @function\n"   \
      #name ":\n  ret\n"                                  \
      ".size " #name ", . - " #name "\n.popsection\n")
#endif
