#pragma once
// What tests of `mexi` runs read back: a fresh output folder, and summary.json.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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

}  // namespace mexi::testing
