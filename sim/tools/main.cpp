// adrc: the host command line of the adrc library.
//   adrc tune  --order N --tsettle S --g G --b0 B [--h H] [--y-scale Y --u-scale U]
//              [--json | --emit cpp | --emit c --name NAME [--out-dir DIR]]
//   adrc check --order N --tsettle S --g G --b0 B --h H (--plant-order M --K K --T T [--D D] | --integrating --K K)
//              [--delay S] [--latency 0|1] [--controller adrc|pidf|pidf-exact] [--json] [--plot FILE.png]
//   adrc identify --csv FILE [--model auto|fopdt|sopdt|ipdt] [--ms-max M] [--u-peak P] [--compare simc]
//              [--json] [--plot FILE.png]     (exit status 3 when the data cannot carry a design)
//   adrc sim   --order N --tsettle S --g G --b0 B --h H --plant-order M --K K --T T [--D D] --r R
//              --duration D [--umin U --umax U] --controller adrc|pidf|pidf-exact|suggested --arith double|float|q15
//              [--y-scale Y --u-scale U] [--u-ff U] [--against-double] [-o FILE]
//              [--delay S] [--noise SIGMA [--seed N]] [--load-step T,V] [--rate R] [--manual-until T,U]
//              [--json] [--plot FILE.png]
//   adrc pil   (the design, plant and run options of adrc sim; --controller adrc|pidf|pidf-exact --arith float|q15)
//              (--target m4f|m0plus|m3|m7|m33|rv32 [--image FILE.elf] | --port TTY [--baud N])
//              [--corrupt-every N] [--drop-every N] [--resend-timeout S] [--link-timeout S]
//              [--foreign version|size|controller|precision] [-o FILE] [--json]     (docs/pil.md)
// Invalid input exits with status 2 and one line on stderr that names the
// option and what it allows; `adrc <subcommand> --help` lists the options.
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <string>

#include "adrc/version.h"
#include "adrc_tools/closed_loop_run.hpp"
#include "adrc_tools/design_report.hpp"
#include "adrc_tools/identify.hpp"
#include "adrc_tools/loop_check.hpp"
#include "adrc_tools/plot.hpp"
#include "adrc_tools/usage_error.hpp"
#include "autotune.hpp"
#include "cli_options.hpp"

namespace {

constexpr int kUsageExit = 2;
/// adrc identify: the record cannot carry a design (the reasons on stderr and in the output).
constexpr int kNotUsableExit = 3;

/// The command as the generated files quote it (--out-dir left out: it
/// does not change what they hold, so a file regenerated elsewhere is the same).
std::string command_line_of(int argc, char** argv) {
  std::string s = "adrc";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out-dir") {
      ++i;
      continue;
    }
    if (arg.rfind("--out-dir=", 0) == 0) continue;
    s += " " + arg;
  }
  return s;
}

int run_tune(const adrc::tools::cli::TuneArgs& a, const std::string& command_line) {
  if (a.json) {
    std::printf("%s\n", adrc::tools::tune_json(a.request).dump(2).c_str());
  } else if (a.emit == "cpp") {
    std::fputs(adrc::tools::tune_cpp(a.request, command_line).c_str(), stdout);
  } else if (a.emit == "c") {
    const adrc::tools::CSources files = adrc::tools::tune_c(a.request, command_line, a.c_name);
    const std::string stem = a.out_dir + "/" + a.c_name;
    for (const auto& [path, text] : {std::pair{stem + ".h", &files.header}, std::pair{stem + ".cpp", &files.source}}) {
      std::ofstream f(path, std::ios::binary);
      f << *text;
      if (!f.good()) throw adrc::tools::UsageError("--out-dir", "cannot write " + path);
      std::printf("wrote %s\n", path.c_str());
    }
  } else {
    std::fputs(adrc::tools::tune_text(a.request).c_str(), stdout);
  }
  return 0;
}

