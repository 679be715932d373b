// MPS2+ AN505 vector table (Secure): 16 system entries and 92 interrupts
// (AN505 / SSE-200 interrupt map; QEMU's mps2-an505 has 92 external lines).
#include "adrc/board/vectors.hpp"

namespace {
constexpr std::size_t kIrqCount = 92;
}

[[gnu::section(".vectors"), gnu::used]] constexpr auto kVectorTable =
    adrc::board::make_vector_table<kIrqCount>();
