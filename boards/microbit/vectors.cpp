// nRF51 vector table: 16 system entries and 32 interrupts.
#include "adrc/board/vectors.hpp"

namespace {
constexpr std::size_t kIrqCount = 32;
}

[[gnu::section(".vectors"), gnu::used]] constexpr auto kVectorTable =
    adrc::board::make_vector_table<kIrqCount>();
