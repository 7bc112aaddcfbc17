#include "behavior/yaml_config.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "common/input_error.h"

namespace mexi {

void FailAt(const YamlSource& src, const YAML::Node& node, const std::string& what) {
  // yaml-cpp marks are 0-based; a null node has no mark
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw InputError(src.file, line, what);
}

void CheckMapKeys(const YamlSource& src, const YAML::Node& node, std::string_view what,
                  std::initializer_list<std::string_view> allowed) {
  if (!node.IsMap()) FailAt(src, node, fmt::format("{} must be a map", what));
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (std::string_view a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (std::string_view a : allowed) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
      FailAt(src, kv.first, fmt::format("unknown key '{}' in {} (known: {})", key, what, list));
    }
  }
}

namespace {
double AsDouble(const YamlSource& src, const YAML::Node& node, const char* key, double lo,
                double hi) {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    FailAt(src, node, fmt::format("'{}' must be a number", key));
  }
  if (!std::isfinite(value) || value < lo || value > hi) {
    FailAt(src, node, fmt::format("'{}' = {} is outside [{}, {}]", key, value, lo, hi));
  }
  return value;
}
}  // namespace

double ReadNodeDouble(const YamlSource& src, const YAML::Node& node, const char* what, double lo,
                      double hi) {
  return AsDouble(src, node, what, lo, hi);
}

double ReadDouble(const YamlSource& src, const YAML::Node& map, const char* key, double fallback,
                  double lo, double hi) {
  const YAML::Node node = map[key];
  if (!node) return fallback;
  return AsDouble(src, node, key, lo, hi);
}

double ReadRequiredDouble(const YamlSource& src, const YAML::Node& map, const char* key,
                          double lo, double hi) {
  const YAML::Node node = map[key];
  if (!node) FailAt(src, map, fmt::format("missing '{}'", key));
  return AsDouble(src, node, key, lo, hi);
}

std::string ReadString(const YamlSource& src, const YAML::Node& map, const char* key,
                       const std::string& fallback) {
  const YAML::Node node = map[key];
  if (!node) return fallback;
  if (!node.IsScalar()) FailAt(src, node, fmt::format("'{}' must be a string", key));
  return node.as<std::string>();
}

std::string ReadRequiredString(const YamlSource& src, const YAML::Node& map, const char* key) {
  const YAML::Node node = map[key];
  if (!node) FailAt(src, map, fmt::format("missing '{}'", key));
  if (!node.IsScalar()) FailAt(src, node, fmt::format("'{}' must be a string", key));
  return node.as<std::string>();
}

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open file");
  try {
    return YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, e.msg);
  }
}

YAML::Node LoadYamlText(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line + 1, e.msg);
  }
}

}  // namespace mexi
