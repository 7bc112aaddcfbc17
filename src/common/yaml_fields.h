#pragma once
// The one way the twin reads YAML (scenarios and every config file): errors are InputError
// naming the file, the 1-based line and the field. Numbers are finite and within a range
// (NaN, .inf, 1e308 and non-numbers are errors with the same wording everywhere), unknown
// keys are refused (typos do not pass silently), a key that is not a plain name is an
// InputError too (never a yaml-cpp exception).
//
//   const YAML::Node root = yaml::LoadFile(path);
//   yaml::CheckKeys(path, root, "camera", {"width_px", "fovy_deg"});
//   yaml::Get(path, root, "fovy_deg", &camera.fovy_deg, 1.0, 179.0);   // optional: kept if absent
//   double t = yaml::NumberIn(path, yaml::Require(path, root, "t", "keyframe"), "t", 0, 60);

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/input_error.h"

namespace mexi::yaml {

/// The node's 1-based line; 0 for a node without a mark (an absent or built node).
int LineOf(const YAML::Node& node);

/// Throws InputError(file, LineOf(node), what).
[[noreturn]] void Fail(const std::string& file, const YAML::Node& node, const std::string& what);

/// Refuses a node that is not a mapping, a key that is not a plain name, and a key that is
/// not in `allowed` (nor in `more`): "<where>: unknown field 'x' (expected one of: ...)".
void CheckKeys(const std::string& file, const YAML::Node& map, std::string_view where,
               std::span<const std::string_view> allowed, std::span<const std::string_view> more = {});
void CheckKeys(const std::string& file, const YAML::Node& map, std::string_view where,
               std::initializer_list<std::string_view> allowed);

/// The field, or an undefined node when absent (`map` must be a mapping).
YAML::Node Field(const YAML::Node& map, std::string_view key);
/// The field; absent or null: "<where>: missing field 'key'" at the map's line.
YAML::Node Require(const std::string& file, const YAML::Node& map, std::string_view key, std::string_view where);
/// `node` must be a sequence of at least `min_size` entries: "<what>: expected a list".
YAML::Node List(const std::string& file, const YAML::Node& node, std::string_view what, std::size_t min_size = 0);

/// A finite number: "<what>: expected a number" (not a scalar), "'x' is not a number",
/// "'x' is not a finite number" (NaN, inf, out of double's range).
double Number(const std::string& file, const YAML::Node& node, std::string_view what);
/// A finite number within [lo, hi]: "<what>: x is outside [lo, hi]".
double NumberIn(const std::string& file, const YAML::Node& node, std::string_view what, double lo, double hi);
/// A whole number within [lo, hi] ("'1.5' is not an integer").
long long Integer(const std::string& file, const YAML::Node& node, std::string_view what, long long lo, long long hi);
std::string String(const std::string& file, const YAML::Node& node, std::string_view what);
bool Bool(const std::string& file, const YAML::Node& node, std::string_view what);
/// A list of names (scalars).
std::vector<std::string> Strings(const std::string& file, const YAML::Node& node, std::string_view what);

/// A sequence of exactly n values within [lo, hi]: numbers, or whole numbers when the
/// element type is integral (std::array<int, 3>, LedLevels, Eigen::Vector3d, ...).
template <typename Vec>
Vec Vector(const std::string& file, const YAML::Node& node, std::string_view what, int n, double lo, double hi) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != n) {
    Fail(file, node, std::string(what) + ": expected a list of " + std::to_string(n) + " numbers");
  }
  Vec v;
  for (int i = 0; i < n; ++i) {
    using T = std::remove_cvref_t<decltype(v[i])>;
    if constexpr (std::is_integral_v<T>) {
      v[i] = static_cast<T>(Integer(file, node[i], what, static_cast<long long>(lo), static_cast<long long>(hi)));
    } else {
      v[i] = static_cast<T>(NumberIn(file, node[i], what, lo, hi));
    }
  }
  return v;
}

// Optional fields: read map[key] into *value when the key is present (errors name `key`),
// leave *value as it is when absent; true when present.
bool Get(const std::string& file, const YAML::Node& map, std::string_view key, double* value, double lo, double hi);
bool Get(const std::string& file, const YAML::Node& map, std::string_view key, int* value, long long lo, long long hi);
bool Get(const std::string& file, const YAML::Node& map, std::string_view key, bool* value);
bool Get(const std::string& file, const YAML::Node& map, std::string_view key, std::string* value);
template <typename T, std::size_t N>
bool Get(const std::string& file, const YAML::Node& map, std::string_view key, std::array<T, N>* value, double lo,
         double hi) {
  const YAML::Node n = Field(map, key);
  if (!n.IsDefined()) return false;
  *value = Vector<std::array<T, N>>(file, n, key, static_cast<int>(N), lo, hi);
  return true;
}

/// The whole file as text (ReadInputFile: a regular file of at most kMaxInputFileBytes); a missing,
/// unreadable, special or oversized file is an InputError (line 0).
std::string ReadTextFile(const std::string& path);
/// Loads a whole YAML file; parse errors become InputError with the line.
YAML::Node LoadFile(const std::string& path);
/// Parses YAML text; `file` names it in errors. Empty text, and text over kMaxInputFileBytes, are errors.
YAML::Node LoadText(const std::string& text, const std::string& file);

}  // namespace mexi::yaml
