// adrc/board/systick.hpp: SysTick as the periodic tick and as a free-running
// 32-bit counter of core clock cycles (the 24-bit SysTick count extended in
// software), for cores or simulators without a working DWT cycle counter.
#pragma once

#include <cstdint>

namespace adrc::board::systick {

/// Called from the SysTick interrupt with the time read at its entry.
using TickHandler = void (*)(std::uint32_t now_counts);
/// A free-running counter: the time source passed to the tick handler.
using CounterFn = std::uint32_t (*)();

/// Core clock cycles since start(), modulo 2^32 (wraps after 2^32 cycles:
/// 25.6 s at 168 MHz). Valid while the tick runs, from main and from any
/// interrupt, also when SysTick is pending but not yet served. The first
/// period may read short on QEMU, whose SysTick reads 0 until its first
/// reload. Wait-free apart from a retry when the count reloads mid-read.
[[nodiscard]] std::uint32_t now();

/// Starts SysTick on the core clock: an interrupt every period_counts cycles
/// (2 ... 2^24), each calling handler(counter()) if handler is not null.
/// Resets now() to 0. Main context, with the tick stopped. Returns false (and
/// does nothing) for a period out of range.
[[nodiscard]] bool start(std::uint32_t period_counts, TickHandler handler,
                         CounterFn counter = now);

/// start() with a period of core_clock_hz / tick_hz cycles; false (doing
/// nothing) unless that is an integer in 2 ... 2^24.
[[nodiscard]] inline bool start_at(std::uint32_t core_clock_hz, std::uint32_t tick_hz,
                                   TickHandler handler, CounterFn counter = now) {
  if (tick_hz == 0U || core_clock_hz % tick_hz != 0U) return false;
  return start(core_clock_hz / tick_hz, handler, counter);
}

/// Stops the interrupt and the counter. Main context.
void stop();

/// Ticks served since start() (wraps modulo 2^32).
[[nodiscard]] std::uint32_t tick_count();

}  // namespace adrc::board::systick
