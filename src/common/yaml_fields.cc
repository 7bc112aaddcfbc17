#include "common/yaml_fields.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace mexi::yaml {

void CheckKeys(const std::string& file, const YAML::Node& map, std::string_view where,
               std::initializer_list<std::string_view> allowed) {
  if (!map.IsMap()) Fail(file, map, fmt::format("{}: expected a mapping (key: value)", where));
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) Fail(file, kv.first, fmt::format("{}: a key must be a plain name", where));
    const auto key = kv.first.Scalar();
    bool ok = false;
    for (auto a : allowed) ok = ok || a == key;
    if (!ok) {
      std::string list;
      for (auto a : allowed) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
      Fail(file, kv.first, fmt::format("{}: unknown field '{}' (expected one of: {})", where, key, list));
    }
  }
}

YAML::Node Require(const std::string& file, const YAML::Node& map, std::string_view key,
                   std::string_view where) {
  YAML::Node n = map[std::string(key)];
  if (!n.IsDefined() || n.IsNull()) Fail(file, map, fmt::format("{}: missing field '{}'", where, key));
  return n;
}

double Number(const std::string& file, const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) Fail(file, node, fmt::format("{}: expected a number", what));
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(file, node, fmt::format("{}: '{}' is not a number", what, node.Scalar()));
  }
  if (!std::isfinite(v)) Fail(file, node, fmt::format("{}: '{}' is not a finite number", what, node.Scalar()));
  return v;
}

double NumberIn(const std::string& file, const YAML::Node& node, std::string_view what, double lo,
                double hi) {
  const double v = Number(file, node, what);
  if (v < lo || v > hi) Fail(file, node, fmt::format("{}: {} is outside [{}, {}]", what, node.Scalar(), lo, hi));
  return v;
}

long long Integer(const std::string& file, const YAML::Node& node, std::string_view what,
                  long long lo, long long hi) {
  if (!node.IsScalar()) Fail(file, node, fmt::format("{}: expected an integer", what));
  long long v = 0;
  try {
    v = node.as<long long>();
  } catch (const YAML::Exception&) {
    Fail(file, node, fmt::format("{}: '{}' is not an integer", what, node.Scalar()));
  }
  if (v < lo || v > hi) Fail(file, node, fmt::format("{}: {} is outside [{}, {}]", what, v, lo, hi));
  return v;
}

std::string String(const std::string& file, const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) Fail(file, node, fmt::format("{}: expected a text value", what));
  return node.Scalar();
}

bool Bool(const std::string& file, const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) Fail(file, node, fmt::format("{}: expected true or false", what));
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(file, node, fmt::format("{}: '{}' is not true or false", what, node.Scalar()));
  }
}

YAML::Node LoadText(const std::string& text, const std::string& file) {
  if (text.find('\0') != std::string::npos) throw InputError(file, 0, "not a text file (contains NUL bytes)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(file, 0, std::string("cannot read YAML: ") + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError(file, 0, "the file is empty");
  return root;
}

std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file (missing or unreadable)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

YAML::Node LoadFile(const std::string& path) { return LoadText(ReadTextFile(path), path); }

}  // namespace mexi::yaml
