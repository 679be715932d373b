// Loading tests/golden.
#include "adrc_sim/golden.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace adrc_sim {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) {
    if (!field.empty() && field.back() == '\r') field.pop_back();
    fields.push_back(field);
  }
  return fields;
}

}  // namespace

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw std::runtime_error("CsvTable: no column '" + name + "'");
  return columns_[it->second];
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("read_csv: cannot open " + path);
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("read_csv: empty file " + path);
  table.names_ = split(line);
  table.columns_.resize(table.names_.size());
  for (std::size_t i = 0; i < table.names_.size(); ++i) table.index_[table.names_[i]] = i;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != table.names_.size()) {
      throw std::runtime_error("read_csv: wrong field count in " + path + " line " + std::to_string(line_no));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(fields[i].c_str(), &end);
      if (end == fields[i].c_str() || *end != '\0') {
        throw std::runtime_error("read_csv: not a number in " + path + " line " + std::to_string(line_no));
      }
      table.columns_[i].push_back(v);
    }
  }
  return table;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("read_json: cannot open " + path);
  return nlohmann::json::parse(in);
}

std::vector<GoldenCase> load_golden_cases(const std::string& dir) {
  const nlohmann::json all = read_json(dir + "/cases.json");
  if (!all.is_array()) throw std::runtime_error("cases.json: not an array");
  std::vector<GoldenCase> cases;
  for (const nlohmann::json& j : all) {
    GoldenCase c;
    c.name = j.at("name").get<std::string>();
    c.design.order = j.at("order").get<int>();
    c.design.settling_time_s = j.at("tset").get<double>();
    c.design.observer_factor = j.at("g").get<double>();
    c.design.b0 = j.at("b0").get<double>();
    c.sample_period_s = j.at("h").get<double>();
    c.plant_order = j.at("plant_order").get<int>();
    c.plant_gain = j.at("K").get<double>();
    c.plant_time_s = j.at("T").get<double>();
    c.plant_damping = j.value("D", 0.0);
    c.r = j.at("r").get<double>();
    c.duration_s = j.at("duration").get<double>();
    if (j.contains("umin") && !j.at("umin").is_null()) c.umin = j.at("umin").get<double>();
    if (j.contains("umax") && !j.at("umax").is_null()) c.umax = j.at("umax").get<double>();
    c.raw = j;
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace adrc_sim
