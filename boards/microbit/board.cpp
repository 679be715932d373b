// nRF51822 board support (nRF51 Series Reference Manual v3.0: CLOCK, UART).
#include "board.hpp"

#include "adrc/board/cortex_m.hpp"
#include "adrc/board/uart.hpp"

namespace adrc::board {
namespace {

using cortex_m::reg;

constexpr std::uintptr_t kClockTasksHfclkstart = 0x40000000;
constexpr std::uintptr_t kClockEventsHfclkstarted = 0x40000100;
constexpr std::uintptr_t kUart0 = 0x40002000;
constexpr std::uintptr_t kUartTasksStartrx = kUart0 + 0x000;
constexpr std::uintptr_t kUartTasksStarttx = kUart0 + 0x008;
constexpr std::uintptr_t kUartEventsRxdrdy = kUart0 + 0x108;
constexpr std::uintptr_t kUartEventsTxdrdy = kUart0 + 0x11C;
constexpr std::uintptr_t kUartEnable = kUart0 + 0x500;
constexpr std::uintptr_t kUartPseltxd = kUart0 + 0x50C;
constexpr std::uintptr_t kUartPselrxd = kUart0 + 0x514;
constexpr std::uintptr_t kUartRxd = kUart0 + 0x518;
constexpr std::uintptr_t kUartTxd = kUart0 + 0x51C;
constexpr std::uintptr_t kUartBaudrate = kUart0 + 0x524;
constexpr std::uint32_t kUartEnableValue = 4;
constexpr std::uint32_t kBaud115200 = 0x01D7E000;
constexpr std::uint32_t kTxPin = 24;
constexpr std::uint32_t kRxPin = 25;
// The crystal starts within about a millisecond; QEMU never reports it.
constexpr std::uint32_t kReadyPolls = 20'000;

bool g_clock_configured = false;

bool start_hfxo() {
  reg(kClockEventsHfclkstarted) = 0U;
  reg(kClockTasksHfclkstart) = 1U;
  for (std::uint32_t i = 0; i < kReadyPolls; ++i) {
    if (reg(kClockEventsHfclkstarted) != 0U) return true;
  }
  return false;
}

}  // namespace

void init() {
  g_clock_configured = start_hfxo();
  reg(kUartPseltxd) = kTxPin;
  reg(kUartPselrxd) = kRxPin;
  reg(kUartBaudrate) = kBaud115200;
  reg(kUartEnable) = kUartEnableValue;
  reg(kUartTasksStarttx) = 1U;
  reg(kUartTasksStartrx) = 1U;
}

bool clock_configured() { return g_clock_configured; }

void log(const char* text) {
  for (; *text != '\0'; ++text) {
    reg(kUartEventsTxdrdy) = 0U;
    reg(kUartTxd) = static_cast<std::uint8_t>(*text);
    while (reg(kUartEventsTxdrdy) == 0U) {
    }
  }
}

// RXDRDY: RXD holds a byte. The event is cleared before RXD is read (nRF51
// Reference Manual, UART "Reception"): the read moves the next byte of the
// receive FIFO into RXD and raises the event again.
bool uart::receive(std::uint8_t& byte) {
  if (reg(kUartEventsRxdrdy) == 0U) return false;
  reg(kUartEventsRxdrdy) = 0U;
  byte = static_cast<std::uint8_t>(reg(kUartRxd));
  return true;
}

void uart::transmit(std::uint8_t byte) {
  reg(kUartEventsTxdrdy) = 0U;
  reg(kUartTxd) = byte;
  while (reg(kUartEventsTxdrdy) == 0U) {
  }
}

}  // namespace adrc::board
