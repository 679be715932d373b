// SysTick tick and extended counter.
#include "adrc/board/systick.hpp"

#include <atomic>

#include "adrc/board/cortex_m.hpp"

namespace adrc::board::systick {
namespace {

using cortex_m::reg;

// Written by main with the tick stopped, read by the interrupt.
std::uint32_t g_period_counts = 0;
TickHandler g_handler = nullptr;
CounterFn g_counter = now;
// Written by the SysTick interrupt only; read anywhere (single core).
std::atomic<std::uint32_t> g_base_counts{0};
std::atomic<std::uint32_t> g_ticks{0};

bool systick_pending() { return (reg(cortex_m::kScbIcsr) & cortex_m::kIcsrPendstset) != 0U; }

}  // namespace

bool start(std::uint32_t period_counts, TickHandler handler, CounterFn counter) {
  if (period_counts < 2U || period_counts - 1U > cortex_m::kSysTickMaxReload) return false;
  stop();
  g_period_counts = period_counts;
  g_handler = handler;
  g_counter = counter != nullptr ? counter : now;
  g_base_counts.store(0U, std::memory_order_relaxed);
  g_ticks.store(0U, std::memory_order_relaxed);
  reg(cortex_m::kSysTickRvr) = period_counts - 1U;
  reg(cortex_m::kSysTickCvr) = 0U;  // any write clears the count
  reg(cortex_m::kSysTickCsr) =
      cortex_m::kSysTickClkSourceCpu | cortex_m::kSysTickTickint | cortex_m::kSysTickEnable;
  return true;
}

void stop() {
  reg(cortex_m::kSysTickCsr) = 0U;
  reg(cortex_m::kScbIcsr) = 1U << 25;  // PENDSTCLR: drop a pending tick
}

std::uint32_t now() {
  for (;;) {
    const std::uint32_t base = g_base_counts.load(std::memory_order_relaxed);
    const bool pending_before = systick_pending();
    const std::uint32_t value = reg(cortex_m::kSysTickCvr);
    const bool pending = systick_pending();
    if (pending != pending_before || base != g_base_counts.load(std::memory_order_relaxed)) {
      continue;  // reloaded, or the interrupt ran, between the reads
    }
    // The count runs reload ... 1, 0 and pends on reaching 0, so 0 is the
    // start of a period and `value` is period - value cycles into it.
    const std::uint32_t phase = value == 0U ? 0U : g_period_counts - value;
    return base + phase + (pending ? g_period_counts : 0U);
  }
}

std::uint32_t tick_count() { return g_ticks.load(std::memory_order_relaxed); }

}  // namespace adrc::board::systick

extern "C" void SysTick_Handler() noexcept {
  using namespace adrc::board::systick;
  g_base_counts.store(g_base_counts.load(std::memory_order_relaxed) + g_period_counts,
                      std::memory_order_relaxed);
  g_ticks.store(g_ticks.load(std::memory_order_relaxed) + 1U, std::memory_order_relaxed);
  if (g_handler != nullptr) g_handler(g_counter());
}
