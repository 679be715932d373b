// Generic Cortex-M start-up: FPU on (when compiled for one), .data copied,
// .bss zeroed, static constructors run, main() called, its result returned
// to the host through semihosting. Faults and unexpected interrupts exit
// non-zero, so that a crashing test image fails its test.
#include <cstdint>

#include "adrc/board/cortex_m.hpp"
#include "adrc/board/semihosting.hpp"
#include "adrc/board/vectors.hpp"

// The application's main(). C++ forbids calling main, so the start-up calls
// it through a second name for the same symbol.
extern "C" int adrc_application_main() __asm__("main");

namespace {

namespace sh = adrc::board::semihosting;

// Exit codes of images that did not return from main().
constexpr int kExitUnexpectedInterrupt = 2;
constexpr int kExitFault = 3;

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

void Reset_Handler() noexcept {
#if defined(__ARM_FP)
  // CP10 and CP11 full access, before any floating-point instruction.
  adrc::board::cortex_m::reg(adrc::board::cortex_m::kScbCpacr) |= 0xFU << 20;
  adrc::board::cortex_m::dsb();
  adrc::board::cortex_m::isb();
#endif
  if (&__data_load[0] != &__data_start[0]) {  // equal for an image loaded into RAM
    const std::uint32_t* src = __data_load;
    for (std::uint32_t* dst = __data_start; dst < __data_end;) *dst++ = *src++;
  }
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0U;
  for (const auto* init = __preinit_array_start; init < __preinit_array_end; ++init) (*init)();
  for (const auto* init = __init_array_start; init < __init_array_end; ++init) (*init)();
  sh::exit(adrc_application_main());
}

// Called by HardFault_Handler with the stacked exception frame.
[[noreturn]] void adrc_fault_report(const std::uint32_t* frame) {
  sh::write("\nFAULT: HardFault, stacked pc ");
  sh::write_hex(frame[6]);
  sh::write(" lr ");
  sh::write_hex(frame[5]);
#if __ARM_ARCH_7EM__ || __ARM_ARCH_7M__ || __ARM_ARCH_8M_MAIN__
  sh::write(" cfsr ");
  sh::write_hex(adrc::board::cortex_m::reg(adrc::board::cortex_m::kScbCfsr));
#endif
  sh::write("\n");
  sh::exit(kExitFault);
}

// Picks the stack the frame was pushed on (EXC_RETURN bit 2), ARMv6-M safe.
__attribute__((naked)) void HardFault_Handler() noexcept {
  asm volatile(
      "movs r0, #4\n\t"
      "mov r1, lr\n\t"
      "tst r0, r1\n\t"
      "beq 1f\n\t"
      "mrs r0, psp\n\t"
      "b adrc_fault_report\n"
      "1:\n\t"
      "mrs r0, msp\n\t"
      "b adrc_fault_report\n\t");
}

void Default_Handler() noexcept {
  const std::uint32_t active = adrc::board::cortex_m::reg(adrc::board::cortex_m::kScbIcsr) & 0x1FFU;
  sh::write("\nFAULT: unexpected exception ");
  sh::write_uint(active);
  sh::write("\n");
  sh::exit(kExitUnexpectedInterrupt);
}

// Weak: a board or an application overrides any of these by defining it.
void NMI_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler() noexcept __attribute__((weak, alias("HardFault_Handler")));
void BusFault_Handler() noexcept __attribute__((weak, alias("HardFault_Handler")));
void UsageFault_Handler() noexcept __attribute__((weak, alias("HardFault_Handler")));
void SVC_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() noexcept __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() noexcept __attribute__((weak, alias("Default_Handler")));

// Static objects with destructors register them here; a bare-metal image
// never exits through the C library, so they are never run.
void* __dso_handle = nullptr;
int __aeabi_atexit(void* /*object*/, void (* /*destructor*/)(void*), void* /*dso_handle*/) { return 0; }

}  // extern "C"
