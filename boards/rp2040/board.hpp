// boards/rp2040/board.hpp: Raspberry Pi RP2040 (dual Cortex-M0+; this code
// runs on core 0 only), e.g. the Pico board with its 12 MHz crystal.
//
// Image: loaded into SRAM by the bootrom from a RAM-only UF2 (no flash, no
// second-stage boot loader; see docs/boards.md); entry.cpp is its first byte.
// Clock: init() runs XOSC 12 MHz -> PLL_SYS (VCO 1500 MHz, / 6 / 2) -> clk_sys
// 125 MHz, clk_peri = clk_sys. Log: UART0 (PL011) on GPIO0 (TX) / GPIO1 (RX),
// 115200 8N1. There is no RP2040 in QEMU: this board is built, not run, in CI.
// Board interface (adrc/board/board_api.hpp): init() starts the crystal, the
// PLL, clk_sys, clk_peri and UART0; clock_configured() is true if every
// oscillator, PLL and clock switch reported ready.
#pragma once

#include <cstdint>

#include "adrc/board/board_api.hpp"
#include "adrc/board/systick.hpp"

namespace adrc::board {

/// The clock tree init() configures (RP2040 datasheet 2.15, 2.16, 2.18).
struct ClockTree {
  std::uint32_t xosc_hz;
  std::uint32_t pll_refdiv;
  std::uint32_t pll_fbdiv;  ///< VCO = xosc / refdiv * fbdiv (750 ... 1600 MHz)
  std::uint32_t pll_postdiv1;
  std::uint32_t pll_postdiv2;
  std::uint32_t sysclk_hz;  ///< VCO / postdiv1 / postdiv2
  std::uint32_t peri_hz;    ///< clk_peri: clocks UART0
};

inline constexpr ClockTree kClock{12'000'000, 1, 125, 6, 2, 125'000'000, 125'000'000};
inline constexpr std::uint32_t kVcoHz = kClock.xosc_hz / kClock.pll_refdiv * kClock.pll_fbdiv;
static_assert(kVcoHz >= 750'000'000 && kVcoHz <= 1'600'000'000);
static_assert(kVcoHz / kClock.pll_postdiv1 / kClock.pll_postdiv2 == kClock.sysclk_hz);

inline constexpr const char* kBoardName = "rp2040";
inline constexpr std::uint32_t kCoreClockHz = kClock.sysclk_hz;
/// Rate of cycle_count(): the core clock (ARMv6-M has no DWT cycle counter).
inline constexpr std::uint32_t kCounterHz = kCoreClockHz;
inline constexpr std::uint32_t kLogBaud = 115'200;

}  // namespace adrc::board

// cycle_count(), cycle_counter_is_dwt(), start_tick() (tick rates 8 Hz ... 62.5 MHz),
// stop_tick(): SysTick counts the cycles.
#include "adrc/board/systick_counter.hpp"  // after kCoreClockHz, which it uses

