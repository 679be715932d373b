// boards/microbit/board.hpp: BBC micro:bit v1, nRF51822 (Cortex-M0, ARMv6-M),
// QEMU's microbit machine: the stand-in on which the Cortex-M0+ build
// (same instruction set as the RP2040's cores) runs its tests.
//
// Clock: 16 MHz; init() starts the crystal oscillator (HFXO) and waits for
// its "started" event (QEMU signals it too; the core runs at 16 MHz on the
// internal RC oscillator until then).
// Log: UART0 on P0.24 (TX, the USB interface chip's input) / P0.25 (RX), 115200 8N1;
// QEMU's first -serial.
// Board interface (adrc/board/board_api.hpp): init() starts the crystal
// oscillator and UART0; clock_configured() is true if the crystal oscillator
// reported started.
#pragma once

#include <cstdint>

#include "adrc/board/board_api.hpp"
#include "adrc/board/systick.hpp"

namespace adrc::board {

inline constexpr const char* kBoardName = "microbit";
inline constexpr std::uint32_t kCoreClockHz = 16'000'000;
/// Rate of cycle_count(): the core clock (ARMv6-M has no DWT cycle counter).
inline constexpr std::uint32_t kCounterHz = kCoreClockHz;
inline constexpr std::uint32_t kLogBaud = 115'200;

}  // namespace adrc::board

// cycle_count(), cycle_counter_is_dwt(), start_tick() (tick rates 1 Hz ... 8 MHz),
// stop_tick(): SysTick counts the cycles.
#include "adrc/board/systick_counter.hpp"  // after kCoreClockHz, which it uses

