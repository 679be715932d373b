// Option parsing of the `adrc` command line (CLI11).
#include "cli_options.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "adrc/adrc.hpp"
#include "adrc/version.h"
#include "adrc_tools/usage_error.hpp"

namespace adrc::tools::cli {
namespace {

/// Largest number of ticks `adrc sim` writes (about 1 GB of CSV).
constexpr double kMaxTicks = 1e7;

/// Parses the whole string as a finite double (overflow gives infinity, so it fails).
bool parse_finite(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

std::string after(const std::string& text, const std::string& marker) {
  const auto pos = text.find(marker);
  return pos == std::string::npos ? std::string() : text.substr(pos + marker.size());
}

std::pair<double, double> split_pair(const std::string& s) {
  const auto comma = s.find(',');
  return {std::strtod(s.substr(0, comma).c_str(), nullptr), std::strtod(s.substr(comma + 1).c_str(), nullptr)};
}

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

CLI::Option* CommandLine::add_number(CLI::App* sub, const std::string& name, double& value, const std::string& help,
                                     Range range) {
  const char* allowed = range == Range::kPositive   ? "a finite number > 0"
                        : range == Range::kNonZero  ? "a finite non-zero number"
                        : range == Range::kNonNegative ? "a finite number >= 0"
                                                    : "a finite number";
  const char* type = range == Range::kPositive      ? "X>0"
                     : range == Range::kNonZero     ? "X!=0"
                     : range == Range::kNonNegative ? "X>=0"
                                                    : "X";
  allowed_[name] = allowed;
  auto check = [range, allowed](std::string& s) -> std::string {
    double x = 0.0;
    bool ok = parse_finite(s, x);
    if (ok && range == Range::kPositive) ok = x > 0.0;
    if (ok && range == Range::kNonZero) ok = x != 0.0;
    if (ok && range == Range::kNonNegative) ok = x >= 0.0;
    return ok ? std::string() : "got '" + s + "'; allowed: " + allowed;
  };
  return sub->add_option(name, value, help)->check(CLI::Validator(check, "", ""))->type_name(type);
}

CLI::Option* CommandLine::add_order(CLI::App* sub, const std::string& name, int& value, const std::string& help) {
  allowed_[name] = "1 or 2";
  auto check = [](std::string& s) -> std::string {
    return s == "1" || s == "2" ? std::string() : "got '" + s + "'; allowed: 1 or 2";
  };
  return sub->add_option(name, value, help)->check(CLI::Validator(check, "", ""))->type_name("1|2");
}

CLI::Option* CommandLine::add_choice(CLI::App* sub, const std::string& name, std::string& value,
                                     const std::string& help, const std::vector<std::string>& choices) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  allowed_[name] = "one of " + list;
  auto check = [choices, list](std::string& s) -> std::string {
    for (const auto& c : choices) {
      if (s == c) return {};
    }
    return "got '" + s + "'; allowed: one of " + list;
  };
  std::string type;
  for (const auto& c : choices) type += (type.empty() ? "" : "|") + c;
  return sub->add_option(name, value, help)->check(CLI::Validator(check, "", ""))->type_name(type);
}

CLI::Option* CommandLine::add_pair(CLI::App* sub, const std::string& name, std::string& value, const std::string& help,
                                   const std::string& what) {
  allowed_[name] = what;
  auto check = [what](std::string& s) -> std::string {
    const auto comma = s.find(',');
    double a = 0.0, b = 0.0;
    const bool ok = comma != std::string::npos && parse_finite(s.substr(0, comma), a) &&
                    parse_finite(s.substr(comma + 1), b) && a >= 0.0;
    return ok ? std::string() : "got '" + s + "'; allowed: " + what;
  };
  return sub->add_option(name, value, help)->check(CLI::Validator(check, "", ""))->type_name("T,V");
}

void CommandLine::add_plant_options(CLI::App* sub) {
  add_order(sub, "--plant-order", plant_order_,
            "plant: 1 = K/(T s + 1), 2 = K/(T^2 s^2 + 2 D T s + 1) (required unless --integrating)");
  add_number(sub, "--K", k_, "plant gain K", Range::kAny)->required();
  add_number(sub, "--T", t_, "plant time constant T, s (required unless --integrating)", Range::kPositive);
  add_number(sub, "--D", d_, "plant damping D (plant order 2 only; default 1)", Range::kNonNegative);
  sub->add_flag("--integrating", integrating_, "the plant is K/s (an IPDT with --delay): no --plant-order, --T, --D");
  add_number(sub, "--delay", delay_, "dead time of the plant, s (default 0)", Range::kNonNegative);
}

PlantSpec CommandLine::plant_of(const CLI::App* sub) const {
  PlantSpec p;
  p.gain = k_;
  if (integrating_) {
    for (const char* name : {"--plant-order", "--T", "--D"}) {
      if (sub->count(name) != 0) {
        throw UsageError(name, "the integrating plant K/s has none; allowed: --integrating with --K only");
      }
    }
    p.integrating = true;
    return p;
  }
  if (sub->count("--plant-order") == 0) throw UsageError("--plant-order", "missing (required); allowed: 1 or 2");
  if (sub->count("--T") == 0) throw UsageError("--T", "missing (required); allowed: a finite number > 0");
  if (plant_order_ == 1 && sub->count("--D") != 0) {
    throw UsageError("--D", "the damping applies to --plant-order 2 only; allowed: no --D with --plant-order 1");
  }
  p.order = plant_order_;
  p.time_constant_s = t_;
  p.damping = d_;
  return p;
}

void CommandLine::add_design_options(CLI::App* sub) {
  add_order(sub, "--order", order_, "order of the ADRC model y^(n) = f + b0 u")->required();
  add_number(sub, "--tsettle", tsettle_, "desired 2 % settling time of the closed loop, s", Range::kPositive)->required();
  add_number(sub, "--g", g_, "observer factor: observer poles g times faster than the loop", Range::kPositive)
      ->required();
  add_number(sub, "--b0", b0_, "input gain b0 of the model", Range::kNonZero)->required();
}

CommandLine::CommandLine()
    : app_("adrc: linear ADRC by bandwidth tuning, its PIDF equivalent, and closed-loop simulation with the "
           "runtime controllers of the adrc library (docs/theory.md, docs/controllers.md)",
           "adrc") {
  app_.set_version_flag("--version", std::string(ADRC_VERSION_STRING));
  app_.require_subcommand(1, 1);

  tune_ = app_.add_subcommand("tune", "print the ADRC gains, the PIDF equivalent, the discrete observer and the Q15 "
                                      "coefficients of a design");
  add_design_options(tune_);
  add_number(tune_, "--h", h_, "sample period, s: adds the discrete observer", Range::kPositive);
  auto* ys = add_number(tune_, "--y-scale", y_scale_, "Q15 full scale of y and r (needs --u-scale and --h)",
                        Range::kPositive);
  auto* us = add_number(tune_, "--u-scale", u_scale_, "Q15 full scale of u (needs --y-scale and --h)", Range::kPositive);
  ys->needs(us);
  us->needs(ys);
  ys->needs(tune_->get_option("--h"));
  us->needs(tune_->get_option("--h"));
  add_number(tune_, "--umin", umin_, "lower command limit, units of u (Q15 design and --emit cpp)", Range::kAny);
  add_number(tune_, "--umax", umax_, "upper command limit, units of u (Q15 design and --emit cpp)", Range::kAny);
  auto* json = tune_->add_flag("--json", json_, "print one JSON object instead of text");
  auto* emit = add_choice(tune_, "--emit", emit_,
                          "cpp: print a constexpr C++ configuration for firmware; c: write NAME.h and NAME.cpp, "
                          "coefficient sets for the C API made at build time (needs --h and --name)",
                          {"cpp", "c"});
  json->excludes(emit);
  emit->excludes(json);
  auto* c_name = tune_->add_option("--name", c_name_, "--emit c: the files' name and the prefix of their C functions")
                     ->type_name("NAME")
                     ->needs(emit);
  tune_->add_option("--out-dir", out_dir_, "--emit c: the directory to write NAME.h and NAME.cpp into (default .)")
      ->type_name("DIR")
      ->needs(c_name);

  sim_ = app_.add_subcommand("sim", "simulate a step response tick by tick with a runtime controller; prints CSV "
                                    "k,t,r,y,u (semantics of tests/golden/README.md)");
  add_design_options(sim_);
  add_number(sim_, "--h", h_, "sample period (tick), s", Range::kPositive)->required();
  add_plant_options(sim_);
  add_number(sim_, "--r", r_, "reference step, applied from t = 0", Range::kAny)->required();
  add_number(sim_, "--duration", duration_, "simulated time, s: ticks k = 0 .. round(duration / h)", Range::kPositive)
      ->required();
  add_number(sim_, "--umin", umin_, "lower command limit, units of u (default: none)", Range::kAny);
  add_number(sim_, "--umax", umax_, "upper command limit, units of u (default: none)", Range::kAny);
  add_number(sim_, "--u-ff", u_ff_,
             "constant feed-forward added to the command from t = 0, units of u (adrc, pidf, pidf-exact; default: none)",
             Range::kAny);
  add_choice(sim_, "--controller", controller_,
             "adrc (adrc::Adrc), pidf (adrc::Pidf, the PIDF equivalent), pidf-exact (adrc::PidfExact, the exact "
             "discrete equivalent of the discrete ADRC), suggested (the paper's comparison "
             "PI/PID, ZOH-discretised, double only, no anti-windup)",
             {"adrc", "pidf", "pidf-exact", "suggested"})
      ->required();
  add_choice(sim_, "--arith", arith_,
             "double or float (adrc::Adrc<T, N>, adrc::Pidf<T, N>), q15 (adrc::Q15Adrc<N>, adrc::Q15Pidf<N>)",
             {"double", "float", "q15"})
      ->required();
  add_number(sim_, "--y-scale", y_scale_,
             "Q15 full scale of y and r (q15 only; default: 2 x the largest |y| or |r| of the double run)",
             Range::kPositive);
  add_number(sim_, "--u-scale", u_scale_,
             "Q15 full scale of u (q15 only; default: 2 x the largest |u| of the double run, at least the limits)",
             Range::kPositive);
  allowed_["--output"] = "a file name, or - for stdout";
  sim_->add_option("-o,--output", output_, "write the CSV to this file instead of stdout")->type_name("FILE");
  auto* sim_json = sim_->add_flag("--json", json_,
                                  "print the step's figures as one JSON object (overshoot, 2 % settling time, IAE, "
                                  "peak command; with --load-step the load IAE) instead of the CSV (-o still writes it)");
  allowed_["--plot"] = "a file name ending in .png";
  sim_->add_option("--plot", plot_, "draw y, r and u against time into this PNG (/usr/bin/python3 with matplotlib)")
      ->type_name("FILE.png");
  (void)sim_json;
  sim_->add_flag("--against-double", against_double_,
                 "also run the same controller in double on the same plant and print, on stderr, max |y - y_double| "
                 "and max |u - u_double| (absolute, per |r|, and in LSB for q15)");
  auto* noise = add_number(sim_, "--noise", noise_,
                           "measurement noise: standard deviation of the Gaussian noise added to the y the controller "
                           "sees, units of y (adds the CSV column y_measured)",
                           Range::kNonNegative);
  allowed_["--seed"] = "an integer >= 0";
  sim_->add_option("--seed", seed_, "seed of the noise (default 1)")->type_name("N")->needs(noise);
  add_pair(sim_, "--load-step", load_step_, "load disturbance V added to the plant input from time T, s",
           "T,V: a time >= 0 s and a finite value, separated by a comma");
  add_number(sim_, "--rate", rate_, "rate limit of the command, units of u per second (adrc, pidf, pidf-exact)",
             Range::kPositive);
  add_delay_compensation(sim_);
  add_pair(sim_, "--manual-until", manual_until_,
           "manual mode until time T with command U, then automatic (adrc, pidf, pidf-exact)",
           "T,U: a time >= 0 s and a finite command, separated by a comma");

  add_pil_subcommand();

  check_ = app_.add_subcommand("check", "the margins of a design at sample period h on a plant model with dead time "
                                        "and computation latency (docs/tuning.md)");
  add_design_options(check_);
  add_number(check_, "--h", h_, "sample period (tick), s", Range::kPositive)->required();
  add_plant_options(check_);
  allowed_["--latency"] = "0 or 1";
  check_->add_option("--latency", latency_, "samples of computation delay: 0 or 1 (default 0)")
      ->check(CLI::Validator(
          [](std::string& v) { return v == "0" || v == "1" ? std::string() : "got '" + v + "'; allowed: 0 or 1"; }, "",
          ""))
      ->type_name("0|1");
  add_choice(check_, "--controller", controller_,
             "adrc (adrc::Adrc), pidf (adrc::Pidf), pidf-exact (adrc::PidfExact); default adrc",
             {"adrc", "pidf", "pidf-exact"});
  add_delay_compensation(check_);
  check_->add_flag("--json", json_, "print one JSON object instead of text");
  check_->add_option("--plot", plot_,
                     "draw the Bode diagram with the margins, the Nyquist curve with the Ms circle and the gang of four "
                     "into this PNG (/usr/bin/python3 with matplotlib)")
      ->type_name("FILE.png");

  identify_ = app_.add_subcommand("identify", "fit FOPDT, SOPDT or IPDT (with a baseline drift if the data has one) to "
                                              "a step or bump test (CSV t,u,y), say whether the record can carry it, and "
                                              "suggest a design with its margins (docs/tuning.md)");
  allowed_["--csv"] = "a readable CSV file with the header t,u,y";
  identify_->add_option("--csv", csv_, "the test: CSV with a header line and columns t, u, y")
      ->required()
      ->type_name("FILE");
  add_choice(identify_, "--model", model_,
             "auto (default: the lowest BIC), fopdt K e^(-sL)/(T1 s+1), sopdt K e^(-sL)/((T1 s+1)(T2 s+1)), ipdt K e^(-sL)/s",
             {"auto", "fopdt", "sopdt", "ipdt"});
  add_number(identify_, "--ms-max", ms_max_, "largest peak sensitivity Ms of the suggestion on the model (default 1.6)",
             Range::kPositive);
  add_number(identify_, "--u-peak", u_peak_,
             "largest command peak on a unit reference step, times the steady command (default 5)", Range::kPositive);
  add_choice(identify_, "--compare", compare_, "also design SIMC from the same model and compare both on it", {"simc"});
  allowed_["--plot"] = "a file name ending in .png";
  identify_->add_option("--plot", plot_, "draw the data, the fitted response and the residuals into this PNG")
      ->type_name("FILE.png");
  identify_->add_flag("--json", json_, "print one JSON object instead of text");
}

TuneArgs CommandLine::tune_args() const {
  TuneArgs a;
  a.request.design = {order_, adrc::Seconds{tsettle_}, adrc::ObserverFactor{g_}, adrc::InputGain{b0_}};
  if (tune_->count("--h") != 0) a.request.sample_period_s = h_;
  if (tune_->count("--y-scale") != 0)
    a.request.scaling = Q15Scaling{adrc::YFullScale{y_scale_}, adrc::UFullScale{u_scale_}};
  if (tune_->count("--umin") != 0) a.request.limits.u_min = umin_;
  if (tune_->count("--umax") != 0) a.request.limits.u_max = umax_;
  a.json = json_;
  a.emit = emit_;
  a.c_name = c_name_;
  a.out_dir = out_dir_;
  if (a.emit == "c" && a.c_name.empty()) throw UsageError("--name", "required with --emit c (the files' name)");
  check(a.request);
  return a;
}

SimArgs CommandLine::sim_args() const {
  SimArgs a;
  a.spec = run_spec_of(sim_, &a.plant);
  const RunSpec& s = a.spec;
  a.output = output_;
  a.json = json_;
  a.plot = plot_;
  check_plot_name(plot_);
  a.against_double = against_double_;
  if (against_double_ && s.controller == ControllerKind::kSuggested) {
    throw UsageError("--against-double", "the suggested controller runs in double only; allowed: --controller adrc, pidf or pidf-exact");
  }
  return a;
}

RunSpec CommandLine::run_spec_of(const CLI::App* sub, PlantSpec* plant) const {
  RunSpec s;
  s.design = {order_, adrc::Seconds{tsettle_}, adrc::ObserverFactor{g_}, adrc::InputGain{b0_}};
  s.sample_period_s = h_;
  *plant = plant_of(sub);
  s.plant = make_plant(*plant);
  s.r = r_;
  s.duration_s = duration_;
  if (duration_ / h_ > kMaxTicks) {
    throw UsageError("--duration", "too long; allowed: duration / h <= " + format_number(kMaxTicks) + " ticks");
  }
  if (sub->count("--umin") != 0) s.u_min = umin_;
  if (sub->count("--umax") != 0) s.u_max = umax_;
  if (sub->count("--u-ff") != 0) s.u_ff = u_ff_;
  s.controller = controller_ == "adrc" ? ControllerKind::kAdrc
                 : controller_ == "pidf" ? ControllerKind::kPidf
                 : controller_ == "pidf-exact" ? ControllerKind::kPidfExact
                                               : ControllerKind::kSuggested;
  s.arithmetic = arith_ == "double" ? Arithmetic::kDouble : arith_ == "float" ? Arithmetic::kFloat : Arithmetic::kQ15;
  for (const char* name : {"--y-scale", "--u-scale"}) {
    if (sub->count(name) != 0 && s.arithmetic != Arithmetic::kQ15) {
      throw UsageError(name, "a Q15 full scale, but the run is not Q15; allowed: only with --arith q15");
    }
  }
  if (sub->count("--y-scale") != 0) s.y_full_scale = y_scale_;
  if (sub->count("--u-scale") != 0) s.u_full_scale = u_scale_;
  if (sub->count("--delay") != 0) s.delay_s = delay_;
  if (sub->count("--noise") != 0) {
    s.noise_sigma = noise_;
    s.seed = seed_;
  }
  if (sub->count("--load-step") != 0) s.load_step = split_pair(load_step_);
  if (sub->count("--rate") != 0) s.rate_per_s = rate_;
  if (sub->count("--manual-until") != 0) s.manual_until = split_pair(manual_until_);
  if (s.controller == ControllerKind::kSuggested) {
    for (const char* name : {"--rate", "--manual-until"}) {
      if (sub->count(name) != 0) {
        throw UsageError(name, "the suggested controller has no limits or manual mode; allowed: --controller adrc, pidf or pidf-exact");
      }
    }
  }
  if (s.delay_s / h_ > 1e6) throw UsageError("--delay", "longer than 1e6 ticks; allowed: delay / h <= 1e6");
  if (sub == sim_) s.delay_compensation = delay_compensation_of(sub, s.controller, s.arithmetic, s.delay_s, 0);
  return s;
}

void CommandLine::add_delay_compensation(CLI::App* sub) {
  allowed_["--delay-compensation"] = "0 .. 4096 samples (Q15: 0 .. 255), or auto";
  sub->add_option("--delay-compensation", delay_compensation_,
                  "the delay-aware ADRC (adrc::DelayAwareAdrc, Q15DelayAwareAdrc): its observer is driven by the "
                  "command of N samples ago; auto: the whole samples of --delay (plus --latency); adrc only, default 0")
      ->check(CLI::Validator(
          [](std::string& v) {
            if (v == "auto") return std::string();
            char* end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            return !v.empty() && *end == '\0' && n >= 0 && n <= max_delay_compensation(Arithmetic::kDouble)
                       ? std::string()
                       : "got '" + v + "'; allowed: 0 .. 4096 samples (Q15: 0 .. 255), or auto";
          },
          "", ""))
      ->type_name("N|auto");
}

int CommandLine::delay_compensation_of(const CLI::App* sub, ControllerKind controller, Arithmetic arithmetic,
                                       double delay_s, int latency) const {
  if (sub->count("--delay-compensation") == 0) return 0;
  const int d = delay_compensation_ == "auto"
                    ? adrc::delay_samples_for(adrc::Seconds{delay_s}, adrc::Seconds{h_}, latency)
                    : std::atoi(delay_compensation_.c_str());
  if (d < 0) {  // delay_samples_for(): beyond 4096 samples
    throw UsageError("--delay-compensation", "auto gives more than " + std::to_string(max_delay_compensation(arithmetic)) +
                                                 " samples; allowed: 0 .. " +
                                                 std::to_string(max_delay_compensation(arithmetic)) + " samples");
  }
  check_delay_compensation(d, controller, arithmetic);
  return d;
}

CheckArgs CommandLine::check_args() const {
  CheckArgs a;
  CheckRequest& r = a.request;
  r.design = {order_, adrc::Seconds{tsettle_}, adrc::ObserverFactor{g_}, adrc::InputGain{b0_}};
  r.sample_period_s = h_;
  r.plant = plant_of(check_);
  r.delay_s = check_->count("--delay") != 0 ? delay_ : 0.0;
  r.latency = check_->count("--latency") != 0 ? latency_ : 0;
  r.controller = controller_ == "pidf" ? ControllerKind::kPidf
                 : controller_ == "pidf-exact" ? ControllerKind::kPidfExact
                                               : ControllerKind::kAdrc;
  r.delay_compensation = delay_compensation_of(check_, r.controller, Arithmetic::kDouble, r.delay_s, r.latency);
  a.json = json_;
  a.plot = plot_;
  check_plot_name(plot_);
  return a;
}

IdentifyArgs CommandLine::identify_args() const {
  IdentifyArgs a;
  a.csv = csv_;
  if (model_ == "fopdt") a.options.model = ModelKind::kFopdt;
  if (model_ == "sopdt") a.options.model = ModelKind::kSopdt;
  if (model_ == "ipdt") a.options.model = ModelKind::kIpdt;
  if (identify_->count("--ms-max") != 0) a.options.targets.ms_max = ms_max_;
  if (identify_->count("--u-peak") != 0) a.options.targets.u_peak_max = u_peak_;
  a.options.compare_simc = compare_ == "simc";
  a.json = json_;
  a.plot = plot_;
  check_plot_name(plot_);
  return a;
}

void CommandLine::check_plot_name(const std::string& name) {
  if (name.empty()) return;
  if (name.size() < 5 || name.substr(name.size() - 4) != ".png") {
    throw UsageError("--plot", "got '" + name + "'; allowed: a file name ending in .png");
  }
}

std::string CommandLine::selected_name() const {
  if (tune_->parsed()) return "adrc tune";
  if (sim_->parsed()) return "adrc sim";
  if (check_->parsed()) return "adrc check";
  if (identify_->parsed()) return "adrc identify";
  if (pil_selected()) return "adrc pil";
  return "adrc";
}

std::string CommandLine::allowed_for(const std::string& name) const {
  const auto it = allowed_.find(name);
  return it == allowed_.end() ? std::string() : "; allowed: " + it->second;
}

std::string CommandLine::describe(const CLI::ParseError& e) const {
  const std::string what = one_line(e.what());
  const std::string help = "'" + selected_name() + " --help'";
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    // CLI11 lists the extra arguments last first; name an option among them if there is one.
    std::istringstream args(after(what, "expected: "));
    std::string name, token;
    while (args >> token) {
      if (name.empty() || (token[0] == '-' && name[0] != '-')) name = token;
    }
    return (name.empty() ? what : name + ": unknown option or argument") + "; allowed: the options listed by " + help;
  }
  if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
    if (what.rfind("A subcommand", 0) == 0 || what.rfind("Requires", 0) == 0) {
      return "a subcommand is required; allowed: tune, sim, check, identify, pil (see 'adrc --help')";
    }
    const std::string name = what.substr(0, what.find(' '));
    return name + ": missing (required)" + allowed_for(name);
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr) {
    const std::string name = what.substr(0, what.find(':'));
    if (what.find("At Most") != std::string::npos) return name + ": given more than once; allowed: once";
    if (what.find("missing") != std::string::npos) return name + ": missing value" + allowed_for(name);
    return what;
  }
  if (dynamic_cast<const CLI::ConversionError*>(&e) != nullptr) {
    const std::string rest = after(what, "Could not convert: ");
    const std::string name = rest.substr(0, rest.find(' '));
    if (!name.empty()) return name + ": not a valid value (" + rest + ")" + allowed_for(name);
    return what;
  }
  if (dynamic_cast<const CLI::RequiresError*>(&e) != nullptr) {
    const std::string name = what.substr(0, what.find(' '));
    return name + ": given without " + after(what, " requires ") + "; allowed: only together with " +
           after(what, " requires ");
  }
  if (dynamic_cast<const CLI::ExcludesError*>(&e) != nullptr) {
    const std::string name = what.substr(0, what.find(' '));
    return name + ": cannot be combined with " + after(what, " excludes ") + "; allowed: one of the two";
  }
  if (dynamic_cast<const CLI::ValidationError*>(&e) != nullptr) return what;  // "--name: got 'x'; allowed: ..."
  return what + "; see " + help;
}

