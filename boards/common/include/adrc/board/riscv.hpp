// adrc/board/riscv.hpp: the RISC-V machine-mode registers the boards use
// (The RISC-V Instruction Set Manual, Volume II: Privileged Architecture),
// memory-mapped registers, and interrupt masking.
#pragma once

#include <cstdint>

namespace adrc::board::riscv {

/// A memory-mapped 32-bit register.
inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

inline constexpr std::uint32_t kMstatusMie = 1U << 3;  ///< machine interrupts enabled
inline constexpr std::uint32_t kMieMtie = 1U << 7;     ///< machine timer interrupt enabled
inline constexpr std::uint32_t kMcauseInterrupt = 1U << 31;
inline constexpr std::uint32_t kMcauseMachineTimer = 7;

/// Retired instructions (low 32 bits of minstret).
inline std::uint32_t read_minstret() {
  std::uint32_t v;
  asm volatile("csrr %0, minstret" : "=r"(v));
  return v;
}

/// Waits for an interrupt (sleeps the hart until one is pending).
inline void wfi() { asm volatile("wfi" ::: "memory"); }

inline void enable_timer_interrupt() { asm volatile("csrs mie, %0" ::"r"(kMieMtie) : "memory"); }
inline void disable_timer_interrupt() { asm volatile("csrc mie, %0" ::"r"(kMieMtie) : "memory"); }
inline void enable_interrupts() { asm volatile("csrs mstatus, %0" ::"r"(kMstatusMie) : "memory"); }

/// Masks machine interrupts (mstatus.MIE) for its lifetime and restores the
/// previous state; nests.
class InterruptLock {
 public:
  InterruptLock() { asm volatile("csrrc %0, mstatus, %1" : "=r"(mstatus_) : "r"(kMstatusMie) : "memory"); }
  ~InterruptLock() {
    if ((mstatus_ & kMstatusMie) != 0U) enable_interrupts();
  }
  InterruptLock(const InterruptLock&) = delete;
  InterruptLock& operator=(const InterruptLock&) = delete;

 private:
  std::uint32_t mstatus_ = 0;
};

}  // namespace adrc::board::riscv
