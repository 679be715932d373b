// MPS2+ AN505 board support (Arm Application Note AN505: memory map, UART0).
#include "board.hpp"

#include "adrc/board/cmsdk_uart.hpp"
#include "adrc/board/uart.hpp"

namespace adrc::board {
namespace {
constexpr std::uintptr_t kUart0 = 0x50200000;  // Secure alias of 0x40200000
}  // namespace

void init() { cmsdk_uart::init(kUart0, kCoreClockHz, kLogBaud); }

bool clock_configured() { return true; }

void log(const char* text) { cmsdk_uart::write(kUart0, text); }

bool uart::receive(std::uint8_t& byte) { return cmsdk_uart::get(kUart0, byte); }

void uart::transmit(std::uint8_t byte) { cmsdk_uart::put(kUart0, byte); }

}  // namespace adrc::board
