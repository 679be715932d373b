// adrc/board/mtimer.hpp: the RISC-V machine timer (mtime, mtimecmp) as the
// periodic tick and as a free-running 32-bit counter, in the SiFive CLINT
// layout that QEMU's virt and sifive_e machines (and SiFive's cores) use:
// mtimecmp of hart 0 at CLINT + 0x4000, mtime at CLINT + 0xBFF8, both 64 bits.
#pragma once

#include <cstdint>

namespace adrc::board::mtimer {

/// Called from the machine-timer interrupt with the time read at its entry.
using TickHandler = void (*)(std::uint32_t now_counts);

/// mtime's low 32 bits: counts of the timer clock since reset, modulo 2^32.
/// Any context.
[[nodiscard]] std::uint32_t now();

/// Starts the tick: an interrupt every period_counts timer counts (>= 2),
/// each calling handler(now()) if handler is not null. Main context, with
/// the tick stopped. Returns false (doing nothing) for a period below 2.
[[nodiscard]] bool start(std::uint32_t period_counts, TickHandler handler);

/// start() with a period of timer_hz / tick_hz counts; false (doing nothing)
/// unless that is an integer >= 2.
[[nodiscard]] inline bool start_at(std::uint32_t timer_hz, std::uint32_t tick_hz, TickHandler handler) {
  if (tick_hz == 0U || timer_hz % tick_hz != 0U) return false;
  return start(timer_hz / tick_hz, handler);
}

/// Stops the tick interrupt. Main context.
void stop();

/// Ticks served since start() (wraps modulo 2^32).
[[nodiscard]] std::uint32_t tick_count();

}  // namespace adrc::board::mtimer
