// Host checker of relay_tuner_target_test: runs the experiment of
// relay_firmware.hpp on the host (float, Q15, and Q15 handed over to a Q15
// ADRC) and compares the image's
// RELAY lines (float bits) with it: the same status, number of ticks and
// cycles, the measurement, model and design within 1e-4 relative (the same
// IEEE float operations; the math library's asinf / atanf / expf may differ
// in the last bit), y at the end of the tuned loop within 1e-4.
//   relay_tuner_check <QEMU output> <summary.md>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "relay_firmware.hpp"

namespace {

namespace rf = adrc::relay_firmware;

float from_bits(const std::string& hex) {
  const auto bits = static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16));
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::map<std::string, std::string> fields_of(const std::string& line) {
  std::map<std::string, std::string> f;
  std::istringstream in(line);
  for (std::string tok; in >> tok;) {
    const auto eq = tok.find('=');
    if (eq != std::string::npos) f[tok.substr(0, eq)] = tok.substr(eq + 1);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: relay_tuner_check <qemu output> <summary.md>\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  std::map<std::string, std::map<std::string, std::string>> lines;
  std::string ticks_summary;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("RELAY arith=", 0) == 0) {
      const auto f = fields_of(line);
      lines[f.at("arith")] = f;
    } else if (line.rfind("RELAY_TICK", 0) == 0 || line.rfind("RELAY_REFINE", 0) == 0) {
      ticks_summary += line + "\n";
    }
  }
  int failures = 0;
  std::ofstream summary(argv[2]);
  summary << "| arith | status | ticks | Ku | Pu (s) | Tset (s) | b0 | worst relative difference to the host |\n"
          << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const rf::Arith a : {rf::Arith::kFloat, rf::Arith::kQ15, rf::Arith::kQ15ToQ15}) {
    const char* arith = rf::name_of(a);
    const auto it = lines.find(arith);
    if (it == lines.end()) {
      std::fprintf(stderr, "relay_tuner_check: no RELAY line for %s\n", arith);
      ++failures;
      continue;
    }
    const auto& f = it->second;
    const rf::Outcome host = rf::run(a, [](auto&& step) { step(); }, [](auto&& refine) { refine(); });
    if (f.at("status") != adrc::to_string(host.status)) {
      std::fprintf(stderr, "relay_tuner_check: %s status %s, host %s\n", arith, f.at("status").c_str(),
                   adrc::to_string(host.status));
      ++failures;
    }
    if (std::stol(f.at("ticks")) != host.experiment_ticks || std::stol(f.at("cycles")) != host.result.measurement.cycles) {
      std::fprintf(stderr, "relay_tuner_check: %s ticks %s cycles %s, host %d %d\n", arith, f.at("ticks").c_str(),
                   f.at("cycles").c_str(), static_cast<int>(host.experiment_ticks),
                   static_cast<int>(host.result.measurement.cycles));
      ++failures;
    }
    const std::pair<const char*, float> want[] = {
        {"ku", host.result.measurement.ku}, {"pu", host.result.measurement.pu_s}, {"k", host.result.model.gain},
        {"t1", host.result.model.time_constant_s}, {"l", host.result.model.delay_s},
        {"tset", host.result.design.settling_time_s}, {"rule_tset", host.refinement.rule_settling_time_s},
        {"b0", host.result.design.b0}};
    double worst = 0.0;
    for (const auto& [name, value] : want) {
      const double got = static_cast<double>(from_bits(f.at(name)));
      const double rel = std::fabs(got - static_cast<double>(value)) / std::fabs(static_cast<double>(value));
      worst = std::fmax(worst, rel);
      if (!(rel <= 1e-4)) {
        std::fprintf(stderr, "relay_tuner_check: %s %s = %.9g, host %.9g\n", arith, name, got, static_cast<double>(value));
        ++failures;
      }
    }
    const double y_end = static_cast<double>(from_bits(f.at("y_end")));
    if (!(std::fabs(y_end - static_cast<double>(host.y_end)) <= 1e-4)) {
      std::fprintf(stderr, "relay_tuner_check: %s y_end = %.9g, host %.9g\n", arith, y_end, static_cast<double>(host.y_end));
      ++failures;
    }
    std::printf("relay_tuner_check %s: status %s, %d ticks, Ku %.6g, Pu %.6g s, Tset %.6g s, b0 %.6g; worst relative "
                "difference to the host %.3g, y_end %.7g (host %.7g)\n",
                arith, f.at("status").c_str(), static_cast<int>(host.experiment_ticks),
                static_cast<double>(from_bits(f.at("ku"))), static_cast<double>(from_bits(f.at("pu"))),
                static_cast<double>(from_bits(f.at("tset"))), static_cast<double>(from_bits(f.at("b0"))), worst, y_end,
                static_cast<double>(host.y_end));
    summary << "| " << arith << " | " << f.at("status") << " | " << host.experiment_ticks << " | "
            << from_bits(f.at("ku")) << " | " << from_bits(f.at("pu")) << " | " << from_bits(f.at("tset")) << " | "
            << from_bits(f.at("b0")) << " | " << worst << " |\n";
  }
  summary << "\n" << ticks_summary;
  std::printf("%s", ticks_summary.c_str());
  if (failures != 0) std::fprintf(stderr, "relay_tuner_check: %d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