// ---- adrc pil (docs/pil.md): adrc sim's design, plant and run options (the
// same names, checks and RunSpec: run_spec_of) and the link's --------------
void CommandLine::add_pil_subcommand() {
  pil_ = app_.add_subcommand("pil", "processor in the loop: the closed loop of adrc sim with the controller on a target "
                                    "(QEMU running the PIL image, or a board on a serial port); prints adrc sim's CSV "
                                    "plus the target's ticks per step, or a summary with --json (docs/pil.md)");
  CLI::App* sub = pil_;
  add_design_options(sub);
  add_number(sub, "--h", h_, "sample period (tick), s", Range::kPositive)->required();
  add_plant_options(sub);
  add_number(sub, "--r", r_, "reference step, applied from t = 0", Range::kAny)->required();
  add_number(sub, "--duration", duration_, "simulated time, s: ticks k = 0 .. round(duration / h)", Range::kPositive)
      ->required();
  add_number(sub, "--umin", umin_, "lower command limit, units of u (default: none)", Range::kAny);
  add_number(sub, "--umax", umax_, "upper command limit, units of u (default: none)", Range::kAny);
  add_number(sub, "--u-ff", u_ff_, "constant feed-forward added to the command from t = 0, units of u", Range::kAny);
  add_number(sub, "--rate", rate_, "rate limit of the command, units of u per second", Range::kPositive);
  add_choice(sub, "--controller", controller_,
             "adrc (adrc::Adrc / Q15Adrc; the default), pidf (adrc::Pidf / Q15Pidf), pidf-exact (adrc::PidfExact / "
             "Q15PidfExact)",
             {"adrc", "pidf", "pidf-exact"});
  add_choice(sub, "--arith", arith_, "float or q15 (the Q15 precision the design needs)", {"float", "q15"})->required();
  add_number(sub, "--y-scale", y_scale_, "Q15 full scale of y and r (q15 only; default as adrc sim)", Range::kPositive);
  add_number(sub, "--u-scale", u_scale_, "Q15 full scale of u (q15 only; default as adrc sim)", Range::kPositive);
  auto* noise = add_number(sub, "--noise", noise_, "measurement noise (standard deviation), units of y",
                           Range::kNonNegative);
  allowed_["--seed"] = "an integer >= 0";
  sub->add_option("--seed", seed_, "seed of the noise (default 1)")->type_name("N")->needs(noise);
  add_pair(sub, "--load-step", load_step_, "load disturbance V added to the plant input from time T, s",
           "T,V: a time >= 0 s and a finite value, separated by a comma");
  add_pair(sub, "--manual-until", manual_until_, "manual mode until time T with command U, then automatic",
           "T,U: a time >= 0 s and a finite command, separated by a comma");
  allowed_["--output"] = "a file name, or - for stdout";
  sub->add_option("-o,--output", output_, "write the CSV to this file instead of stdout")->type_name("FILE");
  sub->add_flag("--json", json_,
                "print a summary as one JSON object (core, ticks, frames resent, CRC errors, the largest differences "
                "from adrc sim in process, instructions per step) instead of the CSV (-o still writes it)");

  auto* target = add_choice(sub, "--target", pil_target_,
                            "run the PIL image of this preset's build under QEMU (-icount shift=0) on a pseudo-terminal",
                            {"m4f", "m0plus", "m3", "m7", "m33", "rv32"});
  allowed_["--image"] = "a PIL image (.elf)";
  sub->add_option("--image", pil_image_,
                  "the image for --target (default: build/<preset>/pil/adrc_pil_<board>.elf found above "
                  "this program or in the working directory)")
      ->type_name("FILE.elf")
      ->needs(target);
  allowed_["--qemu-dir"] = "a directory";
  sub->add_option("--qemu-dir", pil_qemu_dir_, "where qemu-system-arm / -riscv32 are (default: PATH)")
      ->type_name("DIR")
      ->needs(target);
  allowed_["--port"] = "a serial device, e.g. /dev/ttyACM0";
  auto* port = sub->add_option("--port", pil_port_, "talk to a board flashed with the PIL image on this serial port")
                   ->type_name("TTY");
  allowed_["--baud"] = "9600 ... 1000000 (default 115200)";
  sub->add_option("--baud", pil_baud_, "baud rate of --port (default 115200, the images' rate)")
      ->type_name("N")
      ->needs(port);
  target->excludes(port);
  port->excludes(target);
  allowed_["--corrupt-every"] = "an integer >= 0 (0: never)";
  sub->add_option("--corrupt-every", pil_corrupt_every_,
                  "damage every Nth frame sent or received here (one bit flipped: its CRC fails)")
      ->type_name("N");
  allowed_["--drop-every"] = "an integer >= 0 (0: never)";
  sub->add_option("--drop-every", pil_drop_every_, "drop every Nth frame sent or received here")->type_name("N");
  add_number(sub, "--resend-timeout", pil_resend_timeout_,
             "resend a request when its reply has not come within this time, s (default 0.05)", Range::kPositive);
  add_number(sub, "--link-timeout", pil_link_timeout_,
             "end the run with an error when no valid frame comes for this time, s (default 5)", Range::kPositive);
  add_choice(sub, "--foreign", pil_foreign_,
             "after installing the set, send a foreign one (wrong library version, wrong size, an unknown "
             "controller, or an extended-precision Q15 set for the standard-precision controller), report the "
             "target's refusal in the summary, then run",
             {"version", "size", "controller", "precision"});
  allowed_["--set-out"] = "a file name";
  sub->add_option("--set-out", pil_set_out_,
                  "write the set frame's payload (the header and the set's bytes, docs/pil.md) to this file and exit "
                  "without a target: for a host of one's own")
      ->type_name("FILE")
      ->excludes(target)
      ->excludes(port);
}

