// boards/riscv_virt/board.hpp: QEMU's RISC-V virt machine with one RV32 hart
// in machine mode: the stand-in for RV32IMC / RV32IMAC firmware (ESP32-C3 /
// C6, RP2350's Hazard3 cores, GD32VF103, CH32V), which QEMU does not model.
//
// Image: loaded into RAM at 0x80000000 and entered there (`-bios none`).
// Timer: the CLINT's mtime at 10 MHz (the machine's timebase) is the tick
// and the board's counter; minstret counts instructions (free_counter.hpp).
// Log: UART0 (NS16550A at 0x10000000); QEMU's first -serial.
// Board interface (adrc/board/board_api.hpp): init() sets up UART0 (8N1, FIFO
// on); clock_configured() is always true: there is no clock tree to configure
// on this machine.
#pragma once

#include <cstdint>

#include "adrc/board/board_api.hpp"

namespace adrc::board {

inline constexpr const char* kBoardName = "riscv_virt";
/// Rate of cycle_count(): mtime, 10 MHz on QEMU's virt machine.
inline constexpr std::uint32_t kCounterHz = 10'000'000;

}  // namespace adrc::board

// cycle_count(), cycle_counter_is_dwt(), start_tick(), stop_tick(): the
// machine timer counts.
#include "adrc/board/mtimer_counter.hpp"  // after kCounterHz, which it uses
