// boards/mps2_an505/board.hpp: Arm MPS2+ with the AN505 FPGA image (the
// IoT Kit subsystem SSE-200 around a Cortex-M33 with FPU and DSP extension,
// ARMv8-M Mainline with TrustZone), as QEMU's mps2-an505 models it: the
// stand-in for STM32U5 / L5 / H5 and RP2350 (Cortex-M33) firmware.
//
// Security: the core starts in Secure state with its vector table at
// 0x10000000 (the Secure alias of ZBT SSRAM1); these images stay Secure and
// use the Secure aliases of memory and peripherals throughout (bit 28 set),
// so no SAU, MPC or PPC configuration is needed.
// Clock: the FPGA's fixed 20 MHz system clock (core, SysTick, APB).
// Log: UART0 (CMSDK APB UART, Secure alias 0x50200000), 115200 8N1; QEMU's
// first -serial.
// Board interface (adrc/board/board_api.hpp): init() sets up UART0;
// clock_configured() is always true: the FPGA image runs at its fixed clock.
#pragma once

#include <cstdint>

#include "adrc/board/board_api.hpp"

namespace adrc::board {

inline constexpr const char* kBoardName = "mps2_an505";
inline constexpr std::uint32_t kCoreClockHz = 20'000'000;
/// Rate of cycle_count(): the core clock (the Secure SysTick; QEMU's DWT reads 0).
inline constexpr std::uint32_t kCounterHz = kCoreClockHz;
inline constexpr std::uint32_t kLogBaud = 115'200;

}  // namespace adrc::board

// cycle_count(), cycle_counter_is_dwt(), start_tick(), stop_tick(): SysTick
// counts the cycles.
#include "adrc/board/systick_counter.hpp"  // after kCoreClockHz, which it uses
