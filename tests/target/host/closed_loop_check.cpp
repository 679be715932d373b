// Host checker of the closed-loop firmware (tests/target/closed_loop_target_test.cpp):
// reads what the image printed under QEMU, recomputes every experiment in
// double precision with the reference models (adrc_sim: the runtime
// controllers in double on the exact ZOH plant) and compares y(k) at every
// printed tick within the runtime tolerances (float 1e-4 |r|; Q15 2 LSB of y).
// Also turns the firmware's LOAD lines into the CPU-load table.
//
//   closed_loop_check <qemu-output.txt> <summary.md>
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
  double u = 0.0;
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

double double_from_bits(unsigned long long bits) {
  const auto b = static_cast<std::uint64_t>(bits);
  double d = 0.0;
  std::memcpy(&d, &b, sizeof(d));
  return d;
}

std::string format(const char* fmt, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), fmt, v);
  return text;
}

template <typename Ctrl>
adrc_sim::Trajectory reference_with(Ctrl& c, const ClosedLoopExperiment& e) {
  if (c.configure(e.design, adrc::Seconds{adrc::target_test::kClosedLoopH_s}) != adrc::Status::kOk) return {};
  const adrc_sim::StateSpace plant = e.design.order == 1 ? adrc_sim::first_order_plant(1.0, 1.0)
                                                         : adrc_sim::second_order_plant(1.0, 1.0, 1.0);
  return adrc_sim::simulate_discrete(c, plant, adrc::target_test::kClosedLoopH_s,
                                     static_cast<std::size_t>(e.ticks), adrc::target_test::kClosedLoopR);
}

/// The experiment in double precision (no quantisation, no limits).
adrc_sim::Trajectory reference(const ClosedLoopExperiment& e) {
  if (e.controller == Controller::kAdrc) {
    if (e.design.order == 1) {
      adrc::Adrc1d c;
      return reference_with(c, e);
    }
    adrc::Adrc2d c;
    return reference_with(c, e);
  }
  if (e.design.order == 1) {
    adrc::Pidf1d c;
    return reference_with(c, e);
  }
  adrc::Pidf2d c;
  return reference_with(c, e);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: closed_loop_check <qemu-output.txt> <summary.md>\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "closed_loop_check: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::map<std::string, std::vector<Sample>> samples;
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
      std::string name, y_hex, u_text;
      Sample s;
      words >> name >> s.k >> y_hex >> u_text;
      s.y = double_from_bits(std::stoull(y_hex, nullptr, 16));
      s.u = u_text.rfind("0x", 0) == 0 ? float_from_bits(std::stoull(u_text, nullptr, 16)) : std::stod(u_text);
      samples[name].push_back(s);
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
    } else if (line.rfind("closed_loop_target_test on ", 0) == 0) {
      header = line;
    } else if (line == "closed_loop_target_test: PASS" || line.rfind("closed_loop_target_test: PASS,", 0) == 0) {
      firmware_passed = true;
    }
  }

  std::ostringstream md;
  bool ok = firmware_passed;
  md << "Closed loop on QEMU vs the host's double-precision reference (" << header << ")\n\n"
     << "| experiment | samples | max abs(y - y_ref) | tolerance | max abs(u - u_ref) | result |\n"
     << "| --- | ---: | ---: | ---: | ---: | --- |\n";
  for (const auto& e : adrc::target_test::kClosedLoopExperiments) {
    const adrc_sim::Trajectory ref = reference(e);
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
      const double u = e.arithmetic == Arithmetic::kFloat ? got[i].u : got[i].u / 32768.0 * e.scaling.u_full_scale;
      if (std::fabs(got[i].y - ref.y[k]) > dy) {
        dy = std::fabs(got[i].y - ref.y[k]);
        dy_k = got[i].k;
      }
      du = std::fmax(du, std::fabs(u - ref.u[k]));
    }
    const double tol = adrc::target_test::closed_loop_y_tolerance(e);
    const bool pass = complete && dy <= tol;
    ok = ok && pass;
    const bool q15 = e.arithmetic == Arithmetic::kQ15;
    const double lsb_y = e.scaling.y_full_scale / 32768.0;
    const double lsb_u = e.scaling.u_full_scale / 32768.0;
    md << "| " << e.name << " | " << got.size() << " of " << expected << " | " << format("%.3g", dy)
       << (q15 ? " (" + format("%.2f", dy / lsb_y) + " LSB)" : std::string()) << " at k = " << dy_k << " | "
       << format("%.3g", tol)
       << (q15 ? " (2 LSB)" : std::string()) << " | " << format("%.3g", du)
       << (q15 ? " (" + format("%.1f", du / lsb_u) + " LSB)" : std::string()) << " | "
       << (pass ? "pass" : complete ? "**FAIL**" : "**FAIL (incomplete)**") << " |\n";
  }
  if (!firmware_passed) md << "\nThe firmware did not report PASS.\n";

  md << "\nTick loop, SysTick interrupt at 1 kHz, with the plant simulated on the MCU:\n\n";
  for (const auto& [name, text] : timing) md << "- " << name << ":" << text << "\n";

  md << "\nCPU load: one tick without the plant (SysTick handler, tick loop, measure = one load,\n"
     << "step, actuate = one store), instructions under QEMU -icount shift=0 (QEMU counts\n"
     << "instructions, not cycles), at one instruction per cycle of the real chip:\n\n"
     << "| core | chip, clock | controller | arith | instructions per tick | time per tick | load at 1 kHz | load at 10 kHz |\n"
     << "| --- | --- | --- | --- | ---: | ---: | ---: | ---: |\n";
  for (const auto& l : loads) {
    const double seconds = l.clock_hz > 0.0 ? l.insn_per_tick / l.clock_hz : 0.0;
    md << "| " << l.core << " | " << l.chip << ", " << format("%.0f", l.clock_hz / 1e6) << " MHz | " << l.ctrl << " | "
       << l.arith << " | " << format("%.2f", l.insn_per_tick) << " | " << format("%.2f", seconds * 1e6) << " us | "
       << format("%.3f", seconds * 1e3 * 100.0) << " % | " << format("%.2f", seconds * 1e4 * 100.0) << " % |\n";
  }
  md << "\n(ctrl none: the tick loop alone, the command being the measurement.)\n";
  if (loads.size() != static_cast<std::size_t>(adrc::target_test::kClosedLoopExperimentCount + 1)) {
    md << "\n**Expected " << adrc::target_test::kClosedLoopExperimentCount + 1 << " LOAD lines, got " << loads.size()
       << ".**\n";
    ok = false;
  }
  md << "\n" << (ok ? "closed_loop_check: PASS" : "closed_loop_check: FAIL") << "\n";

  std::ofstream out(argv[2]);
  out << md.str();
  std::cout << md.str();
  return ok && out ? 0 : 1;
}
