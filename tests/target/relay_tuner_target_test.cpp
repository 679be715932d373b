// On the target: the relay experiment of adrc/relay_tuner.hpp on a plant
// simulated on the MCU (relay_firmware.hpp), in float and in Q15 (integer
// per tick), the hand-over to Adrc<float, 1> (and, from the Q15 experiment,
// to a Q15Adrc<1> whose set the tuner designs in float) and the tuned loop; the image
// checks the experiment's outcome and prints it (float bits) for the host
// checker (host/relay_tuner_check.cpp), which runs the same experiment on the
// host and requires the same design within the arithmetic's resolution.
// Prints RELAY_TICK with the instructions of the tuner's step() (worst and
// mean over the experiment; -icount shift=0: one instruction per ns) and
// RELAY_REFINE with those of refine() (the Ms-bounded design, from main).
// No double arithmetic (NO_SOFT_DOUBLE).
#include <cstdint>

#include "board.hpp"
#include "adrc/board/free_counter.hpp"  // after board.hpp, whose clock it uses
#include "relay_firmware.hpp"
#include "target_check.hpp"

namespace {

using namespace adrc;
using namespace adrc::target_test;
namespace rf = adrc::relay_firmware;

// Counts of each step(): the last one (kDone: the fit and the design) apart.
struct TickTimer {
  std::uint64_t total = 0;
  std::uint32_t worst = 0, last = 0, calls = 0;
  template <typename F>
  void operator()(F&& f) {
    const std::uint32_t a = board::free_counter::read();
    f();
    const std::uint32_t b = board::free_counter::read();
    if (calls > 0) {
      total += last;
      worst = last > worst ? last : worst;
    }
    last = board::free_counter::elapsed(a, b);
    ++calls;
  }
  // refine(), in main (counts: within the counter's span, 2^24 SysTick
  // counts = 1e8 instructions on the M4F at 168 MHz, 1e9 on the nRF51).
  std::uint64_t refine = 0;
};
struct RefineTimer {
  TickTimer& t;
  template <typename F>
  void operator()(F&& f) {
    const std::uint32_t a = board::free_counter::read();
    f();
    const std::uint32_t b = board::free_counter::read();
    t.refine = board::free_counter::elapsed(a, b);
  }
};

void report(const char* arith, const rf::Outcome& o, const TickTimer& t) {
  const auto& m = o.result.measurement;
  const auto& d = o.result.design;
  sh::write("RELAY arith=");
  sh::write(arith);
  sh::write(" status=");
  sh::write(to_string(o.status));
  sh::write(" ticks=");
  sh::write_int(o.experiment_ticks);
  sh::write(" cycles=");
  sh::write_int(m.cycles);
  for (const auto& [name, v] : {std::pair<const char*, float>{"ku", m.ku}, {"pu", m.pu_s}, {"k", o.result.model.gain},
                                {"t1", o.result.model.time_constant_s}, {"l", o.result.model.delay_s},
                                {"tset", d.settling_time_s}, {"rule_tset", o.refinement.rule_settling_time_s},
                                {"b0", d.b0}, {"y_end", o.y_end},
                                {"u_handover", o.u_handover}, {"u_first", o.u_first},
                                {"err_end", o.max_abs_error_last_second}}) {
    sh::write(" ");
    sh::write(name);
    sh::write("=");
    sh::write_hex(float_bits(v));
  }
  sh::write("\n");
  // Instructions = counts x instructions per count (-icount shift=0), in
  // integers: the constant folded at compile time, thousandths.
  constexpr auto kMilli = static_cast<std::uint64_t>(board::free_counter::kInstructionsPerCount * 1000.0 + 0.5);
  sh::write("RELAY_TICK arith=");
  sh::write(arith);
  sh::write(" step_worst_instructions=");
  sh::write_uint(static_cast<std::uint64_t>(t.worst) * kMilli / 1000U);
  sh::write(" step_mean_instructions=");
  sh::write_uint(t.calls > 1 ? t.total * kMilli / 1000U / (t.calls - 1) : 0);
  sh::write(" fit_and_design_instructions=");
  sh::write_uint(static_cast<std::uint64_t>(t.last) * kMilli / 1000U);
  sh::write(" (the last step, kDone)\n");
  sh::write("RELAY_REFINE arith=");
  sh::write(arith);
  sh::write(" found=");
  sh::write_int(o.refinement.found ? 1 : 0);
  sh::write(" designs=");
  sh::write_int(o.refinement.designs_checked);
  sh::write(" points=");
  sh::write_int(o.refinement.points);
  sh::write(" instructions=");
  sh::write_uint(static_cast<std::uint64_t>(t.refine) * kMilli / 1000U);
  sh::write(" per_point=");
  sh::write_uint(o.refinement.points > 0 ? static_cast<std::uint64_t>(t.refine) * kMilli / 1000U /
                                              static_cast<std::uint64_t>(o.refinement.points)
                                        : 0);
  sh::write("\n");
}

void check_outcome(const rf::Outcome& o) {
  check(o.status == RelayStatus::kDone, "relay experiment done");
  check(o.result.measurement.gain_sign == 1, "gain sign +1");
  check(o.result.design.order == 1, "order 1 design");
  // The fit is near the plant 2 e^(-0.12 s) / (0.8 s + 1).
  check(o.result.model.delay_s > 0.08f && o.result.model.delay_s < 0.18f, "L within 0.08 .. 0.18 s");
  check(o.result.model.gain > 1.4f && o.result.model.gain < 2.8f, "K within 1.4 .. 2.8");
  // No bump at the hand-over; the tuned loop holds y at r.
  const float jump = o.u_first > o.u_handover ? o.u_first - o.u_handover : o.u_handover - o.u_first;
  check(jump < 0.05f, "hand-over without a bump (|u_first - u_handover| < 0.05)");
  check(o.max_abs_error_last_second < 0.03f, "tuned loop within 0.03 of r at the end");
  check(o.refinement.found && o.result.design.settling_time_s < o.refinement.rule_settling_time_s,
        "refine() found a faster Tset than the rule's");
}

}  // namespace

int main() {
  board::init();
  board::free_counter::start();
  TickTimer tf;
  const rf::Outcome f = rf::run(rf::Arith::kFloat, tf, RefineTimer{tf});
  report("float", f, tf);
  check_outcome(f);
  sh::write("RELAY_SIZE sizeof(RelayTuner<float>)=");
  sh::write_uint(sizeof(RelayTuner<float>));
  sh::write(" sizeof(Q15RelayTuner)=");
  sh::write_uint(sizeof(Q15RelayTuner));
  sh::write("\n");
  TickTimer tq;
  const rf::Outcome q = rf::run(rf::Arith::kQ15, tq, RefineTimer{tq});
  report("q15", q, tq);
  check_outcome(q);
  TickTimer tqq;
  const rf::Outcome qq = rf::run(rf::Arith::kQ15ToQ15, tqq, RefineTimer{tqq});
  report("q15-q15", qq, tqq);
  check_outcome(qq);
  return finish("relay_tuner_target_test");
}
