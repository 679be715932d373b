// adrc/board/uart.hpp: byte-wise access to the board's log UART, for binary
// protocols (the PIL image: pil/). log() writes text and stops
// at a NUL; these move any byte. Every board implements both in its
// board.cpp, on the port its header names as the log port (same pins, same
// baud rate); init() has enabled the receiver as well.
#pragma once

#include <cstdint>

namespace adrc::board::uart {

/// Takes one received byte if the receiver holds one; returns false at once
/// otherwise (polled, never blocks). Main context.
[[nodiscard]] bool receive(std::uint8_t& byte);

/// Sends one byte, waiting while the transmitter is full (polled). Main context.
void transmit(std::uint8_t byte);

}  // namespace adrc::board::uart
