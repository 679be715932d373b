// Semihosting calls (Arm "Semihosting for AArch32 and AArch64", v2.0; on
// RISC-V the same calls through the trap of "RISC-V Semihosting", v0.2).
#include "adrc/board/semihosting.hpp"

namespace adrc::board::semihosting {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

std::uint32_t call(std::uint32_t operation, const void* argument) {
  std::uint32_t result = 0;
#if defined(__riscv)
  // The RISC-V semihosting trap: EBREAK between two marker instructions,
  // uncompressed and within one page (RISC-V Semihosting, v0.2).
  register std::uint32_t a0 asm("a0") = operation;
  register const void* a1 asm("a1") = argument;
  asm volatile(
      ".option push\n\t"
      ".option norvc\n\t"
      ".balign 16\n\t"
      "slli x0, x0, 0x1f\n\t"
      "ebreak\n\t"
      "srai x0, x0, 7\n\t"
      ".option pop"
      : "+r"(a0)
      : "r"(a1)
      : "memory");
  result = a0;
#else
  asm volatile(
      "mov r0, %1\n\t"
      "mov r1, %2\n\t"
      "bkpt 0xab\n\t"
      "mov %0, r0"
      : "=r"(result)
      : "r"(operation), "r"(argument)
      : "r0", "r1", "memory");
#endif
  return result;
}

}  // namespace

void write(const char* text) { static_cast<void>(call(kSysWrite0, text)); }

void write_uint(std::uint64_t value) {
  char digits[21];  // 2^64 - 1 has 20 digits
  char* p = digits + sizeof(digits) - 1;
  *p = '\0';
  do {
    *--p = static_cast<char>('0' + value % 10U);
    value /= 10U;
  } while (value != 0U);
  write(p);
}

void write_int(std::int64_t value) {
  if (value < 0) {
    write("-");
    // Negate in unsigned arithmetic: well defined for INT64_MIN as well.
    write_uint(0U - static_cast<std::uint64_t>(value));
  } else {
    write_uint(static_cast<std::uint64_t>(value));
  }
}

void write_hex(std::uint32_t value) {
  char text[11] = {'0', 'x'};
  for (int i = 0; i < 8; ++i) {
    const std::uint32_t nibble = (value >> (28 - 4 * i)) & 0xFU;
    text[2 + i] = static_cast<char>(nibble < 10U ? '0' + nibble : 'a' + nibble - 10U);
  }
  text[10] = '\0';
  write(text);
}

void exit(int status) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  static_cast<void>(call(kSysExitExtended, block));
  for (;;) {  // no semihosting host: nothing else to return to
  }
}

}  // namespace adrc::board::semihosting
