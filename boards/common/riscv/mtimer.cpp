// The machine-timer tick (adrc/board/mtimer.hpp): CLINT registers of hart 0.
#include "adrc/board/mtimer.hpp"

#include <atomic>

#include "adrc/board/riscv.hpp"

namespace adrc::board::mtimer {
namespace {

using riscv::reg;

// The SiFive CLINT at 0x02000000 (QEMU virt and sifive_e).
constexpr std::uintptr_t kClint = 0x02000000;
constexpr std::uintptr_t kMtimecmpLo = kClint + 0x4000;
constexpr std::uintptr_t kMtimecmpHi = kClint + 0x4004;
constexpr std::uintptr_t kMtimeLo = kClint + 0xBFF8;
constexpr std::uintptr_t kMtimeHi = kClint + 0xBFFC;

// Written by main with the tick stopped, read by the interrupt.
std::uint32_t g_period_counts = 0;
TickHandler g_handler = nullptr;
// The next compare value (64 bits): written by main before the start and by
// the interrupt afterwards.
std::uint64_t g_next_compare = 0;
std::atomic<std::uint32_t> g_ticks{0};

std::uint64_t mtime64() {
  for (;;) {  // the high word may change between the two reads
    const std::uint32_t hi = reg(kMtimeHi);
    const std::uint32_t lo = reg(kMtimeLo);
    if (reg(kMtimeHi) == hi) return (static_cast<std::uint64_t>(hi) << 32) | lo;
  }
}

void set_compare(std::uint64_t value) {
  // No spurious interrupt while the two halves are written: high first to
  // the maximum, then low, then high (the privileged spec's sequence).
  reg(kMtimecmpHi) = 0xFFFFFFFFU;
  reg(kMtimecmpLo) = static_cast<std::uint32_t>(value);
  reg(kMtimecmpHi) = static_cast<std::uint32_t>(value >> 32);
}

}  // namespace

std::uint32_t now() { return reg(kMtimeLo); }

bool start(std::uint32_t period_counts, TickHandler handler) {
  if (period_counts < 2U) return false;
  stop();
  g_period_counts = period_counts;
  g_handler = handler;
  g_ticks.store(0U, std::memory_order_relaxed);
  g_next_compare = mtime64() + period_counts;
  set_compare(g_next_compare);
  riscv::enable_timer_interrupt();
  riscv::enable_interrupts();
  return true;
}

void stop() {
  riscv::disable_timer_interrupt();
  set_compare(~std::uint64_t{0});  // no pending timer interrupt left
}

std::uint32_t tick_count() { return g_ticks.load(std::memory_order_relaxed); }

}  // namespace adrc::board::mtimer

// Called by the trap handler (riscv/startup.cpp) for the machine-timer
// interrupt; the next compare is one period after the last, so the period
// does not drift with the handler's latency.
extern "C" void adrc_machine_timer_handler() noexcept {
  using namespace adrc::board::mtimer;
  g_next_compare += g_period_counts;
  set_compare(g_next_compare);
  g_ticks.store(g_ticks.load(std::memory_order_relaxed) + 1U, std::memory_order_relaxed);
  if (g_handler != nullptr) g_handler(now());
}
