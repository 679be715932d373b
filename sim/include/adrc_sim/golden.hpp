// adrc_sim/golden.hpp: loading the golden data of tests/golden (CSV tables
// with a header line, and cases.json). Host-only test helper; throws
// std::runtime_error on a missing file or a malformed table.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adrc/tuning.hpp"

namespace adrc_sim {

/// A numeric CSV table: column names from the header line, values by column.
class CsvTable {
 public:
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  [[nodiscard]] bool has_column(const std::string& name) const { return index_.count(name) != 0; }
  [[nodiscard]] std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }

  friend CsvTable read_csv(const std::string& path);

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::map<std::string, std::size_t> index_;
};

[[nodiscard]] CsvTable read_csv(const std::string& path);
[[nodiscard]] nlohmann::json read_json(const std::string& path);

/// One entry of cases.json (see tests/golden/README.md).
struct GoldenCase {
  std::string name;
  adrc::AdrcDesign design;
  double sample_period_s = 0.0;
  int plant_order = 1;
  double plant_gain = 1.0;     ///< K
  double plant_time_s = 1.0;   ///< T
  double plant_damping = 0.0;  ///< D (second-order plant)
  double r = 1.0;
  double duration_s = 0.0;
  std::optional<double> umin, umax;
  nlohmann::json raw;  ///< the whole entry, for the derived values
};

/// All cases of <dir>/cases.json, in file order.
[[nodiscard]] std::vector<GoldenCase> load_golden_cases(const std::string& dir);

}  // namespace adrc_sim
