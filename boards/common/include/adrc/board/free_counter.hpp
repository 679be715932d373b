// adrc/board/free_counter.hpp: a free-running counter for timing code back to
// back from main, without interrupts; under QEMU -icount shift=0 its counts
// convert to executed instructions. Cortex-M: SysTick at the core clock, 24
// bits, counting down (one count is 1e9 / kCoreClockHz instructions, one
// nanosecond of virtual time each). RISC-V: the minstret CSR, which counts
// retired instructions on real silicon as well (one count, one instruction).
// A board header includes it after defining adrc::board::kCoreClockHz.
// Main context only; start() takes over SysTick (stop the tick first).
#pragma once

#include <cstdint>

#include "adrc/board/core.hpp"

namespace adrc::board::free_counter {

#if defined(__arm__)
/// Instructions per count under -icount shift=0.
inline constexpr double kInstructionsPerCount = 1e9 / static_cast<double>(kCoreClockHz);
inline constexpr std::uint32_t kMask = cortex_m::kSysTickMaxReload;

/// SysTick free running over 2^24 counts, no interrupt.
inline void start() {
  namespace cm = cortex_m;
  cm::reg(cm::kSysTickCsr) = 0U;
  cm::reg(cm::kSysTickRvr) = kMask;
  cm::reg(cm::kSysTickCvr) = 0U;
  cm::reg(cm::kSysTickCsr) = cm::kSysTickClkSourceCpu | cm::kSysTickEnable;
  while (cm::reg(cm::kSysTickCvr) == 0U) {  // QEMU's SysTick reads 0 until its first reload
  }
}
inline std::uint32_t read() { return cortex_m::reg(cortex_m::kSysTickCvr); }
/// Counts from `first` to `last` (a down-counter: at most 2^24 - 1 apart).
inline std::uint32_t elapsed(std::uint32_t first, std::uint32_t last) { return (first - last) & kMask; }
#else
inline constexpr double kInstructionsPerCount = 1.0;

/// minstret runs from reset; nothing to start.
inline void start() {}
inline std::uint32_t read() { return riscv::read_minstret(); }
/// Counts from `first` to `last` (an up-counter, modulo 2^32).
inline std::uint32_t elapsed(std::uint32_t first, std::uint32_t last) { return last - first; }
#endif

}  // namespace adrc::board::free_counter