/// --against-double: the same run in double, the differences on stderr.
void report_against_double(const adrc::tools::cli::SimArgs& a, const adrc::tools::RunResult& result) {
  adrc::tools::RunSpec in_double = a.spec;
  in_double.arithmetic = adrc::tools::Arithmetic::kDouble;
  const adrc::tools::RunResult ref = adrc::tools::run_closed_loop(in_double);
  const auto& y = result.trajectory.y;
  const auto& u = result.trajectory.u;
  double dy = 0.0, du = 0.0;
  for (std::size_t k = 0; k < y.size() && k < ref.trajectory.y.size(); ++k) {
    dy = std::fmax(dy, std::fabs(y[k] - ref.trajectory.y[k]));
    du = std::fmax(du, std::fabs(u[k] - ref.trajectory.u[k]));
  }
  const double end = y.empty() ? 0.0 : std::fabs(y.back() - ref.trajectory.y.back());
  const double r = std::fabs(a.spec.r);
  std::fprintf(stderr, "against double: max |y - y_double| = %.3g (%.3g |r|), at the end %.3g (%.3g |r|); "
                       "max |u - u_double| = %.3g",
               dy, dy / r, end, end / r, du);
  if (result.scaling) {
    std::fprintf(stderr, "; Q15: %.3g LSB of y, %.3g LSB of u", dy / (result.scaling->y_full_scale / 32768.0),
                 du / (result.scaling->u_full_scale / 32768.0));
  }
  std::fprintf(stderr, "\n");
}

int run_check(const adrc::tools::cli::CheckArgs& a) {
  const adrc::tools::CheckResult result = adrc::tools::check_loop(a.request);
  if (a.json) {
    std::printf("%s\n", adrc::tools::check_json(a.request, result).dump(2).c_str());
  } else {
    std::fputs(adrc::tools::check_text(a.request, result).c_str(), stdout);
  }
  if (!a.plot.empty()) adrc::tools::draw_plot(adrc::tools::check_plot_data(a.request, result), a.plot);
  return 0;
}

int run_identify(const adrc::tools::cli::IdentifyArgs& a) {
  const adrc::tools::Identified model = adrc::tools::identify_csv(a.csv, a.options);
  if (a.json) {
    std::printf("%s\n", adrc::tools::identify_json(model).dump(2).c_str());
  } else {
    std::fputs(adrc::tools::identify_text(model).c_str(), stdout);
  }
  if (!a.plot.empty()) adrc::tools::draw_plot(adrc::tools::identify_plot_data(model), a.plot);
  if (!model.usable()) {
    for (const auto& reason : model.refusals) std::fprintf(stderr, "adrc identify: no design suggested: %s\n", reason.c_str());
    return kNotUsableExit;
  }
  return 0;
}

