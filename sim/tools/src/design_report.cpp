// `adrc tune` output: text, JSON and C++ from the core's design functions.
#include "adrc_tools/design_report.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "adrc_tools/usage_error.hpp"
#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"

namespace adrc::tools {
namespace {

using Json = nlohmann::ordered_json;
using CoefficientList = std::vector<std::pair<const char*, Coefficient>>;

template <int N>
CoefficientList coefficients_of(const Q15AdrcCoefficients<N>& c) {
  if constexpr (N == 1) {
    return {{"c1", c.c1}, {"l1", c.l1}, {"lw", c.lw}, {"kr", c.kr}};
  } else {
    return {{"a12", c.a12}, {"c2", c.c2}, {"l1", c.l1}, {"l2", c.l2},
            {"lw", c.lw},   {"kr", c.kr}, {"kv", c.kv}};
  }
}

template <int N>
CoefficientList coefficients_of(const Q15PidfCoefficients<N>& c) {
  if constexpr (N == 1) {
    return {{"fb", c.fb}, {"ki_h", c.ki_h}, {"kpb", c.kpb}, {"kp", c.kp}, {"track", c.track}};
  } else {
    return {{"fb", c.fb},     {"a01", c.a01}, {"a11m1", c.a11m1}, {"b1", c.b1},    {"ki_h", c.ki_h},
            {"kpb", c.kpb},   {"kp", c.kp},   {"kv", c.kv},       {"track", c.track}};
  }
}

/// The Q15 designs of both controllers, as lists (order-independent).
struct Q15Tables {
  Status adrc_status = Status::kOk, pidf_status = Status::kOk;
  CoefficientList adrc, pidf;
  int sigma_exp_adrc = 0, command_exp_adrc = 0, sigma_exp_pidf = 0, command_exp = 0, error_shift = 0;
  bool extended_adrc = false, extended_pidf = false;  ///< the sets need Q15Precision::kExtended
};

template <int N>
Q15Tables q15_tables_for(const TuneRequest& r) {
  Q15Tables t;
  const auto a = design_q15_adrc<N>(r.design, adrc::Seconds{*r.sample_period_s}, *r.scaling, r.limits);
  const auto p = design_q15_pidf<N>(r.design, adrc::Seconds{*r.sample_period_s}, *r.scaling, r.limits);
  t.adrc_status = a.status;
  t.pidf_status = p.status;
  t.adrc = coefficients_of<N>(a.coefficients);
  t.pidf = coefficients_of<N>(p.coefficients);
  if constexpr (N == 2) {
    t.sigma_exp_adrc = a.coefficients.sigma_exp;
    t.sigma_exp_pidf = p.coefficients.sigma_exp;
  }
  t.extended_adrc = a.coefficients.precision == Q15Precision::kExtended;
  t.extended_pidf = p.coefficients.precision == Q15Precision::kExtended;
  t.command_exp_adrc = a.coefficients.command_exp;
  t.command_exp = p.coefficients.command_exp;
  t.error_shift = p.coefficients.error_shift;
  return t;
}

Q15Tables q15_tables(const TuneRequest& r) {
  return r.design.order == 1 ? q15_tables_for<1>(r) : q15_tables_for<2>(r);
}

std::vector<double> observer_gains(const std::array<double, 3>& l, int order) {
  return {l.begin(), l.begin() + order + 1};
}

std::string list_text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_significant(v[i], 6);
  return s + "]";
}

std::string coefficient_text(const Coefficient& c) {
  return std::to_string(c.mantissa) + " / 2^" + std::to_string(c.shift) + " = " + format_significant(c.value(), 6);
}

Json coefficient_json(const CoefficientList& list) {
  Json j = Json::object();
  for (const auto& [name, c] : list) j[name] = {{"mantissa", c.mantissa}, {"shift", c.shift}, {"value", c.value()}};
  return j;
}

/// A C++ double literal ("1.0", "0.001", "2.5e-05").
std::string cpp_double(double x) {
  std::string s = format_number(x);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

bool has_limits(const OutputLimits<double>& l) { return std::isfinite(l.u_min) || std::isfinite(l.u_max); }

std::string limit_literal(double x, bool as_float) {
  if (!std::isfinite(x)) {
    const char* type = as_float ? "float" : "double";
    return std::string(x < 0 ? "-" : "") + "std::numeric_limits<" + type + ">::infinity()";
  }
  return cpp_double(x) + (as_float ? "f" : "");
}

/// The C++ initialisers of a design, of limits (float or double) and of Q15
/// full scales, as the emitted sources write them.
std::string design_initializer(const AdrcDesign& d) {
  return "{" + std::to_string(d.order) + ", adrc::Seconds{" + cpp_double(d.settling_time_s) + "}, adrc::ObserverFactor{" +
         cpp_double(d.observer_factor) + "}, adrc::InputGain{" + cpp_double(d.b0) + "}}";
}
std::string limits_initializer(const OutputLimits<double>& l, bool as_float) {
  return "{" + limit_literal(l.u_min, as_float) + ", " + limit_literal(l.u_max, as_float) + "}";
}
std::string scaling_initializer(const Q15Scaling& s) {
  return "{adrc::YFullScale{" + cpp_double(s.y_full_scale) + "}, adrc::UFullScale{" + cpp_double(s.u_full_scale) + "}}";
}

}  // namespace

void check(const TuneRequest& r) {
  Status status = validate(r.design);
  if (status == Status::kOk && r.sample_period_s) status = validate(r.design, adrc::Seconds{*r.sample_period_s});
  if (status != Status::kOk) throw design_error(status, r.design);
  if (validate(r.limits) != Status::kOk) throw UsageError("--umin/--umax", "umin is not below umax; allowed: limits with umin < umax");
  if (!r.scaling) return;
  if (!r.sample_period_s) throw UsageError("--h", "required with --y-scale/--u-scale (the Q15 coefficients are discrete)");
  const Q15Tables t = q15_tables(r);
  if (t.adrc_status != Status::kOk) {
    throw q15_error(t.adrc_status, "ADRC", r.scaling->y_full_scale, r.scaling->u_full_scale);
  }
  if (t.pidf_status != Status::kOk) {
    throw q15_error(t.pidf_status, "PIDF", r.scaling->y_full_scale, r.scaling->u_full_scale);
  }
}

Json tune_json(const TuneRequest& r) {
  const AdrcDesign& d = r.design;
  const AdrcGains g = adrc_gains(d);
  const PidfGains p = pidf_equivalent(d);
  Json j;
  j["order"] = d.order;
  j["tsettle"] = d.settling_time_s;
  j["g"] = d.observer_factor;
  j["b0"] = d.b0;
  j["KP"] = g.k_p;
  j["KD"] = g.k_d;
  j["wc"] = g.wc_rad_s;
  j["wo"] = g.wo_rad_s;
  j["L"] = observer_gains(g.observer_gains, d.order);
  j["pidf"] = {{"kp", p.kp}, {"ki", p.ki}, {"kd", p.kd}, {"Tf", p.tf_s}, {"d", nullptr}, {"b", p.b}};
  if (d.order == 2) j["pidf"]["d"] = p.d;
  if (d.order == 1) {
    const ReferencePathGains e = exact_reference_path(d);
    j["exact_reference"] = {{"kpr", e.kpr}, {"kdr", e.kdr}};
  }
  j["max_h"] = max_sample_period_s(d);
  j["max_h_by_family"] = {
      {"adrc", max_sample_period_s(d, Family::kAdrc)},
      {"pidf", max_sample_period_s(d, Family::kPidf)},
      {"pidf_exact", max_sample_period_s(d, Family::kPidfExact)},
      {"adrc_latency_1", max_sample_period_s(d, Family::kAdrc, Latency::kOneSample)},
      {"pidf_latency_1", max_sample_period_s(d, Family::kPidf, Latency::kOneSample)}};
  if (r.sample_period_s) {
    const DiscreteObserver o = discrete_observer(d, *r.sample_period_s);
    j["discrete"] = {{"h", o.sample_period_s}, {"beta", o.beta}, {"L", observer_gains(o.observer_gains, d.order)}};
  }
  if (has_limits(r.limits)) {
    j["limits"] = {{"umin", std::isfinite(r.limits.u_min) ? Json(r.limits.u_min) : Json(nullptr)},
                   {"umax", std::isfinite(r.limits.u_max) ? Json(r.limits.u_max) : Json(nullptr)}};
  }
  if (r.scaling && r.sample_period_s) {
    const Q15Tables t = q15_tables(r);
    Json q;
    q["y_scale"] = r.scaling->y_full_scale;
    q["u_scale"] = r.scaling->u_full_scale;
    q["adrc"] = coefficient_json(t.adrc);
    if (d.order == 2) q["adrc"]["sigma_exp"] = t.sigma_exp_adrc;
    q["adrc"]["precision"] = t.extended_adrc ? "extended" : "standard";
    q["adrc"]["command_exp"] = t.command_exp_adrc;
    q["pidf"] = coefficient_json(t.pidf);
    if (d.order == 2) q["pidf"]["sigma_exp"] = t.sigma_exp_pidf;
    q["pidf"]["command_exp"] = t.command_exp;
    q["pidf"]["error_shift"] = t.error_shift;
    q["pidf"]["precision"] = t.extended_pidf ? "extended" : "standard";
    j["q15"] = q;
  }
  return j;
}

std::string tune_text(const TuneRequest& r) {
  const AdrcDesign& d = r.design;
  const AdrcGains g = adrc_gains(d);
  const PidfGains p = pidf_equivalent(d);
  std::ostringstream o;
  o << "ADRC order " << d.order << " (model y" << (d.order == 1 ? "'" : "''") << " = f + b0 u): Tset = "
    << format_number(d.settling_time_s) << " s, g = " << format_number(d.observer_factor)
    << ", b0 = " << format_number(d.b0) << "\n";
  o << "  KP = " << format_significant(g.k_p, 6) << (d.order == 1 ? " 1/s" : " 1/s^2") << "\n";
  o << "  KD = " << format_significant(g.k_d, 6) << (d.order == 1 ? " (order 1 has none)" : " 1/s") << "\n";
  o << "  wc = " << format_significant(g.wc_rad_s, 6) << " rad/s (closed loop)\n";
  o << "  wo = " << format_significant(g.wo_rad_s, 6) << " rad/s (observer)\n";
  o << "  L  = " << list_text(observer_gains(g.observer_gains, d.order)) << " (continuous observer gains)\n";
  o << "  largest sample period allowed: h <= " << format_significant(max_sample_period_s(d), 4) << " s"
    << " (adrc and pidf-exact; pidf: " << format_significant(max_sample_period_s(d, Family::kPidf), 4)
    << " s; with one sample of latency: " << format_significant(max_sample_period_s(d, Family::kAdrc, Latency::kOneSample), 4)
    << " s and " << format_significant(max_sample_period_s(d, Family::kPidf, Latency::kOneSample), 4)
    << " s; gain margin >= 2, phase margin >= 30 deg on the model plant)\n";
  o << "PIDF equivalent: u = kp (b r - yf) + ki int(r - yf) dt" << (d.order == 2 ? " - kd yf'" : "")
    << (d.order == 1 ? ", yf = y / (Tf s + 1)" : ", yf = y / (Tf^2 s^2 + 2 d Tf s + 1)") << "\n";
  o << "  kp = " << format_significant(p.kp, 6) << "\n";
  o << "  ki = " << format_significant(p.ki, 6) << " 1/s\n";
  o << "  kd = " << format_significant(p.kd, 6) << " s\n";
  o << "  Tf = " << format_significant(p.tf_s, 6) << " s\n";
  o << "  d  = " << (d.order == 1 ? std::string("- (first-order filter)") : format_significant(p.d, 6)) << "\n";
  o << "  b  = " << format_significant(p.b, 6) << "\n";
  if (d.order == 1) {
    const ReferencePathGains e = exact_reference_path(d);
    o << "  exact reference path Cr = (kpr + ki/s + kdr s) / (Tf s + 1): kpr = " << format_significant(e.kpr, 6)
      << ", kdr = " << format_significant(e.kdr, 6) << " s\n";
  }
  if (r.sample_period_s) {
    const DiscreteObserver ob = discrete_observer(d, *r.sample_period_s);
    o << "Discrete observer (Herbst's current observer, error poles at beta = exp(-wo h)), h = "
      << format_number(ob.sample_period_s) << " s:\n";
    o << "  beta = " << format_significant(ob.beta, 6) << "\n";
    o << "  L    = " << list_text(observer_gains(ob.observer_gains, d.order)) << "\n";
  }
  if (has_limits(r.limits)) {
    o << "Limits: umin = " << format_number(r.limits.u_min) << ", umax = " << format_number(r.limits.u_max) << "\n";
  }
  if (r.scaling && r.sample_period_s) {
    const Q15Tables t = q15_tables(r);
    o << "Q15 (Y = " << format_number(r.scaling->y_full_scale) << ", U = " << format_number(r.scaling->u_full_scale)
      << "; coefficient = mantissa / 2^shift):\n";
    o << "  ADRC: precision = " << (t.extended_adrc ? "extended" : "standard")
      << ", command_exp = " << t.command_exp_adrc;
    if (d.order == 2) o << ", sigma_exp = " << t.sigma_exp_adrc;
    o << "\n";
    for (const auto& [name, c] : t.adrc) o << "    " << name << " = " << coefficient_text(c) << "\n";
    o << "  PIDF: precision = " << (t.extended_pidf ? "extended" : "standard") << ", command_exp = " << t.command_exp
      << ", error_shift = " << t.error_shift;
    if (d.order == 2) o << ", sigma_exp = " << t.sigma_exp_pidf;
    o << "\n";
    for (const auto& [name, c] : t.pidf) o << "    " << name << " = " << coefficient_text(c) << "\n";
  }
  return o.str();
}

std::string tune_cpp(const TuneRequest& r, const std::string& command_line) {
  const AdrcDesign& d = r.design;
  const AdrcGains g = adrc_gains(d);
  const PidfGains p = pidf_equivalent(d);
  const std::string n = std::to_string(d.order);
  std::ostringstream o;
  o << "// adrc configuration, generated by:\n//   " << command_line << "\n"
    << "// Everything below is computed at compile time by the adrc core; the\n"
    << "// static_asserts fail the build if a design is rejected.\n"
    << "#include <limits>\n\n#include <adrc/adrc.hpp>\n#include <adrc/pidf.hpp>\n";
  if (r.scaling) o << "#include <adrc/q15_controllers.hpp>\n";
  o << "\nnamespace adrc_config {\n\n";
  o << "/// Order " << n << ", 2 % settling time " << format_number(d.settling_time_s) << " s, observer factor g = "
    << format_number(d.observer_factor) << ", b0 = " << format_number(d.b0) << ".\n";
  o << "inline constexpr adrc::AdrcDesign kDesign" << design_initializer(d) << ";\n";
  o << "static_assert(adrc::validate(kDesign) == adrc::Status::kOk, \"ADRC design rejected\");\n";
  o << "// KP = " << format_significant(g.k_p, 6) << ", KD = " << format_significant(g.k_d, 6) << ", wc = " << format_significant(g.wc_rad_s, 6)
    << " rad/s, wo = " << format_significant(g.wo_rad_s, 6) << " rad/s\n\n";
  o << "/// The PIDF equivalent (adrc::pidf_equivalent): kp = " << format_significant(p.kp, 6) << ", ki = " << format_significant(p.ki, 6)
    << ", kd = " << format_significant(p.kd, 6) << ", Tf = " << format_significant(p.tf_s, 6) << " s"
    << (d.order == 2 ? ", d = " + format_significant(p.d, 6) : std::string()) << ", b = " << format_significant(p.b, 6) << ".\n";
  o << "inline constexpr adrc::PidfGains kPidfGains = adrc::pidf_equivalent(kDesign);\n";
  if (r.sample_period_s) {
    const DiscreteObserver ob = discrete_observer(d, *r.sample_period_s);
    o << "\n/// Sample period (tick), s. Discrete observer: beta = " << format_significant(ob.beta, 6)
      << ", L = " << list_text(observer_gains(ob.observer_gains, d.order)) << ".\n";
    o << "inline constexpr adrc::Seconds kSamplePeriod{" << cpp_double(*r.sample_period_s) << "};\n";
    o << "static_assert(adrc::validate(kDesign, kSamplePeriod) == adrc::Status::kOk, \"sample period too large\");\n";
  }
  o << "\n/// Command limits, units of u.\n";
  o << "inline constexpr adrc::OutputLimits<float> kLimits" << limits_initializer(r.limits, true) << ";\n";
  o << "static_assert(adrc::validate(kLimits) == adrc::Status::kOk, \"limits rejected\");\n";
  if (r.scaling && r.sample_period_s) {
    o << "\n/// Q15 full scales: Q15 1.0 = Y units of y and r, U units of u.\n";
    o << "inline constexpr adrc::Q15Scaling kQ15Scaling" << scaling_initializer(*r.scaling) << ";\n";
    o << "inline constexpr adrc::OutputLimits<double> kQ15Limits" << limits_initializer(r.limits, false) << ";\n";
    o << "inline constexpr auto kQ15Adrc = adrc::design_q15_adrc<" << n
      << ">(kDesign, kSamplePeriod, kQ15Scaling, kQ15Limits);\n";
    o << "static_assert(kQ15Adrc.status == adrc::Status::kOk, \"Q15 ADRC design rejected\");\n";
    o << "inline constexpr auto kQ15Pidf = adrc::design_q15_pidf<" << n
      << ">(kDesign, kSamplePeriod, kQ15Scaling, kQ15Limits);\n";
    o << "static_assert(kQ15Pidf.status == adrc::Status::kOk, \"Q15 PIDF design rejected\");\n";
  }
  o << "\n}  // namespace adrc_config\n\n";
  o << "// Use, once at start-up and then per tick:\n";
  if (r.sample_period_s) {
    o << "//   adrc::Adrc<float, " << n << "> ctrl;  // or adrc::Pidf<float, " << n << "> with kPidfGains\n"
      << "//   if (ctrl.configure(adrc_config::kDesign, adrc_config::kSamplePeriod, adrc_config::kLimits) != "
         "adrc::Status::kOk) { /* ... */ }\n"
      << "//   float u = ctrl.step(r, y);\n";
  } else {
    o << "//   (give --h to emit the sample period that configure() needs)\n";
  }
  if (r.scaling && r.sample_period_s) {
    const Q15Tables t = q15_tables(r);
    o << "//   adrc::Q15Fixed<adrc_config::kQ15Adrc> q;  // compile time: the set's gains and shifts are immediates\n"
      << "//   adrc::Q15 uq = q.step(adrc::Q15::from_raw(r_raw), adrc::Q15::from_raw(y_raw));\n"
      << "//   or at run time (apply(), gain scheduling): adrc::Q15Adrc<" << n << ", adrc::Q15Precision::"
      << (t.extended_adrc ? "kExtended" : "kStandard") << "> q;  (void)q.configure(adrc_config::kQ15Adrc);\n";
  }
  return o.str();
}

}  // namespace adrc::tools

