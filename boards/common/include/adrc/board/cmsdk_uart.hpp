// adrc/board/cmsdk_uart.hpp: the Arm CMSDK APB UART of the MPS2 FPGA images
// (AN385, AN500, AN505), polled (Arm CoreLink SDK Technical
// Reference Manual, "APB UART": DATA 0x00, STATE 0x04, CTRL 0x08, BAUDDIV 0x10).
#pragma once

#include <cstdint>

#include "adrc/board/cortex_m.hpp"

namespace adrc::board::cmsdk_uart {

inline constexpr std::uintptr_t kData = 0x00;
inline constexpr std::uintptr_t kState = 0x04;
inline constexpr std::uintptr_t kCtrl = 0x08;
inline constexpr std::uintptr_t kBauddiv = 0x10;
inline constexpr std::uint32_t kStateTxFull = 1U << 0;
inline constexpr std::uint32_t kStateRxFull = 1U << 1;
inline constexpr std::uint32_t kCtrlTxEnable = 1U << 0;
inline constexpr std::uint32_t kCtrlRxEnable = 1U << 1;

/// BAUDDIV = pclk / baud (at least 16), then the transmitter and the receiver on.
inline void init(std::uintptr_t base, std::uint32_t pclk_hz, std::uint32_t baud) {
  cortex_m::reg(base + kBauddiv) = pclk_hz / baud;
  cortex_m::reg(base + kCtrl) = kCtrlTxEnable | kCtrlRxEnable;
}

/// Writes text, waiting while the transmit buffer is full. Main context.
inline void write(std::uintptr_t base, const char* text) {
  for (; *text != '\0'; ++text) {
    while ((cortex_m::reg(base + kState) & kStateTxFull) != 0U) {
    }
    cortex_m::reg(base + kData) = static_cast<std::uint8_t>(*text);
  }
}

/// Sends one byte, waiting while the transmit buffer is full. Main context.
inline void put(std::uintptr_t base, std::uint8_t byte) {
  while ((cortex_m::reg(base + kState) & kStateTxFull) != 0U) {
  }
  cortex_m::reg(base + kData) = byte;
}

/// Takes the received byte if the receive buffer holds one. Main context.
inline bool get(std::uintptr_t base, std::uint8_t& byte) {
  if ((cortex_m::reg(base + kState) & kStateRxFull) == 0U) return false;
  byte = static_cast<std::uint8_t>(cortex_m::reg(base + kData));
  return true;
}

}  // namespace adrc::board::cmsdk_uart