/// --json of adrc sim: the figures of the step (before the load step, if any) and of the load.
void print_sim_json(const adrc::tools::cli::SimArgs& a, const adrc::tools::RunResult& result) {
  const adrc_sim::Trajectory& t = result.trajectory;
  const double h = a.spec.sample_period_s;
  std::size_t load_from = t.t.size();
  if (a.spec.load_step) {
    load_from = 0;
    while (load_from < t.t.size() && t.t[load_from] < a.spec.load_step->first - 1e-9 * h) ++load_from;
  }
  adrc_sim::Trajectory before = t;
  for (auto* v : {&before.t, &before.r, &before.y, &before.u}) v->resize(load_from);
  const adrc::tools::StepMetrics m = adrc::tools::step_metrics(before, h);
  double u_peak = 0.0, load_iae = 0.0;
  for (std::size_t k = 0; k < load_from; ++k) u_peak = std::fmax(u_peak, std::fabs(t.u[k]));
  for (std::size_t k = load_from; k < t.t.size(); ++k) load_iae += std::fabs(t.y[k] - t.r[k]) * h;
  // Measured figures to 6 significant digits (null when not finite, e.g. not settled within the run).
  auto finite = [](double x) {
    return std::isfinite(x) ? nlohmann::ordered_json(std::stod(adrc::tools::format_significant(x, 6)))
                            : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json j;
  j["overshoot_pct"] = finite(m.overshoot_pct);
  j["settling_time_s"] = finite(m.settling_time_s);
  j["iae"] = finite(m.iae);
  j["u_peak"] = finite(u_peak);
  if (a.spec.load_step) j["load_iae"] = finite(load_iae);
  j["band"] = 0.02;
  j["until_s"] = load_from < t.t.size() ? t.t[load_from] : (t.t.empty() ? 0.0 : t.t.back());
  std::printf("%s\n", j.dump(2).c_str());
}

int run_sim(const adrc::tools::cli::SimArgs& a) {
  const adrc::tools::RunResult result = adrc::tools::run_closed_loop(a.spec);
  if (a.against_double) report_against_double(a, result);
  if (!a.plot.empty()) {
    char title[200];
    std::snprintf(title, sizeof title, "adrc sim: order %d, Tset %.4g s, g %.4g, b0 %.4g, h %.4g s, dead time %.4g s",
                  a.spec.design.order, a.spec.design.settling_time_s, a.spec.design.observer_factor, a.spec.design.b0,
                  a.spec.sample_period_s, a.spec.delay_s);
    adrc::tools::draw_plot(adrc::tools::sim_plot_data(result.trajectory, title), a.plot);
  }
  if (a.json) print_sim_json(a, result);
  if (a.output.empty() || a.output == "-") {
    if (!a.json) adrc::tools::write_csv(stdout, result.trajectory, result.y_measured);
    return 0;
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(a.output.c_str(), "w"), &std::fclose);
  if (!file) throw adrc::tools::UsageError("--output", "cannot open '" + a.output + "' for writing; allowed: a writable file, or - for stdout");
  adrc::tools::write_csv(file.get(), result.trajectory, result.y_measured);
  return 0;
}

/// adrc pil: the CSV of adrc sim plus the target's cost per step, or the summary (--json).
int run_pil(const adrc::tools::cli::PilArgs& a, const char* self) {
  adrc::tools::PilOptions options = a.options;
  options.self = self;
  const adrc::tools::PilResult result = adrc::tools::run_pil(options);
  if (!options.set_out.empty()) {
    if (a.json) std::printf("%s\n", result.summary.dump(2).c_str());
    return 0;
  }
  if (a.json) std::printf("%s\n", result.summary.dump(2).c_str());
  if (a.output.empty() || a.output == "-") {
    if (!a.json) {
      adrc::tools::write_csv(stdout, result.run.trajectory, result.run.y_measured, adrc::tools::kPilCsvHeader,
                             result.csv_cells);
    }
    return 0;
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(a.output.c_str(), "w"), &std::fclose);
  if (!file) throw adrc::tools::UsageError("--output", "cannot open '" + a.output + "' for writing; allowed: a writable file, or - for stdout");
  adrc::tools::write_csv(file.get(), result.run.trajectory, result.run.y_measured, adrc::tools::kPilCsvHeader,
                         result.csv_cells);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (adrc::tools::cli::autotune_requested(argc, argv)) return adrc::tools::cli::run_autotune(argc, argv);
  adrc::tools::cli::CommandLine cli;
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc > 1 && argv[1][0] != '-' && first != "tune" && first != "sim" && first != "check" && first != "identify" &&
      first != "pil") {
    std::fprintf(stderr, "adrc: %s: unknown subcommand; allowed: tune, sim, check, identify, pil (see 'adrc --help')\n", argv[1]);
    return kUsageExit;
  }
  try {
    cli.app().parse(argc, argv);
  } catch (const CLI::CallForVersion&) {
    std::printf("adrc %s\n", ADRC_VERSION_STRING);
    return 0;
  } catch (const CLI::Success& e) {  // --help
    return cli.app().exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n", cli.selected_name().c_str(), cli.describe(e).c_str());
    return kUsageExit;
  }
  try {
    if (cli.tune_selected()) return run_tune(cli.tune_args(), command_line_of(argc, argv));
    if (cli.check_selected()) return run_check(cli.check_args());
    if (cli.identify_selected()) return run_identify(cli.identify_args());
    if (cli.pil_selected()) return run_pil(cli.pil_args(), argv[0]);
    return run_sim(cli.sim_args());
  } catch (const adrc::tools::UsageError& e) {
    std::fprintf(stderr, "%s: %s\n", cli.selected_name().c_str(), e.what());
    return kUsageExit;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", cli.selected_name().c_str(), e.what());
    return 1;
  }
}
