// adrc/board/vectors.hpp: the exception handlers every board shares (CMSIS
// names, so that they read like any Cortex-M project) and a constexpr builder
// for a board's vector table. startup.cpp defines the handlers; a handler a
// board does not define (weak) ends in Default_Handler, which exits non-zero.
#pragma once

#include <array>
#include <cstddef>

extern "C" {
using AdrcHandler = void (*)();
extern char __stack_top;  // from the linker script: initial main stack pointer

[[noreturn]] void Reset_Handler() noexcept;
void NMI_Handler() noexcept;
void HardFault_Handler() noexcept;
void MemManage_Handler() noexcept;
void BusFault_Handler() noexcept;
void UsageFault_Handler() noexcept;
void SVC_Handler() noexcept;
void DebugMon_Handler() noexcept;
void PendSV_Handler() noexcept;
void SysTick_Handler() noexcept;
void Default_Handler() noexcept;
}

namespace adrc::board {

/// A Cortex-M vector table: initial SP, 15 system exceptions, irq_count IRQs.
template <std::size_t irq_count>
struct VectorTable {
  const void* initial_stack;
  std::array<AdrcHandler, 15> core;
  std::array<AdrcHandler, irq_count> irq;
};

/// The table with the shared handlers and every IRQ on Default_Handler.
/// Reserved slots (and those ARMv6-M lacks) hold 0 or an unused handler.
template <std::size_t irq_count>
constexpr VectorTable<irq_count> make_vector_table() {
  VectorTable<irq_count> table{&__stack_top,
                               {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler,
                                BusFault_Handler, UsageFault_Handler, nullptr, nullptr, nullptr,
                                nullptr, SVC_Handler, DebugMon_Handler, nullptr, PendSV_Handler,
                                SysTick_Handler},
                               {}};
  for (auto& handler : table.irq) handler = Default_Handler;
  return table;
}

}  // namespace adrc::board
