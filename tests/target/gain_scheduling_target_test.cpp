// On the target: gain scheduling in closed loop (closed_loop_experiments.hpp,
// kGainSchedulingExperiments). The loops of closed_loop_target_test (ADRC and
// PIDF, order 1 and 2, float and Q15, the plant simulated on the MCU in
// float, the tick loop run by the SysTick interrupt at 1 kHz), with two
// compile-time coefficient sets per experiment: the design and the one with
// half its settling time. The main context publishes the other set through
// TickLoop::publish() when 500, 1000, ... ticks have run, and the tick that
// takes it up applies it in the App's on_params hook, before its step
// (bumpless: apply()). Prints over semihosting, per experiment:
//   EXPERIMENT <name> ticks=<n> decimation=<d> switch_period=<p>
//   T <name> <k> <y> <e> <u>   every 10th tick, as closed_loop_target_test
//   S <name> <k> <u(k-1)> <u(k)>  the tick k that applied a new set
//   TIMING <name> ...          the tick loop's statistics
// The host checker (host/closed_loop_check.cpp, mode gain_scheduling)
// recomputes the schedule in double (apply() of the double sets at the same
// ticks), compares y, checks that every switch came at its tick and that the
// command did not jump there. No double arithmetic (NO_SOFT_DOUBLE).
#include "closed_loop_firmware.hpp"

int main() {
  using namespace adrc::target_test;
  using namespace adrc::target_test::closed_loop;
  adrc::board::init();
  Line().str("gain_scheduling_target_test on ").str(adrc::board::kBoardName).str(", core ").str(kCore)
      .str(", counter ").uint(adrc::board::kCounterHz)
      .str(" Hz, tick 1 kHz, h = 1 ms, r = 1, a switch every 500 ticks").write();
  for_each_experiment<kGainSchedulingExperiments, ClosedLoopRun>();
  return finish("gain_scheduling_target_test");
}
