// adrc_tools/pil_run.hpp: `adrc pil`, processor in the loop (docs/pil.md):
// the run of `adrc sim` (the same RunSpec, the plant in double on the host,
// run_closed_loop_with) with the controller on a target: QEMU running a PIL
// image, or a board on a serial port. The host designs the coefficient set
// and sends its bytes; every tick sends (r, y, u_ff, manual) and gets back
// u, the controller's flags and the counter ticks of the step.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc_tools/closed_loop_run.hpp"
#include "adrc_tools/pil_link.hpp"

namespace adrc::tools {

struct PilOptions {
  RunSpec spec;               ///< controller adrc, pidf or pidf-exact; arithmetic float or q15
  std::string target;         ///< a preset (m4f, m0plus, m3, m7, m33, rv32): QEMU with its PIL image
  std::string image;          ///< the image for --target ("": found from `self`)
  std::string port;           ///< a serial port instead of --target
  unsigned baud = 115200;     ///< of --port
  std::string qemu_dir;       ///< where qemu-system-* are ("": PATH)
  std::string self;           ///< argv[0], for finding the image
  FaultInjection faults;
  double resend_timeout_s = 0.05;
  double link_timeout_s = 5.0;
  /// "", or a defect of a set sent (and refused) after the real one, before
  /// the run: version, size, controller, precision (docs/pil.md).
  std::string foreign;
  /// "", or a file: write the set frame's payload (header and set bytes)
  /// there and return without a target (for another host implementation).
  std::string set_out;
};

struct PilResult {
  RunResult run;                      ///< the closed loop with the target's commands
  std::vector<std::uint32_t> ticks;   ///< counter ticks of each step()
  std::vector<std::uint8_t> flags;    ///< pil::kFlag* after each step()
  std::vector<std::string> csv_cells; ///< ",target_ticks,target_insn,target_flags" per tick
  nlohmann::ordered_json summary;     ///< the --json summary
};

/// Checks the options (UsageError), runs the experiment in process and on
/// the target, and compares them. Throws PilError when the link fails.
[[nodiscard]] PilResult run_pil(const PilOptions& options);

/// The CSV columns run_pil() adds to adrc sim's.
inline constexpr const char* kPilCsvHeader = ",target_ticks,target_insn,target_flags";

}  // namespace adrc::tools
