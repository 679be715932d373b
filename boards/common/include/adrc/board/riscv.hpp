// adrc/board/riscv.hpp: the RISC-V machine-mode registers the boards use
// (The RISC-V Instruction Set Manual, Volume II: Privileged Architecture),
// memory-mapped registers, and interrupt masking.
#pragma once

#include <cstdint>

/// Wraps CSR instructions for the assembler: binutils 2.40 wants the Zicsr
/// extension named, while the rv32imac multilib of GCC 12 (and picolibc) is
/// selected only by -march=rv32imac; so the extension is enabled for these
/// instructions alone.
#define ADRC_RISCV_ZICSR(instructions) ".option push\n\t.option arch, +zicsr\n\t" instructions "\n\t.option pop"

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
/// The trap's cause, return address and value (mcause, mepc, mtval).
inline std::uint32_t read_mcause() {
  std::uint32_t v;
  asm volatile(ADRC_RISCV_ZICSR("csrr %0, mcause") : "=r"(v));
  return v;
}
inline std::uint32_t read_mepc() {
  std::uint32_t v;
  asm volatile(ADRC_RISCV_ZICSR("csrr %0, mepc") : "=r"(v));
  return v;
}
inline std::uint32_t read_mtval() {
  std::uint32_t v;
  asm volatile(ADRC_RISCV_ZICSR("csrr %0, mtval") : "=r"(v));
  return v;
}

inline std::uint32_t read_minstret() {
  std::uint32_t v;
  asm volatile(ADRC_RISCV_ZICSR("csrr %0, minstret") : "=r"(v));
  return v;
}

/// Waits for an interrupt (sleeps the hart until one is pending).
inline void wfi() { asm volatile("wfi" ::: "memory"); }

inline void enable_timer_interrupt() { asm volatile(ADRC_RISCV_ZICSR("csrs mie, %0") ::"r"(kMieMtie) : "memory"); }
inline void disable_timer_interrupt() { asm volatile(ADRC_RISCV_ZICSR("csrc mie, %0") ::"r"(kMieMtie) : "memory"); }
inline void enable_interrupts() { asm volatile(ADRC_RISCV_ZICSR("csrs mstatus, %0") ::"r"(kMstatusMie) : "memory"); }

/// Masks machine interrupts (mstatus.MIE) for its lifetime and restores the
/// previous state; nests.
class InterruptLock {
 public:
  InterruptLock() { asm volatile(ADRC_RISCV_ZICSR("csrrc %0, mstatus, %1") : "=r"(mstatus_) : "r"(kMstatusMie) : "memory"); }
  ~InterruptLock() {
    if ((mstatus_ & kMstatusMie) != 0U) enable_interrupts();
  }
  InterruptLock(const InterruptLock&) = delete;
  InterruptLock& operator=(const InterruptLock&) = delete;

 private:
  std::uint32_t mstatus_ = 0;
};

}  // namespace adrc::board::riscv
