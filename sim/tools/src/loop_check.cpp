// `adrc check`: margins of a design on a plant model.
#include "adrc_tools/loop_check.hpp"

#include <cmath>
#include <sstream>

#include "adrc_sim/controllers.hpp"
#include "adrc_tools/usage_error.hpp"

namespace adrc::tools {
namespace {

using Json = nlohmann::ordered_json;

Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

std::string four(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string text_of(double x, const char* unit) {
  return std::isfinite(x) ? four(x) + unit : std::string("infinite");
}

const char* name_of(ControllerKind k) {
  return k == ControllerKind::kPidf ? "pidf" : k == ControllerKind::kPidfExact ? "pidf-exact" : "adrc";
}

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

Family family_of(ControllerKind kind) {
  return kind == ControllerKind::kPidf ? Family::kPidf : kind == ControllerKind::kPidfExact ? Family::kPidfExact
                                                                                           : Family::kAdrc;
}

adrc_sim::StateSpace discrete_controller(ControllerKind kind, const AdrcDesign& design, double sample_period_s,
                                         int delay_compensation) {
  // PidfExact is the ADRC's exact discrete equivalent: the same linear controller
  // (tests/sim/sample_period_margins_test.cpp checks both runtimes against it).
  check_delay_compensation(delay_compensation, kind, Arithmetic::kDouble);
  return kind == ControllerKind::kPidf ? adrc_sim::pidf_discrete(design, sample_period_s)
                                       : adrc_sim::adrc_discrete(design, sample_period_s, delay_compensation);
}

CheckResult check_loop(const CheckRequest& r) {
  const Status status = validate(r.design);
  if (status != Status::kOk) throw design_error(status, r.design);
  const double h = r.sample_period_s;
  if (!std::isfinite(h) || !(h > 0.0)) throw UsageError("--h", "not a sample period; allowed: a finite number > 0 s");
  const AdrcGains gains = adrc_gains(r.design);
  if (gains.wo_rad_s * h > kMaxWoH) {
    throw UsageError("--h", "wo h = " + format_number(gains.wo_rad_s * h) +
                                " is beyond the observer bound; allowed: h <= " + format_number(kMaxWoH / gains.wo_rad_s) +
                                " s (wo h <= 10)");
  }
  if (!std::isfinite(r.delay_s) || r.delay_s < 0.0) throw UsageError("--delay", "allowed: a finite number >= 0 s");
  if (r.delay_s / h > 1e5) throw UsageError("--delay", "longer than 1e5 samples; allowed: delay / h <= 1e5");
  if (r.latency != 0 && r.latency != 1) throw UsageError("--latency", "allowed: 0 or 1 samples");
  if (r.controller == ControllerKind::kSuggested) {
    throw UsageError("--controller", "allowed: adrc, pidf or pidf-exact");
  }
  const Latency latency = r.latency == 1 ? Latency::kOneSample : Latency::kNone;
  CheckResult out;
  out.max_sample_period_s = max_sample_period_s(r.design, family_of(r.controller), latency);
  const double delay = r.delay_s + r.latency * h;
  out.margins = adrc_sim::loop_margins(discrete_controller(r.controller, r.design, h, r.delay_compensation),
                                       make_plant(r.plant), delay, gains.wc_rad_s);
  const adrc_sim::LoopMargins& m = out.margins;
  auto& w = out.warnings;
  if (!m.stable) {
    w.push_back("the closed loop is unstable: the margins shown are what the scan finds on the unstable loop and "
                "guarantee nothing");
  }
  if (h > out.max_sample_period_s) {
    w.push_back("h = " + format_number(h) + " s is beyond the bound h <= " + short_number(out.max_sample_period_s) +
                " s of adrc::validate for " + name_of(r.controller) + (r.latency ? " with one sample of latency" : "") +
                " (gain margin >= 2, phase margin >= 30 deg on the model plant)");
  }
  if (m.stable) {
    if (m.gain_margin < 2.0) w.push_back("gain margin " + short_number(m.gain_margin) + " < 2");
    if (m.gain_margin_low > 0.5) w.push_back("lower gain margin " + short_number(m.gain_margin_low) + " > 0.5");
    if (m.phase_margin_deg < 30.0) w.push_back("phase margin " + short_number(m.phase_margin_deg) + " deg < 30 deg");
    if (m.delay_margin_s < 3.0 * h) {
      w.push_back("delay margin " + short_number(m.delay_margin_s) + " s is below 3 samples (" + short_number(3.0 * h) +
                  " s)");
    }
  }
  if (m.ms > 2.0) w.push_back("Ms = " + short_number(m.ms) + " > 2 (peak sensitivity)");
  if (r.delay_compensation * h > delay + 0.5 * h) {
    w.push_back("delay compensation " + std::to_string(r.delay_compensation) + " samples (" +
                short_number(r.delay_compensation * h) + " s) is longer than the dead time and latency (" +
                short_number(delay) + " s): the observer waits for a response that has already come");
  }
  return out;
}

Json check_json(const CheckRequest& r, const CheckResult& res) {
  const adrc_sim::LoopMargins& m = res.margins;
  Json j;
  j["controller"] = name_of(r.controller);
  j["order"] = r.design.order;
  j["tsettle"] = r.design.settling_time_s;
  j["g"] = r.design.observer_factor;
  j["b0"] = r.design.b0;
  j["h"] = r.sample_period_s;
  if (r.plant.integrating) {
    j["plant"] = {{"integrating", true}, {"K", r.plant.gain}};
  } else {
    j["plant"] = {{"order", r.plant.order}, {"K", r.plant.gain}, {"T", r.plant.time_constant_s}};
    if (r.plant.order == 2) j["plant"]["D"] = r.plant.damping;
  }
  j["delay_s"] = r.delay_s;
  j["latency"] = r.latency;
  j["delay_compensation"] = r.delay_compensation;
  j["stable"] = m.stable;
  j["gain_margin"] = finite_or_null(m.gain_margin);
  j["gain_margin_low"] = m.gain_margin_low > 0.0 ? Json(m.gain_margin_low) : Json(nullptr);
  j["phase_margin_deg"] = finite_or_null(m.phase_margin_deg);
  j["crossover_rad_s"] = m.crossover_rad_s;
  j["delay_margin_s"] = m.stable ? finite_or_null(m.delay_margin_s) : Json(nullptr);
  j["ms"] = m.ms;
  j["mt"] = m.mt;
  j["noise_gain"] = m.noise_gain;
  j["max_h"] = res.max_sample_period_s;
  j["warnings"] = res.warnings;
  return j;
}

std::string check_text(const CheckRequest& r, const CheckResult& res) {
  const adrc_sim::LoopMargins& m = res.margins;
  std::ostringstream o;
  o << name_of(r.controller) << " order " << r.design.order << " (Tset = " << format_number(r.design.settling_time_s)
    << " s, g = " << format_number(r.design.observer_factor) << ", b0 = " << format_number(r.design.b0)
    << "), h = " << format_number(r.sample_period_s) << " s, on ";
  if (r.plant.integrating) {
    o << "K / s, K = " << four(r.plant.gain);
  } else {
    o << "K = " << four(r.plant.gain) << ", T = " << four(r.plant.time_constant_s) << " s"
      << (r.plant.order == 2 ? ", D = " + four(r.plant.damping) : std::string());
  }
  o << ", dead time " << four(r.delay_s) << " s, latency " << r.latency << " sample" << (r.latency == 1 ? "" : "s");
  if (r.delay_compensation != 0) o << ", delay compensation " << r.delay_compensation << " samples";
  o << "\n";
  const std::string mark = m.stable ? "" : " (unstable loop)";
  o << "  stable:           " << (m.stable ? "yes" : "no") << "\n";
  o << "  gain margin:      " << text_of(m.gain_margin, "") << (m.gain_margin_low > 0.0 ? " (lower: " + four(m.gain_margin_low) + ")" : std::string()) << mark << "\n";
  o << "  phase margin:     " << text_of(m.phase_margin_deg, " deg") << " at " << four(m.crossover_rad_s) << " rad/s" << mark << "\n";
  o << "  delay margin:     " << (m.stable ? text_of(m.delay_margin_s, " s") : std::string("none (unstable loop)")) << "\n";
  o << "  Ms:               " << four(m.ms) << "\n";
  o << "  Mt:               " << four(m.mt) << "\n";
  o << "  noise gain |Cy|:  " << four(m.noise_gain) << " (peak of |Cy| above wc, units of u per unit of y)\n";
  o << "  bound of adrc::validate: h <= " << four(res.max_sample_period_s) << " s\n";
  for (const auto& w : res.warnings) o << "warning: " << w << "\n";
  return o.str();
}

}  // namespace adrc::tools
