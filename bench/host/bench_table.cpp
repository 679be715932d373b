// bench/host/bench_table.cpp: the Markdown table of the benchmark results.
//
//   adrc_bench_table <out.md> <m4f.txt> <m0plus.txt> <host.json>
//
// m4f.txt, m0plus.txt: the QEMU output of the benchmark firmware as kept by
// bench/run_qemu.cmake (its BENCH lines and header); host.json: Google
// Benchmark's JSON output of adrc_bench_host (optional: without it the host
// section says so). Writes out.md and prints it.
// Compares with the targets of the benchmark issue; asserts nothing (the
// benchmark is not a test): exits 1 only when an input is missing or malformed.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

struct Measurement {
  double insn_per_step = 0.0;
  long state_bytes = 0;
  long code_bytes = 0;
  long stack_bytes = 0;
};

struct FirmwareRun {
  std::string header;  // "adrc benchmark firmware, core ..., gcc ..."
  std::string qemu;    // "QEMU emulator version ..."
  std::map<std::string, Measurement> lines;  // key "adrc1/q15"
  std::optional<Measurement> fast;           // ctrl=adrc2 arith=q15 h_us=100: the fraction path
  std::map<std::string, double> apply;       // op=apply insn_per_call, key "adrc1/q15"
};

const char* const kControllers[] = {"adrc1", "adrc2", "pidf1", "pidf2"};
const char* const kAriths[] = {"q15", "float"};

std::optional<FirmwareRun> read_firmware(const std::string& path, const std::string& core) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  FirmwareRun run;
  const std::regex bench(
      "^BENCH core=" + core +
      " ctrl=(adrc1|adrc2|pidf1|pidf2) arith=(float|q15) insn_per_step=([0-9]+(\\.[0-9]+)?) "
      "state_bytes=([0-9]+) code_bytes=([0-9]+) stack_bytes=([0-9]+)$");
  const std::regex fast(
      "^BENCH core=" + core +
      " ctrl=adrc2 arith=q15 h_us=100 insn_per_step=([0-9]+(\\.[0-9]+)?) "
      "state_bytes=([0-9]+) code_bytes=([0-9]+) stack_bytes=([0-9]+)$");
  const std::regex apply("^BENCH core=" + core +
                          " ctrl=(adrc1|adrc2|pidf1|pidf2) arith=(float|q15) op=apply insn_per_call=([0-9]+(\\.[0-9]+)?)$");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, apply)) {
      run.apply[m[1].str() + "/" + m[2].str()] = std::stod(m[3].str());
    } else if (std::regex_match(line, m, fast)) {
      run.fast = Measurement{std::stod(m[1].str()), std::stol(m[3].str()), std::stol(m[4].str()),
                             std::stol(m[5].str())};
    } else if (std::regex_match(line, m, bench)) {
      run.lines[m[1].str() + "/" + m[2].str()] = {std::stod(m[3].str()), std::stol(m[5].str()),
                                                  std::stol(m[6].str()), std::stol(m[7].str())};
    } else if (line.rfind("adrc benchmark firmware", 0) == 0) {
      run.header = line;
    } else if (line.rfind("QEMU emulator version", 0) == 0) {
      run.qemu = line;
    }
  }
  return run;
}

/// The targets (instructions per step, gcc 12 -O2); nullopt: reported only.
std::optional<double> insn_target(const std::string& core, const std::string& ctrl, const std::string& arith) {
  const bool order1 = ctrl.back() == '1';
  if (core == "m4f") {
    if (arith == "q15") return order1 ? 30.0 : 45.0;
    return order1 ? 24.0 : 32.0;
  }
  if (arith == "q15") return order1 ? 80.0 : 130.0;
  return std::nullopt;
}

std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

