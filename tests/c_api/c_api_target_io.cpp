// tests/c_api/c_api_target_io.cpp: semihosting output for the C firmware test.
#include <cstdint>

#include "adrc/board/semihosting.hpp"

extern "C" void c_api_target_write(const char* text) { adrc::board::semihosting::write(text); }
extern "C" void c_api_target_write_hex(std::uint32_t value) { adrc::board::semihosting::write_hex(value); }
