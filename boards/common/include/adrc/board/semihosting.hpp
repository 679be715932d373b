// adrc/board/semihosting.hpp: the few Arm semihosting calls the target tests
// need (text out, exit status), without newlib's stdio (which pulls malloc).
//
// Semihosting traps to a debugger or to QEMU (-semihosting-config
// enable=on,target=native) through `bkpt 0xab` (RISC-V: `ebreak` between two
// marker instructions). On a board with no debugger
// attached the trap is a HardFault: use board::log() there, not this.
// Not reentrant: call from one context at a time (main, or a fault handler).
#pragma once

#include <cstdint>

namespace adrc::board::semihosting {

/// Writes a NUL-terminated string to the host's standard output.
void write(const char* text);

/// Writes a signed integer in decimal.
void write_int(std::int64_t value);

/// Writes an unsigned integer in decimal.
void write_uint(std::uint64_t value);

/// Writes "0x" and 8 hex digits.
void write_hex(std::uint32_t value);

/// Ends the program: the host process (QEMU) exits with `status`
/// (SYS_EXIT_EXTENDED with ADP_Stopped_ApplicationExit). 0 means success.
[[noreturn]] void exit(int status);

}  // namespace adrc::board::semihosting
