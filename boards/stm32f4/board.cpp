// STM32F405 board support (register addresses and bits from RM0090).
#include "board.hpp"

#include "adrc/board/cortex_m.hpp"
#include "adrc/board/uart.hpp"

namespace adrc::board {
namespace {

using cortex_m::reg;

constexpr std::uintptr_t kRcc = 0x40023800;
constexpr std::uintptr_t kRccCr = kRcc + 0x00;
constexpr std::uintptr_t kRccPllcfgr = kRcc + 0x04;
constexpr std::uintptr_t kRccCfgr = kRcc + 0x08;
constexpr std::uintptr_t kRccAhb1enr = kRcc + 0x30;
constexpr std::uintptr_t kRccApb2enr = kRcc + 0x44;
constexpr std::uintptr_t kFlashAcr = 0x40023C00;
constexpr std::uintptr_t kGpioa = 0x40020000;
constexpr std::uintptr_t kGpioaModer = kGpioa + 0x00;
constexpr std::uintptr_t kGpioaAfrh = kGpioa + 0x24;
constexpr std::uintptr_t kUsart1 = 0x40011000;
constexpr std::uintptr_t kUsart1Sr = kUsart1 + 0x00;
constexpr std::uintptr_t kUsart1Dr = kUsart1 + 0x04;
constexpr std::uintptr_t kUsart1Brr = kUsart1 + 0x08;
constexpr std::uintptr_t kUsart1Cr1 = kUsart1 + 0x0C;

constexpr std::uint32_t kRccCrHsirdy = 1U << 1;
constexpr std::uint32_t kRccCrPllon = 1U << 24;
constexpr std::uint32_t kRccCrPllrdy = 1U << 25;
constexpr std::uint32_t kRccCfgrSwPll = 2U;
constexpr std::uint32_t kRccCfgrSwsPll = 2U << 2;
constexpr std::uint32_t kRccCfgrPpre1Div4 = 5U << 10;
constexpr std::uint32_t kRccCfgrPpre2Div2 = 4U << 13;
constexpr std::uint32_t kFlashAcrCaches = (1U << 8) | (1U << 9) | (1U << 10);  // PRFTEN ICEN DCEN
constexpr std::uint32_t kUsartSrTxe = 1U << 7;
constexpr std::uint32_t kUsartSrRxne = 1U << 5;
constexpr std::uint32_t kUsartCr1Ue = 1U << 13;
constexpr std::uint32_t kUsartCr1Te = 1U << 3;
constexpr std::uint32_t kUsartCr1Re = 1U << 2;

// Oversampling by 16: BRR holds f_ck / baud with 4 fractional bits.
constexpr std::uint32_t kUsart1BrrValue = (kClock.apb2_hz + kLogBaud / 2U) / kLogBaud;
static_assert(kUsart1BrrValue == 0x2D9, "115200 Bd from 84 MHz: USARTDIV 45 + 9/16");

// Ready bits settle within microseconds on silicon; QEMU never sets them.
constexpr std::uint32_t kReadyPolls = 100'000;

bool g_clock_configured = false;
bool g_dwt_running = false;

bool wait_for(std::uintptr_t address, std::uint32_t mask, std::uint32_t value) {
  for (std::uint32_t i = 0; i < kReadyPolls; ++i) {
    if ((reg(address) & mask) == value) return true;
  }
  return false;
}

bool init_clock() {
  if (!wait_for(kRccCr, kRccCrHsirdy, kRccCrHsirdy)) return false;
  reg(kFlashAcr) = kFlashAcrCaches | kClock.flash_wait_states;
  reg(kRccPllcfgr) = kClock.pll_m | (kClock.pll_n << 6) | (((kClock.pll_p / 2U) - 1U) << 16) |
                     (kClock.pll_q << 24);  // PLLSRC = 0: HSI
  reg(kRccCr) = reg(kRccCr) | kRccCrPllon;
  if (!wait_for(kRccCr, kRccCrPllrdy, kRccCrPllrdy)) return false;
  reg(kRccCfgr) = kRccCfgrPpre1Div4 | kRccCfgrPpre2Div2;  // APB limits before the switch
  reg(kRccCfgr) = kRccCfgrPpre1Div4 | kRccCfgrPpre2Div2 | kRccCfgrSwPll;
  return wait_for(kRccCfgr, 3U << 2, kRccCfgrSwsPll);
}

void init_usart1() {
  reg(kRccAhb1enr) = reg(kRccAhb1enr) | (1U << 0);  // GPIOA
  reg(kRccApb2enr) = reg(kRccApb2enr) | (1U << 4);  // USART1
  // PA9, PA10: alternate function 7.
  reg(kGpioaModer) = (reg(kGpioaModer) & ~(0xFU << 18)) | (0xAU << 18);
  reg(kGpioaAfrh) = (reg(kGpioaAfrh) & ~0xFF0U) | 0x770U;
  reg(kUsart1Brr) = kUsart1BrrValue;
  reg(kUsart1Cr1) = kUsartCr1Ue | kUsartCr1Te | kUsartCr1Re;
}

bool init_dwt() {
  reg(cortex_m::kDemcr) = reg(cortex_m::kDemcr) | (1U << 24);  // TRCENA
  reg(cortex_m::kDwtCyccnt) = 0U;
  reg(cortex_m::kDwtCtrl) = reg(cortex_m::kDwtCtrl) | 1U;  // CYCCNTENA
  const std::uint32_t first = reg(cortex_m::kDwtCyccnt);
  asm volatile("nop\n\tnop\n\tnop\n\tnop");
  return reg(cortex_m::kDwtCyccnt) != first;
}

}  // namespace

void init() {
  g_clock_configured = init_clock();
  init_usart1();
  g_dwt_running = init_dwt();
}

bool clock_configured() { return g_clock_configured; }

void log(const char* text) {
  for (; *text != '\0'; ++text) {
    while ((reg(kUsart1Sr) & kUsartSrTxe) == 0U) {
    }
    reg(kUsart1Dr) = static_cast<std::uint8_t>(*text);
  }
}

// RXNE set: DR holds a byte; reading DR clears RXNE (and, after a read of
// SR, the overrun flag ORE: a byte lost to an overrun shows up as a bad frame).
bool uart::receive(std::uint8_t& byte) {
  if ((reg(kUsart1Sr) & kUsartSrRxne) == 0U) return false;
  byte = static_cast<std::uint8_t>(reg(kUsart1Dr));
  return true;
}

void uart::transmit(std::uint8_t byte) {
  while ((reg(kUsart1Sr) & kUsartSrTxe) == 0U) {
  }
  reg(kUsart1Dr) = byte;
}

std::uint32_t cycle_count() {
  return g_dwt_running ? reg(cortex_m::kDwtCyccnt) : systick::now();
}

bool cycle_counter_is_dwt() { return g_dwt_running; }

}  // namespace adrc::board
