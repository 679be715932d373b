// QEMU RISC-V virt board support: UART0, an NS16550A (TI PC16550D data
// sheet: RBR / THR 0, FCR 2, LCR 3, LSR 5).
#include "board.hpp"

#include "adrc/board/uart.hpp"

namespace adrc::board {
namespace {

constexpr std::uintptr_t kUart0 = 0x10000000;
constexpr std::uintptr_t kThr = kUart0 + 0;
constexpr std::uintptr_t kRbr = kUart0 + 0;
constexpr std::uintptr_t kFcr = kUart0 + 2;
constexpr std::uintptr_t kLcr = kUart0 + 3;
constexpr std::uintptr_t kLsr = kUart0 + 5;
constexpr std::uint8_t kLcr8n1 = 0x03;
constexpr std::uint8_t kFcrFifoOn = 0x01;
constexpr std::uint8_t kLsrThrEmpty = 1U << 5;
constexpr std::uint8_t kLsrDataReady = 1U << 0;

volatile std::uint8_t& reg8(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint8_t*>(address); }

}  // namespace

// The baud rate divisor is left as reset: QEMU's UART ignores it (a real
// 16550 would need DLL/DLM for its input clock).
void init() {
  reg8(kLcr) = kLcr8n1;
  reg8(kFcr) = kFcrFifoOn;
}

bool clock_configured() { return true; }

void log(const char* text) {
  for (; *text != '\0'; ++text) {
    while ((reg8(kLsr) & kLsrThrEmpty) == 0U) {
    }
    reg8(kThr) = static_cast<std::uint8_t>(*text);
  }
}

bool uart::receive(std::uint8_t& byte) {
  if ((reg8(kLsr) & kLsrDataReady) == 0U) return false;
  byte = reg8(kRbr);
  return true;
}

void uart::transmit(std::uint8_t byte) {
  while ((reg8(kLsr) & kLsrThrEmpty) == 0U) {
  }
  reg8(kThr) = byte;
}

}  // namespace adrc::board
