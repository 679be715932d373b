// adrc/board/board_api.hpp: the functions of the board interface that every
// board implements in its board.cpp: init(), clock_configured(), log(). A
// board header defines its constants (kBoardName, the clock) and includes
// this; what init() sets up and when clock_configured() is true on that
// board is said in the board header's opening comment. The timing half
// (cycle_count(), start_tick(), ...) is systick_counter.hpp or
// mtimer_counter.hpp, or the board's own.
#pragma once

namespace adrc::board {

/// Sets up the board's clock (where it has one to configure) and its log
/// port. Main context, once, before anything else here.
void init();

/// True once init() runs the board at the clock its header describes
/// (always true where there is nothing to configure).
[[nodiscard]] bool clock_configured();

/// Writes text to the log port, polling (blocking until the port has taken
/// it). Main context.
void log(const char* text);

}  // namespace adrc::board
