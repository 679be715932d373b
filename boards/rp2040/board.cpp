// RP2040 board support (RP2040 datasheet: 2.14 resets, 2.15 clocks, 2.16
// XOSC, 2.18 PLL, 2.19 GPIO, 4.2 UART). Not runnable in QEMU, which has no
// RP2040 machine; the register sequences follow the datasheet's.
#include "board.hpp"

#include "adrc/board/cortex_m.hpp"
#include "adrc/board/uart.hpp"

namespace adrc::board {
namespace {

using cortex_m::reg;

constexpr std::uintptr_t kAtomicSet = 0x2000;  // register alias: write 1s to set
constexpr std::uintptr_t kAtomicClr = 0x3000;  // register alias: write 1s to clear

constexpr std::uintptr_t kResets = 0x4000C000;
constexpr std::uintptr_t kResetsReset = kResets + 0x0;
constexpr std::uintptr_t kResetsDone = kResets + 0x8;
constexpr std::uint32_t kResetIoBank0 = 1U << 5;
constexpr std::uint32_t kResetPadsBank0 = 1U << 8;
constexpr std::uint32_t kResetPllSys = 1U << 12;
constexpr std::uint32_t kResetUart0 = 1U << 22;

constexpr std::uintptr_t kXosc = 0x40024000;
constexpr std::uintptr_t kXoscCtrl = kXosc + 0x00;
constexpr std::uintptr_t kXoscStatus = kXosc + 0x04;
constexpr std::uintptr_t kXoscStartup = kXosc + 0x0C;
constexpr std::uint32_t kXoscEnable1To15Mhz = (0xFABU << 12) | 0xAA0U;
constexpr std::uint32_t kXoscStable = 1U << 31;
// Start-up delay in units of 256 crystal periods: about 1 ms.
constexpr std::uint32_t kXoscStartupDelay = (kClock.xosc_hz / 1000U + 255U) / 256U;

constexpr std::uintptr_t kClocks = 0x40008000;
constexpr std::uintptr_t kClkRefCtrl = kClocks + 0x30;
constexpr std::uintptr_t kClkRefSelected = kClocks + 0x38;
constexpr std::uintptr_t kClkSysCtrl = kClocks + 0x3C;
constexpr std::uintptr_t kClkSysSelected = kClocks + 0x44;
constexpr std::uintptr_t kClkPeriCtrl = kClocks + 0x48;
constexpr std::uintptr_t kClkSysResusCtrl = kClocks + 0x78;
constexpr std::uint32_t kClkRefSrcXosc = 2U;
constexpr std::uint32_t kClkSysSrcAux = 1U;  // AUXSRC 0 = pll_sys
constexpr std::uint32_t kClkPeriEnable = 1U << 11;  // AUXSRC 0 = clk_sys

constexpr std::uintptr_t kPllSys = 0x40028000;
constexpr std::uintptr_t kPllCs = kPllSys + 0x0;
constexpr std::uintptr_t kPllPwr = kPllSys + 0x4;
constexpr std::uintptr_t kPllFbdiv = kPllSys + 0x8;
constexpr std::uintptr_t kPllPrim = kPllSys + 0xC;
constexpr std::uint32_t kPllLock = 1U << 31;
constexpr std::uint32_t kPllPwrPd = 1U << 0;
constexpr std::uint32_t kPllPwrPostdivpd = 1U << 3;
constexpr std::uint32_t kPllPwrVcopd = 1U << 5;

constexpr std::uintptr_t kIoBank0 = 0x40014000;
constexpr std::uintptr_t kGpio0Ctrl = kIoBank0 + 0x04;
constexpr std::uintptr_t kGpio1Ctrl = kIoBank0 + 0x0C;
constexpr std::uint32_t kFuncselUart = 2U;

constexpr std::uintptr_t kUart0 = 0x40034000;
constexpr std::uintptr_t kUartDr = kUart0 + 0x00;
constexpr std::uintptr_t kUartFr = kUart0 + 0x18;
constexpr std::uintptr_t kUartIbrd = kUart0 + 0x24;
constexpr std::uintptr_t kUartFbrd = kUart0 + 0x28;
constexpr std::uintptr_t kUartLcrH = kUart0 + 0x2C;
constexpr std::uintptr_t kUartCr = kUart0 + 0x30;
constexpr std::uint32_t kUartFrTxff = 1U << 5;
constexpr std::uint32_t kUartFrRxfe = 1U << 4;
constexpr std::uint32_t kUartLcrH8BitsFifo = (3U << 5) | (1U << 4);
constexpr std::uint32_t kUartCrEnableTxRx = (1U << 0) | (1U << 8) | (1U << 9);

// PL011 divisor clk_peri / (16 baud) in 16.6 fixed point, rounded.
constexpr std::uint32_t kBaudDiv64 = (4U * kClock.peri_hz + kLogBaud / 2U) / kLogBaud;
constexpr std::uint32_t kUartIbrdValue = kBaudDiv64 >> 6;
constexpr std::uint32_t kUartFbrdValue = kBaudDiv64 & 0x3FU;
static_assert(kUartIbrdValue == 67 && kUartFbrdValue == 52, "115200 Bd from 125 MHz");

constexpr std::uint32_t kReadyPolls = 1'000'000;

bool g_clock_configured = false;

bool wait_for(std::uintptr_t address, std::uint32_t mask, std::uint32_t value) {
  for (std::uint32_t i = 0; i < kReadyPolls; ++i) {
    if ((reg(address) & mask) == value) return true;
  }
  return false;
}

bool unreset(std::uint32_t blocks) {
  reg(kResetsReset + kAtomicClr) = blocks;
  return wait_for(kResetsDone, blocks, blocks);
}

bool init_clocks() {
  reg(kClkSysResusCtrl) = 0U;
  reg(kXoscStartup) = kXoscStartupDelay;
  reg(kXoscCtrl) = kXoscEnable1To15Mhz;
  if (!wait_for(kXoscStatus, kXoscStable, kXoscStable)) return false;
  // clk_ref from XOSC; clk_sys from clk_ref while the PLL is (re)programmed.
  reg(kClkRefCtrl) = kClkRefSrcXosc;
  if (!wait_for(kClkRefSelected, 0x7U, 1U << kClkRefSrcXosc)) return false;
  reg(kClkSysCtrl + kAtomicClr) = kClkSysSrcAux;
  if (!wait_for(kClkSysSelected, 0x3U, 1U << 0)) return false;

  reg(kResetsReset + kAtomicSet) = kResetPllSys;
  if (!unreset(kResetPllSys)) return false;
  reg(kPllCs) = kClock.pll_refdiv;
  reg(kPllFbdiv) = kClock.pll_fbdiv;
  reg(kPllPwr + kAtomicClr) = kPllPwrPd | kPllPwrVcopd;
  if (!wait_for(kPllCs, kPllLock, kPllLock)) return false;
  reg(kPllPrim) = (kClock.pll_postdiv1 << 16) | (kClock.pll_postdiv2 << 12);
  reg(kPllPwr + kAtomicClr) = kPllPwrPostdivpd;

  // The aux mux glitches: set it (pll_sys = 0) while clk_ref is selected,
  // then switch the glitchless mux.
  reg(kClkSysCtrl) = 0U;
  reg(kClkSysCtrl) = kClkSysSrcAux;
  if (!wait_for(kClkSysSelected, 0x3U, 1U << 1)) return false;
  reg(kClkPeriCtrl) = 0U;  // AUXSRC may change only while disabled
  reg(kClkPeriCtrl) = kClkPeriEnable;
  return true;
}

void init_uart0() {
  static_cast<void>(unreset(kResetIoBank0 | kResetPadsBank0 | kResetUart0));
  reg(kUartIbrd) = kUartIbrdValue;
  reg(kUartFbrd) = kUartFbrdValue;
  reg(kUartLcrH) = kUartLcrH8BitsFifo;  // also latches IBRD and FBRD
  reg(kUartCr) = kUartCrEnableTxRx;
  reg(kGpio0Ctrl) = kFuncselUart;
  reg(kGpio1Ctrl) = kFuncselUart;
}

}  // namespace

void init() {
  g_clock_configured = init_clocks();
  init_uart0();
}

bool clock_configured() { return g_clock_configured; }

void log(const char* text) {
  for (; *text != '\0'; ++text) {
    while ((reg(kUartFr) & kUartFrTxff) != 0U) {
    }
    reg(kUartDr) = static_cast<std::uint8_t>(*text);
  }
}

// RXFE clear: the receive FIFO holds a byte; DR bits 11:8 are its error
// flags (framing, parity, break, overrun), left to the protocol's CRC.
bool uart::receive(std::uint8_t& byte) {
  if ((reg(kUartFr) & kUartFrRxfe) != 0U) return false;
  byte = static_cast<std::uint8_t>(reg(kUartDr));
  return true;
}

void uart::transmit(std::uint8_t byte) {
  while ((reg(kUartFr) & kUartFrTxff) != 0U) {
  }
  reg(kUartDr) = byte;
}

}  // namespace adrc::board
