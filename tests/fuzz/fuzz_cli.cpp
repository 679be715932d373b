// fuzz_cli: the `adrc` command-line parser (sim/tools/cli_options.cpp) with
// arbitrary argument vectors: the input is split at NUL bytes into up to 40
// arguments after "adrc".
//
// Checked, as main() relies on: parsing either succeeds or throws a
// CLI::ParseError (help and version included) or an adrc::tools::UsageError,
// never anything else; every error message is one non-empty line; an
// accepted `adrc tune` produces its text, JSON and C++ output without
// throwing anything but UsageError. (`adrc sim` is parsed and checked, not
// run: a run may legitimately take minutes.)
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "adrc_tools/design_report.hpp"
#include "adrc_tools/usage_error.hpp"
#include "cli_options.hpp"
#include "fuzz_common.hpp"

namespace {

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

void run_tune(const adrc::tools::cli::TuneArgs& a) {
  try {
    ADRC_FUZZ_CHECK(!adrc::tools::tune_text(a.request).empty());
    ADRC_FUZZ_CHECK(!adrc::tools::tune_json(a.request).dump().empty());
    ADRC_FUZZ_CHECK(!adrc::tools::tune_cpp(a.request, "adrc tune").empty());
  } catch (const adrc::tools::UsageError& e) {
    ADRC_FUZZ_CHECK(one_line(e.what()));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"adrc"};
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < 41; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty() && args.size() < 41) args.push_back(current);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int argc = static_cast<int>(args.size());

  adrc::tools::cli::CommandLine cli;
  try {
    cli.app().parse(argc, argv.data());
  } catch (const CLI::Success&) {  // --help, --version
    return 0;
  } catch (const CLI::ParseError& e) {
    ADRC_FUZZ_CHECK(one_line(cli.describe(e)));
    return 0;
  }
  // Anything else escaping parse() (std::out_of_range, ...) reaches libFuzzer
  // as an uncaught exception: a finding.
  try {
    if (cli.tune_selected()) {
      run_tune(cli.tune_args());
    } else {
      ADRC_FUZZ_CHECK(cli.sim_selected());
      (void)cli.sim_args();
    }
  } catch (const adrc::tools::UsageError& e) {
    ADRC_FUZZ_CHECK(one_line(e.what()));
  }
  return 0;
}
