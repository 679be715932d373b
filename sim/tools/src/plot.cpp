// The pictures of the host tools (adrc_tools/plot.hpp).
#include "adrc_tools/plot.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "adrc_sim/margins.hpp"

#ifndef ADRC_PLOT_SCRIPT
#define ADRC_PLOT_SCRIPT "plot_adrc.py"
#endif

namespace adrc::tools {
namespace {

using Json = nlohmann::ordered_json;

Json finite(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

/// Single-quoted for the shell.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

Json check_plot_data(const CheckRequest& r, const CheckResult& res) {
  const double h = r.sample_period_s;
  const double wc = adrc_gains(r.design).wc_rad_s;
  const adrc_sim::StateSpace ctrl = discrete_controller(r.controller, r.design, h, r.delay_compensation);
  const adrc_sim::DelayedPlant plant =
      adrc_sim::discretize_with_delay(make_plant(r.plant), h, r.delay_s + r.latency * h);
  const double w_lo = 1e-3 * wc, w_hi = 3.14159265358979323846 / h;
  Json w = Json::array(), lre = Json::array(), lim = Json::array(), s = Json::array(), t = Json::array(),
       ps = Json::array(), cs = Json::array();
  const int points = 800;
  for (int i = 0; i < points; ++i) {
    const double wi = w_lo * std::pow(w_hi / w_lo, i / (points - 1.0));
    const adrc_sim::Complex cy = adrc_sim::controller_response(ctrl, wi).cy;
    const adrc_sim::Complex p = adrc_sim::response(plant, wi);
    const adrc_sim::Complex l = -cy * p;
    const adrc_sim::Complex sens = 1.0 / (1.0 + l);
    w.push_back(wi);
    lre.push_back(l.real());
    lim.push_back(l.imag());
    s.push_back(std::abs(sens));
    t.push_back(std::abs(l * sens));
    ps.push_back(std::abs(p * sens));
    cs.push_back(std::abs(-cy * sens));
  }
  const adrc_sim::LoopMargins& m = res.margins;
  char title[256];
  std::snprintf(title, sizeof title, "adrc order %d (Tset %.4g s, g %.4g, b0 %.4g), h %.4g s, dead time %.4g s%s",
                r.design.order, r.design.settling_time_s, r.design.observer_factor, r.design.b0, h, r.delay_s,
                m.stable ? "" : " - UNSTABLE");
  return {{"kind", "check"},
          {"title", title},
          {"w", w},
          {"l_re", lre},
          {"l_im", lim},
          {"s", s},
          {"t", t},
          {"ps", ps},
          {"cs", cs},
          {"stable", m.stable},
          {"gain_margin", finite(m.gain_margin)},
          {"gain_margin_rad_s", m.gain_margin_rad_s},
          {"phase_margin_deg", finite(m.phase_margin_deg)},
          {"crossover_rad_s", m.crossover_rad_s},
          {"ms", m.ms},
          {"width_px", kCheckPlotWidth},
          {"height_px", kCheckPlotHeight}};
}

Json identify_plot_data(const Identified& id) {
  Json residual = Json::array();
  for (std::size_t k = 0; k < id.fitted.size(); ++k) residual.push_back(id.data.y[k] - id.fitted[k]);
  char title[256];
  std::snprintf(title, sizeof title, "%s fit: K %.4g, T1 %.4g s, T2 %.4g s, L %.4g s; explains %.4g %% of var(y)%s",
                name_of(id.model.kind), id.model.gain, id.model.t1_s, id.model.t2_s, id.model.delay_s,
                100.0 * id.explained, id.usable() ? "" : " - NOT USABLE");
  return {{"kind", "identify"},       {"title", title},         {"t", id.data.t},
          {"u", id.data.u},           {"y", id.data.y},         {"fitted", id.fitted},
          {"residual", residual},     {"refusals", id.refusals}, {"width_px", kIdentifyPlotWidth},
          {"height_px", kIdentifyPlotHeight}};
}

Json sim_plot_data(const adrc_sim::Trajectory& tr, const std::string& title) {
  return {{"kind", "sim"}, {"title", title}, {"t", tr.t}, {"r", tr.r}, {"y", tr.y}, {"u", tr.u},
          {"width_px", kSimPlotWidth}, {"height_px", kSimPlotHeight}};
}

void draw_plot(const Json& data, const std::string& png) {
  const std::string data_path = png + ".data.json";
  {
    std::ofstream out(data_path);
    if (!out) throw std::runtime_error("--plot: cannot write '" + data_path + "'");
    out << data.dump();
  }
  const std::string command = "/usr/bin/python3 " + quoted(ADRC_PLOT_SCRIPT) + " " + quoted(data_path) + " " +
                              quoted(png) + " 2>&1";
  std::string output;
  if (std::FILE* pipe = popen(command.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, pipe) != nullptr) output += buf;
    const int status = pclose(pipe);
    std::remove(data_path.c_str());
    if (status != 0) throw std::runtime_error("--plot: drawing '" + png + "' failed: " + output);
    return;
  }
  std::remove(data_path.c_str());
  throw std::runtime_error("--plot: cannot run /usr/bin/python3");
}

}  // namespace adrc::tools
