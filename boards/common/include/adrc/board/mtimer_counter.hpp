// adrc/board/mtimer_counter.hpp: the timing half of the board interface for
// RISC-V boards whose counter is the machine timer: cycle_count(),
// cycle_counter_is_dwt(), start_tick(), stop_tick(). A board header includes
// it after defining adrc::board::kCounterHz (the timer's rate).
#pragma once

#include <cstdint>

#include "adrc/board/mtimer.hpp"

namespace adrc::board {

/// Free-running counter at kCounterHz (mtime, wraps modulo 2^32). Any context.
[[nodiscard]] inline std::uint32_t cycle_count() { return mtimer::now(); }

/// Always false: there is no DWT on RISC-V; cycle_count() is the timer's.
[[nodiscard]] inline bool cycle_counter_is_dwt() { return false; }

/// Starts the machine-timer tick at tick_hz (kCounterHz / tick_hz must be an
/// integer >= 2), calling handler(cycle_count()) from the interrupt. Returns
/// false, doing nothing, otherwise.
[[nodiscard]] inline bool start_tick(std::uint32_t tick_hz, mtimer::TickHandler handler) {
  return mtimer::start_at(kCounterHz, tick_hz, handler);
}

/// Stops the tick. Main context.
inline void stop_tick() { mtimer::stop(); }

}  // namespace adrc::board
