#pragma once
// Small helpers for reading YAML with errors that name the file and line (1-based).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

#include "common/input_error.h"

namespace mexi::yaml {

inline int LineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

[[noreturn]] inline void Fail(const std::string& file, const YAML::Node& node, const std::string& what) {
  throw InputError(file, LineOf(node), what);
}

// rejects keys that are not in `allowed`, so that typos do not pass silently
void CheckKeys(const std::string& file, const YAML::Node& map, std::string_view where,
               std::initializer_list<std::string_view> allowed);

// the field or nullptr-like empty node
inline YAML::Node Field(const YAML::Node& map, std::string_view key) { return map[std::string(key)]; }

YAML::Node Require(const std::string& file, const YAML::Node& map, std::string_view key,
                   std::string_view where);

// a finite number (NaN, inf and non-numbers are errors)
double Number(const std::string& file, const YAML::Node& node, std::string_view what);
// a finite number within [lo, hi]
double NumberIn(const std::string& file, const YAML::Node& node, std::string_view what, double lo,
                double hi);
long long Integer(const std::string& file, const YAML::Node& node, std::string_view what,
                  long long lo, long long hi);
std::string String(const std::string& file, const YAML::Node& node, std::string_view what);
bool Bool(const std::string& file, const YAML::Node& node, std::string_view what);

// a sequence of exactly n finite numbers within [lo, hi]
template <typename Vec>
Vec Vector(const std::string& file, const YAML::Node& node, std::string_view what, int n, double lo,
           double hi) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != n) {
    Fail(file, node, std::string(what) + ": expected a list of " + std::to_string(n) + " numbers");
  }
  Vec v;
  for (int i = 0; i < n; ++i) v[i] = NumberIn(file, node[i], what, lo, hi);
  return v;
}

// the whole file as text; a missing or unreadable file is an InputError
std::string ReadTextFile(const std::string& path);
// loads a whole YAML file; parse errors become InputError with the line
YAML::Node LoadFile(const std::string& path);
YAML::Node LoadText(const std::string& text, const std::string& file);

}  // namespace mexi::yaml
