// sim/tools/autotune.hpp: `adrc sim --autotune relay`, the relay experiment of
// adrc/relay_tuner.hpp on a simulated plant and then the tuned loop
// (docs/tuning.md, "Tuning on the target").
#pragma once

namespace adrc::tools::cli {

/// True when the command line is `adrc sim ... --autotune ...`.
[[nodiscard]] bool autotune_requested(int argc, char** argv);
/// Parses the sim subcommand's autotune options (argv[1] == "sim") and runs
/// it; returns the exit status (0; 2 on a usage error; 3 when the
/// experiment aborts).
[[nodiscard]] int run_autotune(int argc, char** argv);

}  // namespace adrc::tools::cli
