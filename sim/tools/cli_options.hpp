// sim/tools/cli_options.hpp: the options of `adrc tune` and `adrc sim`
// (CLI11), their checks, and the one-line error text for what CLI11 rejects.
// Every number is checked before CLI11 converts it: a finite number in the
// option's range, else an error that names the option and what it allows.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "adrc_tools/closed_loop_run.hpp"
#include "adrc_tools/design_report.hpp"
#include "adrc_tools/identify.hpp"
#include "adrc_tools/loop_check.hpp"
#include "adrc_tools/pil_run.hpp"

namespace adrc::tools::cli {

/// What `adrc tune` was given.
struct TuneArgs {
  TuneRequest request;
  bool json = false;
  std::string emit;     ///< "", "cpp" or "c"
  std::string c_name;   ///< --emit c: NAME of NAME.h / NAME.cpp and of the C functions
  std::string out_dir;  ///< --emit c: where to write them ("" = the working directory)
};

/// What `adrc sim` was given.
struct SimArgs {
  RunSpec spec;
  PlantSpec plant;
  std::string output;  ///< "" or "-": stdout
  bool json = false;   ///< the step's figures as JSON instead of the CSV on stdout
  std::string plot;    ///< "" or a PNG to draw
  bool against_double = false;  ///< also run the controller in double and report the difference on stderr
};

/// What `adrc check` was given.
struct CheckArgs {
  CheckRequest request;
  bool json = false;
  std::string plot;  ///< "" or a PNG to draw
};

/// What `adrc identify` was given.
struct IdentifyArgs {
  std::string csv;
  IdentifyOptions options;
  bool json = false;
  std::string plot;  ///< "" or a PNG to draw
};

/// What `adrc pil` was given.
struct PilArgs {
  PilOptions options;
  PlantSpec plant;
  std::string output;  ///< "" or "-": stdout
  bool json = false;   ///< the summary as JSON instead of the CSV on stdout
};

/// Adds the subcommands; the parsed values land in `tune` and `sim` once
/// finish_tune() / finish_sim() have run after a successful parse.
class CommandLine {
 public:
  CommandLine();
  CLI::App& app() { return app_; }
  [[nodiscard]] bool tune_selected() const { return tune_->parsed(); }
  [[nodiscard]] bool sim_selected() const { return sim_->parsed(); }
  [[nodiscard]] bool check_selected() const { return check_->parsed(); }
  [[nodiscard]] bool identify_selected() const { return identify_->parsed(); }
  [[nodiscard]] bool pil_selected() const { return pil_ != nullptr && pil_->parsed(); }
  /// Collects the parsed values (optional options, cross-option checks);
  /// throws UsageError.
  [[nodiscard]] TuneArgs tune_args() const;
  [[nodiscard]] SimArgs sim_args() const;
  [[nodiscard]] CheckArgs check_args() const;
  [[nodiscard]] IdentifyArgs identify_args() const;
  [[nodiscard]] PilArgs pil_args() const;
  /// The one-line message for a CLI11 parse error, naming the option and
  /// what it allows.
  [[nodiscard]] std::string describe(const CLI::ParseError& error) const;
  /// "adrc tune", "adrc sim", "adrc check", "adrc identify" or "adrc".
  [[nodiscard]] std::string selected_name() const;

 private:
  enum class Range { kAny, kPositive, kNonZero, kNonNegative };
  void add_pil_subcommand();
  void add_design_options(CLI::App* sub);
  CLI::Option* add_number(CLI::App* sub, const std::string& name, double& value, const std::string& help, Range range);
  CLI::Option* add_order(CLI::App* sub, const std::string& name, int& value, const std::string& help);
  CLI::Option* add_choice(CLI::App* sub, const std::string& name, std::string& value, const std::string& help,
                          const std::vector<std::string>& choices);
  [[nodiscard]] std::string allowed_for(const std::string& name) const;
  void add_plant_options(CLI::App* sub);
  /// The run of adrc sim's (and adrc pil's) options on `sub`; throws UsageError.
  [[nodiscard]] RunSpec run_spec_of(const CLI::App* sub, PlantSpec* plant) const;
  /// The plant of --plant-order/--K/--T/--D or --integrating --K; throws UsageError.
  [[nodiscard]] PlantSpec plant_of(const CLI::App* sub) const;
  /// --delay-compensation N|auto (check and sim).
  void add_delay_compensation(CLI::App* sub);
  /// Its value: 0 when not given; auto from the dead time and latency.
  /// Throws UsageError as check_delay_compensation() does.
  [[nodiscard]] int delay_compensation_of(const CLI::App* sub, ControllerKind controller, Arithmetic arithmetic,
                                          double delay_s, int latency) const;
  /// Throws UsageError unless empty or ending in .png.
  static void check_plot_name(const std::string& name);
  /// "T,V": two finite numbers separated by a comma.
  CLI::Option* add_pair(CLI::App* sub, const std::string& name, std::string& value, const std::string& help,
                        const std::string& what);

  CLI::App app_;
  std::map<std::string, std::string> allowed_;  ///< option name -> what it allows
  CLI::App* tune_ = nullptr;
  CLI::App* sim_ = nullptr;
  CLI::App* check_ = nullptr;
  CLI::App* identify_ = nullptr;
  CLI::App* pil_ = nullptr;
  // adrc pil's own options.
  std::string pil_target_, pil_image_, pil_port_, pil_qemu_dir_, pil_foreign_, pil_set_out_;
  unsigned pil_baud_ = 115200, pil_corrupt_every_ = 0, pil_drop_every_ = 0;
  double pil_resend_timeout_ = 0.05, pil_link_timeout_ = 5.0;
  // Raw values; presence is read from the CLI::Option counts.
  int order_ = 1, plant_order_ = 1;
  double tsettle_ = 0, g_ = 0, b0_ = 0, h_ = 0, y_scale_ = 0, u_scale_ = 0, umin_ = 0, umax_ = 0, u_ff_ = 0;
  double k_ = 0, t_ = 0, d_ = 1, r_ = 0, duration_ = 0;
  double delay_ = 0, noise_ = 0, rate_ = 0, ms_max_ = 1.6, u_peak_ = 5.0;
  int latency_ = 0;
  unsigned long long seed_ = 1;
  std::string load_step_, manual_until_, csv_, delay_compensation_;
  bool json_ = false, against_double_ = false, integrating_ = false;
  std::string emit_, c_name_, out_dir_ = ".", controller_, arith_, output_, model_ = "auto", compare_, plot_;
};

}  // namespace adrc::tools::cli
