// bench/host/bench_table.cpp: the Markdown tables of the benchmark results.
//
//   adrc_bench_table <out.md> <host.json> <core>=<core.txt>...
//
// <core>.txt: the QEMU output of the benchmark firmware of one core (m4f,
// m0plus, m3, m7, m33, rv32) as kept by bench/run_qemu.cmake (its BENCH lines
// and header); a core may come more than once (the -O2 and the -Os image, and
// on the Cortex-M4F the two images of the portable float path, whose lines
// say path=portable: they appear in the float table only). host.json:
// Google Benchmark's JSON output of adrc_bench_host (optional: without it the
// host section says so). Writes out.md and prints it. Compares with the
// targets of docs/benchmarks.md (Cortex-M4F and Cortex-M0+, GCC -O2); asserts
// nothing (the benchmark is not a test): exits 1 only when an input is
// missing or malformed.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

/// One BENCH line: its key=value fields.
using Fields = std::map<std::string, std::string>;

struct FirmwareRun {
  std::vector<std::string> headers;  // "adrc benchmark firmware, core ..., gcc ..."
  std::string qemu;                  // "QEMU emulator version ..."
  std::vector<Fields> lines;
};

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

Fields parse_fields(const std::string& line) {
  Fields f;
  std::istringstream in(line.substr(6));  // after "BENCH "
  std::string word;
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) f[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return f;
}

bool read_firmware(const std::string& path, const std::string& core, FirmwareRun& run) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("BENCH ", 0) == 0) {
      Fields f = parse_fields(line);
      if (f["core"] != core) return false;
      run.lines.push_back(std::move(f));
    } else if (line.rfind("adrc benchmark firmware", 0) == 0) {
      run.headers.push_back(line);
    } else if (line.rfind("QEMU emulator version", 0) == 0) {
      run.qemu = line;
    }
  }
  return true;
}

std::string get(const Fields& f, const char* key) {
  const auto it = f.find(key);
  return it == f.end() ? std::string() : it->second;
}
double number(const Fields& f, const char* key) {
  const std::string v = get(f, key);
  return v.empty() ? 0.0 : std::stod(v);
}

std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

/// The targets (GCC -O2; nullopt: reported only). Instructions per step and
/// step code of the Q15 ADRC and PIDF on the Cortex-M4F and M0+, and their
/// objects' RAM (run time and compile time); the float steps on the M4F.
struct Targets {
  std::optional<double> insn, code, ram;
};
Targets targets_of(const std::string& core, const Fields& f) {
  Targets t;
  const std::string ctrl = get(f, "ctrl"), arith = get(f, "arith");
  if (get(f, "opt") != "O2" || !get(f, "h_us").empty() || !get(f, "path").empty()) return t;
  const bool known = ctrl == "adrc1" || ctrl == "adrc2" || ctrl == "pidf1" || ctrl == "pidf2";
  if (!known) return t;
  const bool order1 = ctrl.back() == '1';
  if (arith == "q15") {
    const bool runtime = get(f, "form") == "runtime";
    if (core == "m4f") {
      t.insn = order1 ? 50.0 : 80.0;
      t.code = order1 ? 500.0 : 800.0;
    } else if (core == "m0plus") {
      t.insn = order1 ? 120.0 : 200.0;
      t.code = order1 ? 600.0 : 1000.0;
    }
    if (core == "m4f" || core == "m0plus") t.ram = runtime ? (order1 ? 40.0 : 56.0) : (order1 ? 20.0 : 28.0);
  } else if (core == "m4f" && arith == "float") {
    t.insn = order1 ? 24.0 : 32.0;
  }
  return t;
}

struct Tally {
  int met = 0, total = 0;
};
std::string verdict(double value, std::optional<double> target, Tally& tally) {
  if (!target) return "-";
  ++tally.total;
  const bool ok = value <= *target;
  tally.met += ok ? 1 : 0;
  return "<= " + fixed(*target, 0) + (ok ? " met" : " **missed**");
}

