// Generic RISC-V (RV32, machine mode) start-up: the stack pointer and the
// trap vector set, .data copied (skipped when loaded in place), .bss zeroed,
// static constructors run, main() called, its result returned to the host
// through semihosting. Exceptions and unexpected interrupts print a report
// and exit non-zero (3 and 2, as on Cortex-M), so that a crashing test image
// fails its test. The machine-timer interrupt goes to the tick (mtimer.cpp).
#include <cstdint>

#include "adrc/board/riscv.hpp"
#include "adrc/board/semihosting.hpp"

// The application's main(). C++ forbids calling main, so the start-up calls
// it through a second name for the same symbol.
extern "C" int adrc_application_main() __asm__("main");

namespace {

namespace sh = adrc::board::semihosting;

constexpr int kExitUnexpectedInterrupt = 2;
constexpr int kExitFault = 3;

const char* exception_name(std::uint32_t cause) {
  switch (cause) {
    case 0: return "instruction address misaligned";
    case 1: return "instruction access fault";
    case 2: return "illegal instruction";
    case 3: return "breakpoint";
    case 4: return "load address misaligned";
    case 5: return "load access fault";
    case 6: return "store address misaligned";
    case 7: return "store access fault";
    case 11: return "environment call from M-mode";
    default: return "exception";
  }
}

}  // namespace

extern "C" {

// Linker-script symbols (boards/common/sections.ld).
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern const std::uint32_t __data_load[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern void (*const __preinit_array_start[])();
extern void (*const __preinit_array_end[])();
extern void (*const __init_array_start[])();
extern void (*const __init_array_end[])();

void adrc_machine_timer_handler() noexcept;  // mtimer.cpp
[[noreturn]] void adrc_riscv_reset() noexcept;

// Every trap: the machine-timer interrupt, or a fault. GCC saves and restores
// the registers the handler uses (all caller-saved ones, as it calls out) and
// returns with mret; mtvec needs 4-byte alignment (direct mode).
[[gnu::interrupt("machine"), gnu::aligned(4)]] void adrc_trap_handler() {
  const std::uint32_t cause = adrc::board::riscv::read_mcause();
  if (cause == (adrc::board::riscv::kMcauseInterrupt | adrc::board::riscv::kMcauseMachineTimer)) {
    adrc_machine_timer_handler();
    return;
  }
  const std::uint32_t epc = adrc::board::riscv::read_mepc();
  const std::uint32_t tval = adrc::board::riscv::read_mtval();
  if ((cause & adrc::board::riscv::kMcauseInterrupt) != 0U) {
    sh::write("\nFAULT: unexpected interrupt ");
    sh::write_uint(cause & ~adrc::board::riscv::kMcauseInterrupt);
    sh::write("\n");
    sh::exit(kExitUnexpectedInterrupt);
  }
  sh::write("\nFAULT: ");
  sh::write(exception_name(cause));
  sh::write(", mcause ");
  sh::write_hex(cause);
  sh::write(" mepc ");
  sh::write_hex(epc);
  sh::write(" mtval ");
  sh::write_hex(tval);
  sh::write("\n");
  sh::exit(kExitFault);
}

void adrc_riscv_reset() noexcept {
  if (&__data_load[0] != &__data_start[0]) {  // equal for an image loaded into RAM
    const std::uint32_t* src = __data_load;
    for (std::uint32_t* dst = __data_start; dst < __data_end;) *dst++ = *src++;
  }
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0U;
  for (const auto* init = __preinit_array_start; init < __preinit_array_end; ++init) (*init)();
  for (const auto* init = __init_array_start; init < __init_array_end; ++init) (*init)();
  sh::exit(adrc_application_main());
}

// Static objects with destructors register them here; a bare-metal image
// never exits through the C library, so they are never run.
void* __dso_handle = nullptr;
int __cxa_atexit(void (* /*destructor*/)(void*), void* /*object*/, void* /*dso_handle*/) { return 0; }

}  // extern "C"

// The entry point (the image's first bytes, section .entry): the stack, the
// trap vector, then C++. Hart 0 only (QEMU's virt starts one hart here).
asm(R"(
  .pushsection .entry,"ax",@progbits
  .global _start
  .type _start, @function
_start:
  la sp, __stack_top
  la t0, adrc_trap_handler
  .option push
  .option arch, +zicsr
  csrw mtvec, t0
  .option pop
  j adrc_riscv_reset
  .size _start, . - _start
  .popsection
)");
