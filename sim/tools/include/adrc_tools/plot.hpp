// adrc_tools/plot.hpp: the pictures of `adrc check --plot`, `adrc identify
// --plot` and `adrc sim --plot`. The tool writes the data as JSON beside the
// PNG and runs /usr/bin/python3 on sim/tools/plot_adrc.py (matplotlib, Agg),
// which draws it; the data file is removed afterwards. Host-only.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "adrc_sim/simulate.hpp"
#include "adrc_tools/identify.hpp"
#include "adrc_tools/loop_check.hpp"

namespace adrc::tools {

/// Pixel size of each picture (width, height) at the script's 100 dpi.
inline constexpr int kCheckPlotWidth = 1200, kCheckPlotHeight = 900;
inline constexpr int kIdentifyPlotWidth = 1000, kIdentifyPlotHeight = 750;
inline constexpr int kSimPlotWidth = 1000, kSimPlotHeight = 650;

/// The loop's frequency data: w, L = -Cy P, S, T, PS, CS on a log grid from
/// 1e-3 wc to pi / h, with the margins found.
[[nodiscard]] nlohmann::ordered_json check_plot_data(const CheckRequest& request, const CheckResult& result);
[[nodiscard]] nlohmann::ordered_json identify_plot_data(const Identified& identified);
[[nodiscard]] nlohmann::ordered_json sim_plot_data(const adrc_sim::Trajectory& trajectory, const std::string& title);

/// Draws `data` (with "kind": "check", "identify" or "sim") into `png`.
/// Throws std::runtime_error naming what failed (no python3, no matplotlib,
/// an unwritable file).
void draw_plot(const nlohmann::ordered_json& data, const std::string& png);

}  // namespace adrc::tools
