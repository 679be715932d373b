// boards/mps2_an500/board.hpp: Arm MPS2 with the AN500 FPGA image
// (Cortex-M7 with a double-precision FPU, ARMv7E-M), as QEMU's mps2-an500
// models it: the stand-in for STM32F7 / H7 (Cortex-M7) firmware.
//
// Clock: the FPGA's fixed 25 MHz system clock (core, SysTick and the APB
// peripherals); nothing to configure.
// Log: UART0 (CMSDK APB UART at 0x40004000), 115200 8N1; QEMU's first -serial.
// Board interface (adrc/board/board_api.hpp): init() sets up UART0;
// clock_configured() is always true: the FPGA image runs at its fixed clock.
#pragma once

#include <cstdint>

#include "adrc/board/board_api.hpp"

namespace adrc::board {

inline constexpr const char* kBoardName = "mps2_an500";
inline constexpr std::uint32_t kCoreClockHz = 25'000'000;
/// Rate of cycle_count(): the core clock (SysTick; QEMU's DWT reads 0).
inline constexpr std::uint32_t kCounterHz = kCoreClockHz;
inline constexpr std::uint32_t kLogBaud = 115'200;

}  // namespace adrc::board

// cycle_count(), cycle_counter_is_dwt(), start_tick(), stop_tick(): SysTick
// counts the cycles.
#include "adrc/board/systick_counter.hpp"  // after kCoreClockHz, which it uses
