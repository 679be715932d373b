// adrc/board/systick_counter.hpp: the timing half of the board interface for
// boards whose cycle counter is SysTick (ARMv6-M cores have no DWT cycle
// counter): cycle_count(), cycle_counter_is_dwt(), start_tick(), stop_tick().
// A board header includes it after defining adrc::board::kCoreClockHz.
#pragma once

#include <cstdint>

#include "adrc/board/systick.hpp"

namespace adrc::board {

/// Free-running core-cycle counter (wraps modulo 2^32) from SysTick: valid
/// while the tick runs. Callable from main and from interrupts.
[[nodiscard]] inline std::uint32_t cycle_count() { return systick::now(); }

/// Always false: cycle_count() is SysTick's.
[[nodiscard]] inline bool cycle_counter_is_dwt() { return false; }

/// Starts the SysTick tick at tick_hz (kCoreClockHz / tick_hz must be an
/// integer in 2 ... 2^24), calling handler(cycle_count()) from the SysTick
/// interrupt. Returns false, doing nothing, otherwise.
[[nodiscard]] inline bool start_tick(std::uint32_t tick_hz, systick::TickHandler handler) {
  return systick::start_at(kCoreClockHz, tick_hz, handler, cycle_count);
}

/// Stops the tick. Main context.
inline void stop_tick() { systick::stop(); }

}  // namespace adrc::board
