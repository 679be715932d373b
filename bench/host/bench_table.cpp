// bench/host/bench_table.cpp: the Markdown table of the benchmark results.
//
//   adrc_bench_table <out.md> <host.json> <core>=<core.txt>...
//
// <core>.txt: the QEMU output of the benchmark firmware of one core (m4f,
// m0plus, m3, m7, m33, rv32) as kept by bench/run_qemu.cmake (its BENCH lines
// and header); host.json: Google Benchmark's JSON output of adrc_bench_host
// (optional: without it the host section says so). Writes out.md and prints it.
// Compares with the targets of the benchmark issue (M4F and M0+); asserts
// nothing (the benchmark is not a test): exits 1 only when an input is
// missing or malformed.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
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
const char* const kAriths[] = {"q15", "float", "double"};

/// How the table names a core, and the QEMU machine it ran on.
struct CoreName {
  const char* core;
  const char* name;
  const char* machine;
};
constexpr CoreName kCoreNames[] = {
    {"m4f", "Cortex-M4F", "netduinoplus2"}, {"m0plus", "Cortex-M0+", "microbit (Cortex-M0)"},
    {"m3", "Cortex-M3", "mps2-an385"},      {"m7", "Cortex-M7", "mps2-an500"},
    {"m33", "Cortex-M33", "mps2-an505"},    {"rv32", "RV32IMAC", "riscv32 virt"},
};
const CoreName* core_name(const std::string& core) {
  for (const auto& c : kCoreNames) {
    if (core == c.core) return &c;
  }
  return nullptr;
}