std::string verdict(double value, std::optional<double> target, int& met, int& total) {
  if (!target) return "reported";
  ++total;
  const bool ok = value <= *target;
  met += ok ? 1 : 0;
  return "<= " + fixed(*target, 0) + (ok ? ": met" : ": **missed** (" + fixed(value / *target, 1) + "x)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: adrc_bench_table <out.md> <m4f.txt> <m0plus.txt> <host.json>\n";
    return 1;
  }
  const auto m4f = read_firmware(argv[2], "m4f");
  const auto m0 = read_firmware(argv[3], "m0plus");
  if (!m4f || !m0) {
    std::cerr << "adrc_bench_table: a firmware result is missing (run the bench_firmware_* tests first)\n";
    return 1;
  }
  std::ifstream host_in(argv[4]);
  nlohmann::json host;
  if (host_in) {
    try {
      host_in >> host;
    } catch (const std::exception& e) {
      std::cerr << "adrc_bench_table: " << argv[4] << ": " << e.what() << "\n";
      return 1;
    }
  }
  for (const auto* run : {&*m4f, &*m0}) {
    if (run->lines.size() != 8 || !run->fast || run->apply.size() != 8) {
      std::cerr << "adrc_bench_table: expected 8 BENCH lines, the fast-rate line and 8 op=apply lines per core, got "
                << run->lines.size() << (run->fast ? " with it" : " without it") << " and " << run->apply.size() << "\n";
      return 1;
    }
  }

  std::ostringstream md;
  md << "# Benchmark results\n\n"
     << "Written by `cmake --workflow --preset bench` (test `bench_table`, `bench/host/bench_table.cpp`);\n"
     << "method and analysis in `docs/benchmarks.md`.\n\n"
     << "- Cortex-M4F: " << m4f->header << "\n"
     << "- Cortex-M0+: " << m0->header << "\n"
     << "- " << (m4f->qemu.empty() ? "QEMU version not recorded" : m4f->qemu) << ", `-icount shift=0,sleep=off`\n\n";

  md << "## Instructions per step()\n\n"
     << "Closed-loop scenario of `bench/scenario.hpp`, limits on, rate limit off, input checks on;\n"
     << "instructions executed inside the step function minus an empty call (QEMU counts\n"
     << "instructions, not cycles). Cortex-M0+ code runs on QEMU's Cortex-M0 (`microbit`).\n\n"
     << "| controller | arith | Cortex-M4F | target | Cortex-M0+ | target |\n"
     << "| --- | --- | ---: | --- | ---: | --- |\n";
  int met = 0;
  int total = 0;
  for (const char* arith : kAriths) {
    for (const char* ctrl : kControllers) {
      const std::string key = std::string(ctrl) + "/" + arith;
      const Measurement& a = m4f->lines.at(key);
      const Measurement& b = m0->lines.at(key);
      md << "| " << ctrl << " | " << arith << " | " << fixed(a.insn_per_step, 2) << " | "
         << verdict(a.insn_per_step, insn_target("m4f", ctrl, arith), met, total) << " | "
         << fixed(b.insn_per_step, 2) << " | " << verdict(b.insn_per_step, insn_target("m0plus", ctrl, arith), met, total)
         << " |\n";
    }
  }
  md << "\nInstruction targets met: " << met << " of " << total << ".\n\n";
  md << "The order-2 Q15 ADRC at h = 0.1 ms (the same scenario for as many seconds; its design sets\n"
     << "`fraction_bits`, so the step takes the wide observer of `docs/fixed-point.md`): "
     << fixed(m4f->fast->insn_per_step, 2) << " instructions per step on the Cortex-M4F, "
     << fixed(m0->fast->insn_per_step, 2) << " on the Cortex-M0+ (at h = 1 ms: "
     << fixed(m4f->lines.at("adrc2/q15").insn_per_step, 2) << " and " << fixed(m0->lines.at("adrc2/q15").insn_per_step, 2)
     << ").\n\n";

  md << "## apply() against step()\n\n"
     << "Instructions per `apply()` of a coefficient set designed at compile time (alternating the\n"
     << "scenario's set and one with half its settling time, in the settled loop; the same\n"
     << "empty-call subtraction), and the ratio to the controller's own step (issue 18: at most 2).\n\n"
     << "| controller | arith | apply M4F | / step | apply M0+ | / step |\n| --- | --- | ---: | ---: | ---: | ---: |\n";
  int apply_met = 0;
  for (const char* arith : kAriths) {
    for (const char* ctrl : kControllers) {
      const std::string key = std::string(ctrl) + "/" + arith;
      const double ra = m4f->apply.at(key) / m4f->lines.at(key).insn_per_step;
      const double rb = m0->apply.at(key) / m0->lines.at(key).insn_per_step;
      apply_met += (ra <= 2.0 ? 1 : 0) + (rb <= 2.0 ? 1 : 0);
      md << "| " << ctrl << " | " << arith << " | " << fixed(m4f->apply.at(key), 2) << " | " << fixed(ra, 2) << " | "
         << fixed(m0->apply.at(key), 2) << " | " << fixed(rb, 2) << " |\n";
    }
  }
  md << "\napply() within twice the step: " << apply_met << " of 16.\n\n";

  md << "## Memory\n\n"
     << "state: `sizeof` the controller (state, coefficients, limits); code: symbol sizes of the\n"
     << "step function and everything it calls (libgcc included); stack: deepest frame sum along\n"
     << "those calls (`-fstack-usage`, libgcc from its disassembly).\n\n"
     << "| controller | arith | state bytes | RAM target | code bytes M4F | code bytes M0+ | stack bytes M4F | stack bytes M0+ |\n"
     << "| --- | --- | ---: | --- | ---: | ---: | ---: | ---: |\n";
  int ram_met = 0;
  int ram_total = 0;
  for (const char* arith : kAriths) {
    for (const char* ctrl : kControllers) {
      const std::string key = std::string(ctrl) + "/" + arith;
      const Measurement& a = m4f->lines.at(key);
      const Measurement& b = m0->lines.at(key);
      std::optional<double> ram;
      if (std::string(arith) == "q15") ram = std::string(ctrl).back() == '1' ? 32.0 : 48.0;
      const std::string state = a.state_bytes == b.state_bytes
                                    ? std::to_string(a.state_bytes)
                                    : std::to_string(a.state_bytes) + " / " + std::to_string(b.state_bytes);
      md << "| " << ctrl << " | " << arith << " | " << state << " | "
         << (ram ? verdict(static_cast<double>(a.state_bytes), ram, ram_met, ram_total) : std::string("-")) << " | "
         << a.code_bytes << " | " << b.code_bytes << " | " << a.stack_bytes << " | " << b.stack_bytes << " |\n";
    }
  }
  md << "\nRAM targets met: " << ram_met << " of " << ram_total << ".\n\n";

  md << "## Host throughput (Google Benchmark)\n\n";
  if (!host.contains("context")) {
    md << "Not run (no " << argv[4] << ").\n";
    std::ofstream out(argv[1]);
    out << md.str();
    std::cout << md.str();
    return out ? 0 : 1;
  }
  const auto& ctx = host["context"];
  md
     << "Host: " << ctx.value("num_cpus", 0) << " CPUs at " << ctx.value("mhz_per_cpu", 0) << " MHz, "
     << "benchmark library " << ctx.value("library_build_type", std::string("?")) << ", "
     << ctx.value("date", std::string("")) << "; this project built Release (-O3).\n\n"
     << "| benchmark | time |\n| --- | ---: |\n";
  for (const auto& b : host["benchmarks"]) {
    const std::string name = b.value("name", std::string("?"));
    if (name.rfind("step/", 0) == 0) {
      const double per_second = b.value("items_per_second", 0.0);
      md << "| `" << name << "` | " << (per_second > 0.0 ? fixed(1e9 / per_second, 2) : std::string("?"))
         << " ns per step |\n";
    } else {
      md << "| `" << name << "` (" << fixed(b.value("closed_loops", 0.0), 0) << " closed loops) | "
         << fixed(b.value("real_time", 0.0), 2) << " " << b.value("time_unit", std::string("")) << " per sweep |\n";
    }
  }

  std::ofstream out(argv[1]);
  out << md.str();
  std::cout << md.str();
  return out ? 0 : 1;
}