PilArgs CommandLine::pil_args() const {
  PilArgs a;
  PilOptions& o = a.options;
  o.spec = run_spec_of(pil_, &a.plant);
  if (pil_->count("--controller") == 0) o.spec.controller = ControllerKind::kAdrc;
  o.set_out = pil_set_out_;
  if (pil_->count("--target") == 0 && pil_->count("--port") == 0 && o.set_out.empty()) {
    throw UsageError("--target/--port", "missing (required); allowed: --target PRESET (QEMU) or --port TTY (a board)");
  }
  o.target = pil_target_;
  o.image = pil_image_;
  o.port = pil_port_;
  o.baud = pil_baud_;
  o.qemu_dir = pil_qemu_dir_;
  o.faults.corrupt_every = pil_corrupt_every_;
  o.faults.drop_every = pil_drop_every_;
  if (pil_corrupt_every_ == 1 || pil_drop_every_ == 1) {
    throw UsageError(pil_corrupt_every_ == 1 ? "--corrupt-every" : "--drop-every",
                     "1 damages every frame, so none gets through; allowed: 0 (never) or N >= 2");
  }
  o.resend_timeout_s = pil_resend_timeout_;
  o.link_timeout_s = pil_link_timeout_;
  if (!(pil_link_timeout_ > pil_resend_timeout_)) {
    throw UsageError("--link-timeout", "not above --resend-timeout; allowed: a link timeout longer than the resend timeout");
  }
  o.foreign = pil_foreign_;
  a.output = output_;
  a.json = json_;
  return a;
}

}  // namespace adrc::tools::cli
