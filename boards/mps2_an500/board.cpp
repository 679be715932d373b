// MPS2 AN500 board support (Arm Application Note AN500: memory map, UART0).
#include "board.hpp"

#include "adrc/board/cmsdk_uart.hpp"

namespace adrc::board {
namespace {
constexpr std::uintptr_t kUart0 = 0x40004000;
}  // namespace

void init() { cmsdk_uart::init(kUart0, kCoreClockHz, kLogBaud); }

bool clock_configured() { return true; }

void log(const char* text) { cmsdk_uart::write(kUart0, text); }

}  // namespace adrc::board
