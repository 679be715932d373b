// boards/stm32f4/board.hpp: STM32F405 (Cortex-M4F), as on the Netduino Plus 2
// and as QEMU's netduinoplus2 models it.
//
// Clock: init() runs the PLL from the 16 MHz HSI to 168 MHz (no crystal
// needed). QEMU models no RCC: its registers read 0, the PLL never reports
// lock, and the core runs at 168 MHz anyway (clock_configured() says false).
// Log: USART1 on PA9 (TX) / PA10 (RX), 115200 8N1; QEMU's first -serial.
// Board interface (adrc/board/board_api.hpp): init() sets up the clock tree,
// flash wait states, USART1 and the DWT cycle counter; clock_configured() is
// true if the PLL locked and SYSCLK switched to it (false on QEMU).
#pragma once

#include <cstdint>

#include "adrc/board/board_api.hpp"
#include "adrc/board/systick.hpp"

namespace adrc::board {

/// The clock tree init() configures (RM0090 section 6): HSI / M * N / P.
struct ClockTree {
  std::uint32_t hsi_hz;
  std::uint32_t pll_m;  ///< VCO input = hsi / m = 1 MHz
  std::uint32_t pll_n;  ///< VCO output = 336 MHz
  std::uint32_t pll_p;  ///< SYSCLK = VCO / p
  std::uint32_t pll_q;  ///< 48 MHz domain = VCO / q
  std::uint32_t sysclk_hz;
  std::uint32_t apb1_hz;  ///< AHB / 4 (max 42 MHz)
  std::uint32_t apb2_hz;  ///< AHB / 2 (max 84 MHz), clocks USART1
  std::uint32_t flash_wait_states;  ///< 5 at 168 MHz and 2.7-3.6 V
};

inline constexpr ClockTree kClock{16'000'000, 16, 336, 2, 7, 168'000'000, 42'000'000, 84'000'000, 5};
static_assert(kClock.hsi_hz / kClock.pll_m * kClock.pll_n / kClock.pll_p == kClock.sysclk_hz);
static_assert(kClock.hsi_hz / kClock.pll_m * kClock.pll_n / kClock.pll_q == 48'000'000);

inline constexpr const char* kBoardName = "stm32f4";
inline constexpr std::uint32_t kCoreClockHz = kClock.sysclk_hz;
/// Rate of cycle_count(): the core clock (DWT or SysTick, both count cycles).
inline constexpr std::uint32_t kCounterHz = kCoreClockHz;
inline constexpr std::uint32_t kLogBaud = 115'200;

/// Free-running core-cycle counter (wraps modulo 2^32): the DWT cycle counter
/// where it runs, else the SysTick-extended count (then valid only while the
/// tick runs). Callable from main and from interrupts.
[[nodiscard]] std::uint32_t cycle_count();

/// True if cycle_count() reads the DWT (false on QEMU, whose DWT reads 0).
[[nodiscard]] bool cycle_counter_is_dwt();

/// Starts the SysTick tick at tick_hz (kCoreClockHz / tick_hz must be an
/// integer in 2 ... 2^24, so 11 Hz ... 84 MHz), calling handler(cycle_count())
/// from the SysTick interrupt. Returns false, doing nothing, otherwise.
[[nodiscard]] inline bool start_tick(std::uint32_t tick_hz, systick::TickHandler handler) {
  return systick::start_at(kCoreClockHz, tick_hz, handler, cycle_count);
}

/// Stops the tick. Main context.
inline void stop_tick() { systick::stop(); }

}  // namespace adrc::board
