#pragma once
// What tests of `mexi` runs read back: a fresh output folder, summary.json and trace.csv.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace mexi::testing {

/// An empty folder under the temporary directory, named `<prefix>_<name>`.
inline std::filesystem::path FreshDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (prefix + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline nlohmann::json ReadJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

using TraceColumns = std::map<std::string, std::vector<double>>;

/// The columns of a trace.csv by name (an empty cell is NaN).
inline TraceColumns ReadTraceColumns(const std::string& path) {
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  TraceColumns cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(ls, cell, ','); ++i) {
      cols[names[i]].push_back(cell.empty() ? NAN : std::stod(cell));
    }
  }
  return cols;
}

}  // namespace mexi::testing
