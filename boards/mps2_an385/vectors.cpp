// MPS2 AN385 vector table: 16 system entries and 32 interrupts (AN385, the
// interrupt map; QEMU's mps2-an385 has 32 external lines).
#include "adrc/board/vectors.hpp"

namespace {
constexpr std::size_t kIrqCount = 32;
}

[[gnu::section(".vectors"), gnu::used]] constexpr auto kVectorTable =
    adrc::board::make_vector_table<kIrqCount>();