namespace adrc::tools {
namespace {

/// The status of each set that tune_c() writes, designed here as the
/// generated source designs it (the same core functions, the same
/// arguments), so that a refused set fails the tool, not the firmware build.
template <int N>
void check_c_sets(const TuneRequest& r) {
  const adrc::Seconds h{*r.sample_period_s};
  const OutputLimits<float> limits{static_cast<float>(r.limits.u_min), static_cast<float>(r.limits.u_max)};
  const Status adrc_status = Adrc<float, N>::design(r.design, h, limits).status;
  if (adrc_status != Status::kOk) throw design_error(adrc_status, r.design);
  PidfOptions<float> options;
  options.limits = limits;
  const Status pidf_status = Pidf<float, N>::design(r.design, h, options).status;
  if (pidf_status != Status::kOk) throw design_error(pidf_status, r.design, Family::kPidf);
}

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) != 0) return false;
  for (const char ch : s) {
    if (std::isalnum(static_cast<unsigned char>(ch)) == 0 && ch != '_') return false;
  }
  return true;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

CSources tune_c(const TuneRequest& r, const std::string& command_line, const std::string& name) {
  if (!is_c_identifier(name)) throw UsageError("--name", "'" + name + "' is not a C identifier (letters, digits, _)");
  if (!r.sample_period_s) throw UsageError("--h", "required with --emit c (a coefficient set is discrete)");
  check(r);
  if (r.design.order == 1) check_c_sets<1>(r);
  else check_c_sets<2>(r);
  const AdrcDesign& d = r.design;
  const std::string n = std::to_string(d.order);
  const std::string guard = upper(name) + "_H";
  const bool q15 = r.scaling.has_value();
  const Q15Tables t = q15 ? q15_tables(r) : Q15Tables{};
  struct Set {
    std::string constant, c_type, cpp_design, what;
  };
  std::vector<Set> sets = {
      {"kAdrcSet", "adrc_adrc" + n + "f", "adrc::Adrc<float, " + n + ">::design(kDesign, kSamplePeriod, kLimits)",
       "float ADRC (adrc_adrc" + n + "f)"},
      {"kPidfSet", "adrc_pidf" + n + "f", "adrc::Pidf<float, " + n + ">::design(kDesign, kSamplePeriod, pidf_options())",
       "float PIDF equivalent (adrc_pidf" + n + "f; tracking anti-windup, the default)"}};
  if (q15) {
    sets.push_back({"kQ15AdrcSet", "adrc_q15adrc" + n,
                    "adrc::Q15Adrc<" + n + ">::design(kDesign, kSamplePeriod, kQ15Scaling, kQ15Limits)",
                    std::string("Q15 ADRC (") + (t.extended_adrc ? "adrc_q15adrc" + n + "x: the set needs the extended precision"
                                                                 : "adrc_q15adrc" + n + " or adrc_q15adrc" + n + "x") +
                        ")"});
    sets.push_back({"kQ15PidfSet", "adrc_q15pidf" + n,
                    "adrc::Q15Pidf<" + n + ">::design(kDesign, kSamplePeriod, kQ15Scaling, kQ15Limits)",
                    std::string("Q15 PIDF equivalent (") +
                        (t.extended_pidf ? "adrc_q15pidf" + n + "x: the set needs the extended precision"
                                         : "adrc_q15pidf" + n + " or adrc_q15pidf" + n + "x") +
                        "; tracking anti-windup)"});
  }
  std::ostringstream design_text;
  design_text << "order " << n << ", 2 % settling time " << format_number(d.settling_time_s) << " s, g = "
              << format_number(d.observer_factor) << ", b0 = " << format_number(d.b0) << ", h = "
              << format_number(*r.sample_period_s) << " s";

  CSources out;
  std::ostringstream h;
  h << "/* " << name << ".h: coefficient sets for the adrc C API, made at build time.\n"
    << " * Generated by:\n *   " << command_line << "\n"
    << " * Design: " << design_text.str() << ".\n"
    << " * " << name << ".cpp defines the functions: compile it with the C++ compiler that\n"
    << " * compiles the adrc::c library. Its sets are computed at compile time by the\n"
    << " * adrc core for the core being compiled for, so the image runs no design\n"
    << " * code and links no double-precision routine. Each function writes its set\n"
    << " * into `out` and returns ADRC_STATUS_OK (ADRC_STATUS_NULL_POINTER for a NULL\n"
    << " * `out`, which it leaves untouched). */\n"
    << "#ifndef " << guard << "\n#define " << guard << "\n\n#include \"adrc/adrc.h\"\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
    << "/* The sample period the sets are made for, s: step the controller at this period. */\n"
    << "#define " << upper(name) << "_SAMPLE_PERIOD_S " << cpp_double(*r.sample_period_s) << "\n";
  if (q15) {
    h << "/* Q15 full scales: Q15 1.0 = Y units of y and r, U units of u. */\n"
      << "#define " << upper(name) << "_Y_FULL_SCALE " << cpp_double(r.scaling->y_full_scale) << "\n"
      << "#define " << upper(name) << "_U_FULL_SCALE " << cpp_double(r.scaling->u_full_scale) << "\n";
  }
  for (const Set& s : sets) {
    h << "\n/* The " << s.what << ". */\n"
      << "ADRC_NODISCARD adrc_status " << name << "_" << s.c_type.substr(5) << "_set(" << s.c_type << "_set* out);\n";
  }
  h << "\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << guard << " */\n";
  out.header = h.str();

  std::ostringstream c;
  c << "// " << name << ".cpp: coefficient sets for the adrc C API, made at build time\n"
    << "// (declared in " << name << ".h). Generated by:\n//   " << command_line << "\n"
    << "// Every set is a constexpr: the compiler computes it for the core it compiles\n"
    << "// for, and a refused design fails the build (static_assert). At run time a\n"
    << "// function only copies its set's bytes.\n"
    << "#include \"" << name << ".h\"\n\n#include <limits>\n\n#include <adrc/c_set.hpp>\n\n"
    << "namespace {\n\n"
    << "constexpr adrc::AdrcDesign kDesign" << design_initializer(d) << ";\n"
    << "constexpr adrc::Seconds kSamplePeriod{" << cpp_double(*r.sample_period_s) << "};\n"
    << "constexpr adrc::OutputLimits<float> kLimits" << limits_initializer(r.limits, true) << ";\n"
    << "constexpr adrc::PidfOptions<float> pidf_options() {\n  adrc::PidfOptions<float> options;\n"
    << "  options.limits = kLimits;\n  return options;\n}\n";
  if (q15) {
    c << "constexpr adrc::Q15Scaling kQ15Scaling" << scaling_initializer(*r.scaling) << ";\n"
      << "constexpr adrc::OutputLimits<double> kQ15Limits" << limits_initializer(r.limits, false) << ";\n";
  }
  c << "\n";
  for (const Set& s : sets) {
    c << "constexpr auto " << s.constant << " = " << s.cpp_design << ";\n"
      << "static_assert(" << s.constant << ".status == adrc::Status::kOk, \"" << s.c_type << ": design refused\");\n";
  }
  c << "\n}  // namespace\n\nextern \"C\" {\n";
  for (const Set& s : sets) {
    c << "adrc_status " << name << "_" << s.c_type.substr(5) << "_set(" << s.c_type
      << "_set* out) { return adrc::c::store_set(out, " << s.constant << "); }\n";
  }
  c << "}\n";
  out.source = c.str();
  return out;
}

}  // namespace adrc::tools
