// Host checker of the closed-loop firmware (tests/target/closed_loop_target_test.cpp)
// and of the gain-scheduling firmware (gain_scheduling_target_test.cpp):
// reads what the image printed under QEMU, recomputes every experiment in
// double precision with the reference models (adrc_sim: the runtime
// controllers in double on the exact ZOH plant; with a schedule, apply() of
// the double sets at the switch ticks) and compares y(k) at every printed
// tick within the runtime tolerances (float 1e-4 |r|; Q15 2 LSB of y).
// Closed loop: also turns the firmware's LOAD lines into the CPU-load table.
// Gain scheduling: also checks that each switch was taken up at its tick
// (k = 500, 1000, ...) and that it caused no bump: the command's jump
// |u(k) - u(k-1)| at the switch is at most the double run's jump there plus
// (G(k) + G(k-1)) tol_y (+ 2 LSB of u for Q15), G the controller's direct
// gain |du(k)/dy(k)| in the double run (the measurement is the input that
// changes from one tick to the next; each may deviate by tol_y, each Q15
// command by its rounding).
//
//   closed_loop_check <qemu-output.txt> <summary.md> [closed_loop | gain_scheduling]
//
// Exit status 0 when every experiment is complete and within tolerance.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc_sim/plants.hpp"
#include "adrc_sim/simulate.hpp"
#include "closed_loop_experiments.hpp"

namespace {

using adrc::target_test::Arithmetic;
using adrc::target_test::ClosedLoopExperiment;
using adrc::target_test::Controller;

struct Sample {
  long k = 0;
  double y = 0.0;
  std::string u;  ///< as printed
};

struct Load {
  std::string core, chip, ctrl, arith;
  double clock_hz = 0.0;
  double insn_per_tick = 0.0;
};

double float_from_bits(unsigned long long bits) {
  const auto b = static_cast<std::uint32_t>(bits);
  float f = 0.0F;
  std::memcpy(&f, &b, sizeof(f));
  return static_cast<double>(f);
}

/// A command as printed: float bits (0x...) or Q15 raw, in engineering units.
double command_value(const std::string& text, const ClosedLoopExperiment& e) {
  if (text.rfind("0x", 0) == 0) return float_from_bits(std::stoull(text, nullptr, 16));
  return std::stod(text) / 32768.0 * e.scaling.u_full_scale;
}

struct Switch {
  long k = 0;
  std::string u_prev, u;  // as printed
};

std::string format(const char* fmt, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), fmt, v);
  return text;
}

/// The double run's data at a switch tick k.
struct SwitchReference {
  long k = 0;
  double gain = 0.0;       ///< |du(k)/dy(k)| with the new set
  double gain_prev = 0.0;  ///< |du(k-1)/dy(k-1)| with the old set
  double u_restart = 0.0;  ///< u(k) had the new set been installed with configure() (a restart)
};

/// |du/dy| of c's next tick at (r, y): central difference on copies.
template <typename Ctrl>
double direct_gain(const Ctrl& c, double r, double y) {
  constexpr double kDelta = 1e-6;
  Ctrl up = c;
  Ctrl down = c;
  return std::fabs(up.step(r, y + kDelta) - down.step(r, y - kDelta)) / (2.0 * kDelta);
}

/// The double controller with the experiment's schedule: apply() of the
/// other design's double set at every switch tick, before its step.
template <typename Ctrl>
struct ScheduledController {
  Ctrl c;
  const ClosedLoopExperiment* e = nullptr;
  std::vector<SwitchReference>* switches = nullptr;
  long k = 0;
  double step(double r, double y) {
    const int tick = static_cast<int>(k++);
    if (e->switches_at(tick + 1)) {
      SwitchReference s;
      s.k = tick + 1;
      s.gain_prev = direct_gain(c, r, y);
      switches->push_back(s);
    }
    if (e->switches_at(tick)) {
      const auto set = Ctrl::design(e->design_at(tick), adrc::target_test::kClosedLoopH);
      Ctrl restarted;
      if (c.apply(set) != adrc::Status::kOk || restarted.configure(set) != adrc::Status::kOk) return std::nan("");
      switches->back().gain = direct_gain(c, r, y);
      switches->back().u_restart = restarted.step(r, y);
    }
    return c.step(r, y);
  }
};