std::optional<FirmwareRun> read_firmware(const std::string& path, const std::string& core) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  FirmwareRun run;
  const std::regex bench(
      "^BENCH core=" + core +
      " ctrl=(adrc1|adrc2|pidf1|pidf2) arith=(float|double|q15) insn_per_step=([0-9]+(\\.[0-9]+)?) "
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
  if (core == "m0plus" && arith == "q15") return order1 ? 80.0 : 130.0;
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
  if (argc < 4) {
    std::cerr << "usage: adrc_bench_table <out.md> <host.json> <core>=<core.txt>...\n";
    return 1;
  }
  std::vector<std::pair<std::string, FirmwareRun>> runs;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    const std::string core = arg.substr(0, eq);
    if (eq == std::string::npos || core_name(core) == nullptr) {
      std::cerr << "adrc_bench_table: '" << arg << "' is not <core>=<file> with a known core\n";
      return 1;
    }
    const auto run = read_firmware(arg.substr(eq + 1), core);
    if (!run) {
      std::cerr << "adrc_bench_table: no result for " << core << " (run the bench_firmware_* tests first)\n";
      return 1;
    }
    const std::size_t expected = core == "m7" ? 12U : 8U;
    if (run->lines.size() != expected || !run->fast || run->apply.size() != 8U) {
      std::cerr << "adrc_bench_table: " << core << ": expected " << expected
                << " BENCH lines, the fast-rate line and 8 op=apply lines, got " << run->lines.size()
                << (run->fast ? " with it" : " without it") << " and " << run->apply.size() << "\n";
      return 1;
    }
    runs.emplace_back(core, *run);
  }
  const char* const host_path = argv[2];
  std::ifstream host_in(host_path);
  nlohmann::json host;
  if (host_in) {
    try {
      host_in >> host;
    } catch (const std::exception& e) {
      std::cerr << "adrc_bench_table: " << host_path << ": " << e.what() << "\n";
      return 1;
    }
  }

  std::ostringstream md;
  md << "# Benchmark results\n\n"
     << "Written by `cmake --workflow --preset bench` (test `bench_table`, `bench/host/bench_table.cpp`);\n"
     << "method and analysis in `docs/benchmarks.md`.\n\n";
  for (const auto& [core, run] : runs) md << "- " << core_name(core)->name << ": " << run.header << "\n";
  md << "- " << (runs.front().second.qemu.empty() ? "QEMU version not recorded" : runs.front().second.qemu)
     << ", `-icount shift=0,sleep=off`\n\n";

  md << "## Instructions per step()\n\n"
     << "Closed-loop scenario of `bench/scenario.hpp`, limits on, rate limit off, input checks on;\n"
     << "instructions executed inside the step function minus an empty call (QEMU counts\n"
     << "instructions, not cycles; SysTick under `-icount shift=0` on the Cortex-M cores, minstret on\n"
     << "RV32). Cortex-M0+ code runs on QEMU's Cortex-M0 (`microbit`). double: only where the FPU\n"
     << "has double precision (Cortex-M7).\n\n"
     << "| core (QEMU machine) | controller | arith | instructions per step | target |\n"
     << "| --- | --- | --- | ---: | --- |\n";
  int met = 0;
  int total = 0;
  for (const auto& [core, run] : runs) {
    const CoreName* name = core_name(core);
    for (const char* arith : kAriths) {
      for (const char* ctrl : kControllers) {
        const auto it = run.lines.find(std::string(ctrl) + "/" + arith);
        if (it == run.lines.end()) continue;
        md << "| " << name->name << " (" << name->machine << ") | " << ctrl << " | " << arith << " | "
           << fixed(it->second.insn_per_step, 2) << " | "
           << verdict(it->second.insn_per_step, insn_target(core, ctrl, arith), met, total) << " |\n";
      }
    }
  }
  md << "\nInstruction targets met: " << met << " of " << total << " (targets exist for the Cortex-M4F and the\n"
     << "Cortex-M0+ only).\n\n";
  md << "The order-2 Q15 ADRC at h = 0.1 ms (the same scenario for as many seconds; its design sets\n"
     << "`fraction_bits`, so the step takes the wide observer of `docs/fixed-point.md`), against h = 1 ms:\n\n"
     << "| core | adrc2 q15, h = 0.1 ms | adrc2 q15, h = 1 ms |\n| --- | ---: | ---: |\n";
  for (const auto& [core, run] : runs) {
    md << "| " << core_name(core)->name << " | " << fixed(run.fast->insn_per_step, 2) << " | "
       << fixed(run.lines.at("adrc2/q15").insn_per_step, 2) << " |\n";
  }

  md << "\n## apply() against step()\n\n"
     << "Instructions per `apply()` of a coefficient set designed at compile time (alternating the\n"
     << "scenario's set and one with half its settling time, in the settled loop; the same\n"
     << "empty-call subtraction), and the ratio to the controller's own step (issue 18: at most 2).\n\n"
     << "| core | controller | arith | apply | step | apply / step |\n| --- | --- | --- | ---: | ---: | ---: |\n";
  int apply_met = 0;
  int apply_total = 0;
  for (const auto& [core, run] : runs) {
    for (const char* arith : {"q15", "float"}) {
      for (const char* ctrl : kControllers) {
        const std::string key = std::string(ctrl) + "/" + arith;
        const double a = run.apply.at(key);
        const double st = run.lines.at(key).insn_per_step;
        ++apply_total;
        apply_met += a <= 2.0 * st ? 1 : 0;
        md << "| " << core_name(core)->name << " | " << ctrl << " | " << arith << " | " << fixed(a, 2) << " | "
           << fixed(st, 2) << " | " << fixed(a / st, 2) << " |\n";
      }
    }
  }
  md << "\napply() within twice the step: " << apply_met << " of " << apply_total << ".\n";

  md << "\n## Memory\n\n"
     << "state: `sizeof` the controller (state, coefficients, limits); code: symbol sizes of the\n"
     << "step function and everything it calls (libgcc included); stack: deepest frame sum along\n"
     << "those calls (`-fstack-usage`, libgcc from its disassembly).\n\n"
     << "| core | controller | arith | state bytes | RAM target | code bytes | stack bytes |\n"
     << "| --- | --- | --- | ---: | --- | ---: | ---: |\n";
  int ram_met = 0;
  int ram_total = 0;
  for (const auto& [core, run] : runs) {
    for (const char* arith : kAriths) {
      for (const char* ctrl : kControllers) {
        const auto it = run.lines.find(std::string(ctrl) + "/" + arith);
        if (it == run.lines.end()) continue;
        const Measurement& m = it->second;
        std::optional<double> ram;
        if (std::string(arith) == "q15") ram = std::string(ctrl).back() == '1' ? 32.0 : 48.0;
        md << "| " << core_name(core)->name << " | " << ctrl << " | " << arith << " | " << m.state_bytes << " | "
           << (ram ? verdict(static_cast<double>(m.state_bytes), ram, ram_met, ram_total) : std::string("-"))
           << " | " << m.code_bytes << " | " << m.stack_bytes << " |\n";
      }
    }
  }
  md << "\nRAM targets met: " << ram_met << " of " << ram_total << ".\n\n";

  md << "## Host throughput (Google Benchmark)\n\n";
  if (!host.contains("context")) {
    md << "Not run (no " << host_path << ").\n";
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