/// The row's name: controller, the fast-rate design, the form.
std::string row_name(const Fields& f) {
  std::string name = get(f, "ctrl");
  if (!get(f, "h_us").empty()) name += " (h = " + get(f, "h_us") + " us, extended)";
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: adrc_bench_table <out.md> <host.json> <core>=<core.txt>...\n";
    return 1;
  }
  std::vector<std::pair<std::string, FirmwareRun>> runs;  // in the order of the arguments, a core once
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    const std::string core = arg.substr(0, eq);
    if (eq == std::string::npos || core_name(core) == nullptr) {
      std::cerr << "adrc_bench_table: '" << arg << "' is not <core>=<file> with a known core\n";
      return 1;
    }
    auto it = runs.begin();
    while (it != runs.end() && it->first != core) ++it;
    if (it == runs.end()) it = runs.insert(runs.end(), {core, FirmwareRun{}});
    const std::size_t before = it->second.lines.size();
    if (!read_firmware(arg.substr(eq + 1), core, it->second) || it->second.lines.size() == before) {
      std::cerr << "adrc_bench_table: no BENCH lines of " << core << " in " << arg.substr(eq + 1)
                << " (run the bench_firmware_* tests first)\n";
      return 1;
    }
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
  for (const auto& [core, run] : runs) {
    for (const auto& h : run.headers) md << "- " << core_name(core)->name << ": " << h << "\n";
  }
  md << "- " << (runs.front().second.qemu.empty() ? "QEMU version not recorded" : runs.front().second.qemu)
     << ", `-icount shift=0,sleep=off`\n\n";

  Tally insn, code, ram;
  md << "## Q15 step()\n\n"
     << "Closed-loop scenario of `bench/scenario.hpp`, limits on, rate limit off; instructions executed\n"
     << "inside the step function minus an empty call (QEMU counts instructions, not cycles); code: the\n"
     << "step function and everything it calls; RAM: `sizeof` the controller (run time: gains, formats,\n"
     << "limits and states; compile time: the states alone); stack: the deepest frame sum. Targets: GCC\n"
     << "-O2 on the Cortex-M4F and M0+. The reference row is CMSIS-DSP's `arm_pid_q15` recurrence\n"
     << "written from its definition, with the error r - y.\n\n"
     << "| core | controller | form | opt | instructions | target | code bytes | target | RAM bytes | target | "
        "stack bytes |\n"
     << "| --- | --- | --- | --- | ---: | --- | ---: | --- | ---: | --- | ---: |\n";
  for (const auto& [core, run] : runs) {
    for (const char* opt : {"O2", "Os"}) {
      for (const auto& f : run.lines) {
        if (get(f, "arith") != "q15" || get(f, "opt") != opt || !get(f, "op").empty() || !get(f, "path").empty()) {
          continue;
        }
        const Targets t = targets_of(core, f);
        const double i = number(f, "insn_per_step"), c = number(f, "code_bytes"), r = number(f, "state_bytes");
        md << "| " << core_name(core)->name << " | " << row_name(f) << " | " << get(f, "form") << " | " << opt
           << " | " << fixed(i, 2) << " | " << verdict(i, t.insn, insn) << " | " << fixed(c, 0) << " | "
           << verdict(c, t.code, code) << " | " << fixed(r, 0) << " | " << verdict(r, t.ram, ram) << " | "
           << get(f, "stack_bytes") << " |\n";
      }
    }
  }
  md << "\nTargets met: instructions " << insn.met << " of " << insn.total << ", code " << code.met << " of "
     << code.total << ", RAM " << ram.met << " of " << ram.total << ".\n\n";

  md << "## Float and double step()\n\n"
     << "path: `fast` as shipped (on the Cortex-M4F, M7 and M33 the blocks loaded with one VLDM),\n"
     << "`portable` built with ADRC_PORTABLE_FLOAT_PATH=1 (plain C++, no inline assembly).\n\n"
     << "| core | controller | arith | opt | path | instructions | target | code bytes | state bytes | stack bytes |\n"
     << "| --- | --- | --- | --- | --- | ---: | --- | ---: | ---: | ---: |\n";
  Tally float_insn;
  for (const auto& [core, run] : runs) {
    for (const char* opt : {"O2", "Os"}) {
      for (const char* path : {"", "portable"}) {
        for (const auto& f : run.lines) {
          const std::string arith = get(f, "arith");
          if ((arith != "float" && arith != "double") || !get(f, "op").empty()) continue;
          if (get(f, "opt") != opt || get(f, "path") != path) continue;
          const Targets t = targets_of(core, f);
          const double i = number(f, "insn_per_step");
          md << "| " << core_name(core)->name << " | " << get(f, "ctrl") << " | " << arith << " | " << opt << " | "
             << (*path != '\0' ? path : "fast") << " | " << fixed(i, 2) << " | " << verdict(i, t.insn, float_insn)
             << " | " << get(f, "code_bytes") << " | " << get(f, "state_bytes") << " | " << get(f, "stack_bytes")
             << " |\n";
        }
      }
    }
  }
  md << "\nFloat targets met: " << float_insn.met << " of " << float_insn.total << ".\n\n";

  md << "## apply() against step()\n\n"
     << "Instructions per `apply()` of a coefficient set designed at compile time (alternating the\n"
     << "scenario's set and one with half its settling time, in the settled loop; the same\n"
     << "empty-call subtraction), and the ratio to the controller's own run-time step.\n\n"
     << "| core | controller | arith | opt | apply | step | apply / step |\n"
     << "| --- | --- | --- | --- | ---: | ---: | ---: |\n";
  int apply_met = 0, apply_total = 0;
  for (const auto& [core, run] : runs) {
    for (const auto& a : run.lines) {
      if (get(a, "op") != "apply" || !get(a, "path").empty()) continue;
      for (const auto& s : run.lines) {
        if (!get(s, "op").empty() || !get(s, "h_us").empty() || !get(s, "path").empty() ||
            get(s, "ctrl") != get(a, "ctrl") ||
            get(s, "arith") != get(a, "arith") || get(s, "opt") != get(a, "opt")) {
          continue;
        }
        if (get(s, "arith") == "q15" && get(s, "form") != "runtime") continue;
        const double ap = number(a, "insn_per_call"), st = number(s, "insn_per_step");
        ++apply_total;
        apply_met += ap <= 2.0 * st ? 1 : 0;
        md << "| " << core_name(core)->name << " | " << get(a, "ctrl") << " | " << get(a, "arith") << " | "
           << get(a, "opt") << " | " << fixed(ap, 2) << " | " << fixed(st, 2) << " | " << fixed(ap / st, 2)
           << " |\n";
      }
    }
  }
  md << "\napply() within twice the step: " << apply_met << " of " << apply_total << ".\n\n";

  md << "## Host throughput (Google Benchmark)\n\n";
  if (!host.contains("context")) {
    md << "Not run (no " << host_path << ").\n";
  } else {
    const auto& ctx = host["context"];
    md << "Host: " << ctx.value("num_cpus", 0) << " CPUs at " << ctx.value("mhz_per_cpu", 0) << " MHz, "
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
  }
  std::ofstream out(argv[1]);
  out << md.str();
  std::cout << md.str();
  return out ? 0 : 1;
}