template <typename Ctrl>
adrc_sim::Trajectory reference_with(const ClosedLoopExperiment& e, std::vector<SwitchReference>& switches) {
  ScheduledController<Ctrl> sc;
  sc.e = &e;
  sc.switches = &switches;
  if (sc.c.configure(e.design, adrc::target_test::kClosedLoopH) != adrc::Status::kOk) return {};
  const adrc_sim::StateSpace plant = e.design.order == 1 ? adrc_sim::first_order_plant(1.0, 1.0)
                                                         : adrc_sim::second_order_plant(1.0, 1.0, 1.0);
  return adrc_sim::simulate_discrete(sc, plant, adrc::target_test::kClosedLoopH_s,
                                     static_cast<std::size_t>(e.ticks), adrc::target_test::kClosedLoopR);
}

/// The experiment in double precision (no quantisation, no limits).
adrc_sim::Trajectory reference(const ClosedLoopExperiment& e, std::vector<SwitchReference>& switches) {
  if (e.controller == Controller::kAdrc) {
    if (e.design.order == 1) return reference_with<adrc::Adrc1d>(e, switches);
    return reference_with<adrc::Adrc2d>(e, switches);
  }
  if (e.design.order == 1) return reference_with<adrc::Pidf1d>(e, switches);
  return reference_with<adrc::Pidf2d>(e, switches);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc == 4 ? argv[3] : "closed_loop";
  if ((argc != 3 && argc != 4) || (mode != "closed_loop" && mode != "gain_scheduling")) {
    std::cerr << "usage: closed_loop_check <qemu-output.txt> <summary.md> [closed_loop | gain_scheduling]\n";
    return 2;
  }
  const bool scheduling = mode == "gain_scheduling";
  const std::string firmware = scheduling ? "gain_scheduling_target_test" : "closed_loop_target_test";
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "closed_loop_check: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::map<std::string, std::vector<Sample>> samples;
  std::map<std::string, std::vector<Switch>> switches;
  std::map<std::string, std::string> timing;
  std::vector<Load> loads;
  std::string header;
  bool firmware_passed = false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "T") {
      std::string name, y_hex, y_error_hex;
      Sample s;
      words >> name >> s.k >> y_hex >> y_error_hex >> s.u;
      // The plant's compensated state: y rounded to float less its rounding error.
      s.y = float_from_bits(std::stoull(y_hex, nullptr, 16)) - float_from_bits(std::stoull(y_error_hex, nullptr, 16));
      samples[name].push_back(s);
    } else if (tag == "S") {
      std::string name;
      Switch sw;
      words >> name >> sw.k >> sw.u_prev >> sw.u;
      switches[name].push_back(sw);
    } else if (tag == "TIMING") {
      std::string name;
      words >> name;
      std::string rest;
      std::getline(words, rest);
      timing[name] = rest;
    } else if (tag == "LOAD") {
      Load l;
      std::string field;
      while (words >> field) {
        const auto eq = field.find('=');
        if (eq == std::string::npos) continue;
        const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
        if (key == "core") l.core = value;
        if (key == "chip") l.chip = value;
        if (key == "ctrl") l.ctrl = value;
        if (key == "arith") l.arith = value;
        if (key == "clock_hz") l.clock_hz = std::stod(value);
        if (key == "insn_per_tick") l.insn_per_tick = std::stod(value);
      }
      loads.push_back(l);
    } else if (line.rfind(firmware + " on ", 0) == 0) {
      header = line;
    } else if (line == firmware + ": PASS" || line.rfind(firmware + ": PASS,", 0) == 0) {
      firmware_passed = true;
    }
  }

  std::ostringstream md;
  bool ok = firmware_passed;
  md << (scheduling ? "Gain scheduling" : "Closed loop") << " on QEMU vs the host's double-precision reference ("
     << header << ")\n\n"
     << "| experiment | samples | max abs(y - y_ref) | tolerance | max abs(u - u_ref) | result |\n"
     << "| --- | ---: | ---: | ---: | ---: | --- |\n";
  std::ostringstream bumps;
  bumps << "| experiment | switches at | max abs(u(k) - u(k-1)) | double run | max excess over the double run "
           "| bound (G tol_y, + 2 LSB u) | double run, the tick before | a restart (configure) instead | result |\n"
        << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  const ClosedLoopExperiment* table =
      scheduling ? adrc::target_test::kGainSchedulingExperiments : adrc::target_test::kClosedLoopExperiments;
  const int count = scheduling ? adrc::target_test::kGainSchedulingExperimentCount
                               : adrc::target_test::kClosedLoopExperimentCount;
  for (int index = 0; index < count; ++index) {
    const ClosedLoopExperiment& e = table[index];
    std::vector<SwitchReference> switch_refs;
    const adrc_sim::Trajectory ref = reference(e, switch_refs);
    const auto& got = samples[e.name];
    const auto expected = static_cast<std::size_t>((e.ticks - 1) / adrc::target_test::kClosedLoopDecimation + 1);
    bool complete = got.size() == expected && ref.y.size() == static_cast<std::size_t>(e.ticks);
    double dy = 0.0;
    long dy_k = 0;
    double du = 0.0;
    for (std::size_t i = 0; complete && i < got.size(); ++i) {
      const auto k = static_cast<std::size_t>(got[i].k);
      if (got[i].k != static_cast<long>(i) * adrc::target_test::kClosedLoopDecimation || k >= ref.y.size()) {
        complete = false;
        break;
      }
      const double u = command_value(got[i].u, e);
      if (std::fabs(got[i].y - ref.y[k]) > dy) {
        dy = std::fabs(got[i].y - ref.y[k]);
        dy_k = got[i].k;
      }
      du = std::fmax(du, std::fabs(u - ref.u[k]));
    }
    const double tol = adrc::target_test::closed_loop_y_tolerance(e);
    bool pass = complete && dy <= tol;
    const bool q15 = e.arithmetic == Arithmetic::kQ15;
    const double lsb_y = e.scaling.y_full_scale / 32768.0;
    const double lsb_u = e.scaling.u_full_scale / 32768.0;

    if (e.switch_period > 0) {
      // The switches: at the planned ticks, and no bump.
      const auto& sw = switches[e.name];
      bool at_plan = sw.size() == switch_refs.size();
      std::string ticks_text;
      double jump = 0.0, jump_ref = 0.0, excess = -1e300, excess_bound = 0.0, restart = 0.0, before = 0.0;
      bool bumpless = true;
      for (std::size_t i = 0; at_plan && i < sw.size(); ++i) {
        const SwitchReference& sr = switch_refs[i];
        if (sw[i].k != sr.k) {
          at_plan = false;
          break;
        }
        ticks_text += (i == 0 ? "" : ", ") + std::to_string(sw[i].k);
        const auto k = static_cast<std::size_t>(sr.k);
        const double j = std::fabs(command_value(sw[i].u, e) - command_value(sw[i].u_prev, e));
        const double jr = std::fabs(ref.u[k] - ref.u[k - 1]);
        const double bound = (sr.gain + sr.gain_prev) * tol + (q15 ? 2.0 * lsb_u : 0.0);
        bumpless = bumpless && j <= jr + bound;
        jump = std::fmax(jump, j);
        jump_ref = std::fmax(jump_ref, jr);
        if (j - jr > excess) {
          excess = j - jr;
          excess_bound = bound;
        }
        restart = std::fmax(restart, std::fabs(sr.u_restart - ref.u[k - 1]));
        before = std::fmax(before, std::fabs(ref.u[k - 1] - ref.u[k - 2]));
      }
      if (sw.size() > 4) ticks_text = std::to_string(sw.front().k) + ", " + std::to_string(sw[1].k) + ", ... " +
                                      std::to_string(sw.back().k) + " (" + std::to_string(sw.size()) + ")";
      const bool switch_pass = at_plan && bumpless;
      pass = pass && switch_pass;
      bumps << "| " << e.name << " | " << (at_plan ? ticks_text : "**not at the planned ticks**") << " | "
            << format("%.3g", jump) << " | " << format("%.3g", jump_ref) << " | " << format("%.3g", excess) << " | "
            << format("%.3g", excess_bound) << " | " << format("%.3g", before) << " | " << format("%.3g", restart) << " | "
            << (switch_pass ? "pass" : "**FAIL**") << " |\n";
    }
    ok = ok && pass;
    md << "| " << e.name << " | " << got.size() << " of " << expected << " | " << format("%.3g", dy)
       << (q15 ? " (" + format("%.2f", dy / lsb_y) + " LSB)" : std::string()) << " at k = " << dy_k << " | "
       << format("%.3g", tol)
       << (q15 ? " (2 LSB)" : std::string()) << " | " << format("%.3g", du)
       << (q15 ? " (" + format("%.1f", du / lsb_u) + " LSB)" : std::string()) << " | "
       << (pass ? "pass" : complete ? "**FAIL**" : "**FAIL (incomplete)**") << " |\n";
  }
  if (!firmware_passed) md << "\nThe firmware did not report PASS.\n";

  if (scheduling) {
    md << "\nThe switches (the tick that applied the other set, from the S lines) and the command's jump\n"
       << "there, against the double run with apply() at the same ticks (the bound per switch:\n"
       << "(G(k) + G(k-1)) tol_y, + 2 LSB of u for Q15; G = abs(du/dy) of the double run's tick),\n"
       << "and for comparison the double run's largest change in the tick before a switch and the\n"
       << "jump had the set been installed with configure() (a restart):\n\n"
       << bumps.str();
  }

  md << "\nTick loop, SysTick interrupt at 1 kHz, with the plant simulated on the MCU:\n\n";
  for (const auto& [name, text] : timing) md << "- " << name << ":" << text << "\n";

  if (!scheduling) {
    md << "\nCPU load: one tick without the plant (SysTick handler, tick loop, measure = one load,\n"
       << "step, actuate = one store), instructions under QEMU -icount shift=0 (QEMU counts\n"
       << "instructions, not cycles), at one instruction per cycle of the real chip:\n\n"
       << "| core | chip, clock | controller | arith | instructions per tick | time per tick | load at 1 kHz | load at 10 kHz |\n"
       << "| --- | --- | --- | --- | ---: | ---: | ---: | ---: |\n";
    for (const auto& l : loads) {
      const double seconds = l.clock_hz > 0.0 ? l.insn_per_tick / l.clock_hz : 0.0;
      md << "| " << l.core << " | " << l.chip << ", " << format("%.0f", l.clock_hz / 1e6) << " MHz | " << l.ctrl
         << " | " << l.arith << " | " << format("%.2f", l.insn_per_tick) << " | " << format("%.2f", seconds * 1e6)
         << " us | " << format("%.3f", seconds * 1e3 * 100.0) << " % | " << format("%.2f", seconds * 1e4 * 100.0)
         << " % |\n";
    }
    md << "\n(ctrl none: the tick loop alone, the command being the measurement.)\n";
    if (loads.size() != static_cast<std::size_t>(count + 1)) {
      md << "\n**Expected " << count + 1 << " LOAD lines, got " << loads.size() << ".**\n";
      ok = false;
    }
  }
  md << "\n" << (ok ? "closed_loop_check: PASS" : "closed_loop_check: FAIL") << "\n";

  std::ofstream out(argv[2]);
  out << md.str();
  std::cout << md.str();
  return ok && out ? 0 : 1;
}
