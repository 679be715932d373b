// STM32F405 vector table: 16 system entries and 82 interrupts (RM0090 table 61).
#include "adrc/board/vectors.hpp"

namespace {
constexpr std::size_t kIrqCount = 82;
}

[[gnu::section(".vectors"), gnu::used]] constexpr auto kVectorTable =
    adrc::board::make_vector_table<kIrqCount>();
