// adrc/board/cortex_m.hpp: the Cortex-M core registers the boards use
// (SCB, SysTick, NVIC, DWT), the same on ARMv6-M and ARMv7-M, and interrupt
// masking. Addresses from the Armv6-M / Armv7-M Architecture Reference Manuals.
#pragma once

#include <cstdint>

namespace adrc::board::cortex_m {

/// A memory-mapped 32-bit register.
inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

inline constexpr std::uintptr_t kScbIcsr = 0xE000ED04;   ///< interrupt control and state
inline constexpr std::uintptr_t kScbVtor = 0xE000ED08;   ///< vector table offset (not on M0)
inline constexpr std::uintptr_t kScbCpacr = 0xE000ED88;  ///< coprocessor access (M4F)
inline constexpr std::uintptr_t kScbCfsr = 0xE000ED28;   ///< configurable fault status (v7-M)
inline constexpr std::uintptr_t kSysTickCsr = 0xE000E010;
inline constexpr std::uintptr_t kSysTickRvr = 0xE000E014;
inline constexpr std::uintptr_t kSysTickCvr = 0xE000E018;
inline constexpr std::uintptr_t kDemcr = 0xE000EDFC;     ///< debug exception and monitor control
inline constexpr std::uintptr_t kDwtCtrl = 0xE0001000;
inline constexpr std::uintptr_t kDwtCyccnt = 0xE0001004;

inline constexpr std::uint32_t kIcsrPendstset = 1U << 26;  ///< SysTick pending
inline constexpr std::uint32_t kSysTickEnable = 1U << 0;
inline constexpr std::uint32_t kSysTickTickint = 1U << 1;
inline constexpr std::uint32_t kSysTickClkSourceCpu = 1U << 2;
inline constexpr std::uint32_t kSysTickMaxReload = 0x00FFFFFF;  ///< 24-bit counter

/// Data and instruction synchronisation barriers.
inline void dsb() { asm volatile("dsb" ::: "memory"); }
inline void isb() { asm volatile("isb" ::: "memory"); }
/// Waits for an interrupt (sleeps the core until the next one).
inline void wfi() { asm volatile("wfi" ::: "memory"); }

/// Masks all configurable-priority interrupts (PRIMASK) for its lifetime and
/// restores the previous mask; nests. Keep the guarded code short: it adds
/// its length to the latency of every interrupt.
class InterruptLock {
 public:
  InterruptLock() {
    asm volatile("mrs %0, primask" : "=r"(primask_));
    asm volatile("cpsid i" ::: "memory");
  }
  ~InterruptLock() { asm volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
  InterruptLock(const InterruptLock&) = delete;
  InterruptLock& operator=(const InterruptLock&) = delete;

 private:
  std::uint32_t primask_ = 0;
};

}  // namespace adrc::board::cortex_m
