#include "common/yaml_fields.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace mexi::yaml {

int LineOf(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

void Fail(const std::string& file, const YAML::Node& node, const std::string& what) {
  throw InputError(file, LineOf(node), what);
}

void CheckKeys(const std::string& file, const YAML::Node& map, std::string_view where,
               std::span<const std::string_view> allowed, std::span<const std::string_view> more) {
  if (!map.IsMap()) Fail(file, map, fmt::format("{}: expected a mapping (key: value)", where));
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) Fail(file, kv.first, fmt::format("{}: a key must be a plain name", where));
    const std::string& key = kv.first.Scalar();
    bool ok = false;
    for (auto a : allowed) ok = ok || a == key;
    for (auto a : more) ok = ok || a == key;
    if (!ok) {
      std::string list;
      for (auto a : allowed) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
      for (auto a : more) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
      Fail(file, kv.first, fmt::format("{}: unknown field '{}' (expected one of: {})", where, key, list));
    }
  }
}

void CheckKeys(const std::string& file, const YAML::Node& map, std::string_view where,
               std::initializer_list<std::string_view> allowed) {
  CheckKeys(file, map, where, std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

YAML::Node Field(const YAML::Node& map, std::string_view key) {
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return map[std::string(key)];
}

YAML::Node Require(const std::string& file, const YAML::Node& map, std::string_view key, std::string_view where) {
  if (!map.IsMap()) Fail(file, map, fmt::format("{}: expected a mapping (key: value)", where));
  YAML::Node n = map[std::string(key)];
  if (!n.IsDefined() || n.IsNull()) Fail(file, map, fmt::format("{}: missing field '{}'", where, key));
  return n;
}

YAML::Node List(const std::string& file, const YAML::Node& node, std::string_view what, std::size_t min_size) {
  if (!node.IsSequence() || node.size() < min_size) {
    Fail(file, node,
         min_size == 0   ? fmt::format("{}: expected a list", what)
         : min_size == 1 ? fmt::format("{}: expected a non-empty list", what)
                         : fmt::format("{}: expected a list of at least {} entries", what, min_size));
  }
  return node;
}

double Number(const std::string& file, const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) Fail(file, node, fmt::format("{}: expected a number", what));
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v)) {
    // a number too large for a double (1e400), or C's nan and inf: numbers, not finite ones
    const std::string& s = node.Scalar();
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    const bool non_finite = !s.empty() && end == s.c_str() + s.size() && !std::isfinite(d);
    Fail(file, node, fmt::format("{}: '{}' is not a {}number", what, s, non_finite ? "finite " : ""));
  }
  if (!std::isfinite(v)) Fail(file, node, fmt::format("{}: '{}' is not a finite number", what, node.Scalar()));
  return v;
}

double NumberIn(const std::string& file, const YAML::Node& node, std::string_view what, double lo, double hi) {
  const double v = Number(file, node, what);
  if (v < lo || v > hi) Fail(file, node, fmt::format("{}: {} is outside [{}, {}]", what, node.Scalar(), lo, hi));
  return v;
}

long long Integer(const std::string& file, const YAML::Node& node, std::string_view what, long long lo, long long hi) {
  if (!node.IsScalar()) Fail(file, node, fmt::format("{}: expected an integer", what));
  long long v = 0;
  if (!YAML::convert<long long>::decode(node, v)) {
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
  bool v = false;
  if (!YAML::convert<bool>::decode(node, v)) {
    Fail(file, node, fmt::format("{}: '{}' is not true or false", what, node.Scalar()));
  }
  return v;
}

std::vector<std::string> Strings(const std::string& file, const YAML::Node& node, std::string_view what) {
  if (!node.IsSequence()) Fail(file, node, fmt::format("{}: expected a list of names", what));
  std::vector<std::string> names;
  for (const auto& n : node) {
    if (!n.IsScalar()) Fail(file, n, fmt::format("{}: expected a list of names", what));
    names.push_back(n.Scalar());
  }
  return names;
}

bool Get(const std::string& file, const YAML::Node& map, std::string_view key, double* value, double lo, double hi) {
  const YAML::Node n = Field(map, key);
  if (!n.IsDefined()) return false;
  *value = NumberIn(file, n, key, lo, hi);
  return true;
}

bool Get(const std::string& file, const YAML::Node& map, std::string_view key, int* value, long long lo, long long hi) {
  const YAML::Node n = Field(map, key);
  if (!n.IsDefined()) return false;
  *value = static_cast<int>(Integer(file, n, key, lo, hi));
  return true;
}

bool Get(const std::string& file, const YAML::Node& map, std::string_view key, bool* value) {
  const YAML::Node n = Field(map, key);
  if (!n.IsDefined()) return false;
  *value = Bool(file, n, key);
  return true;
}

bool Get(const std::string& file, const YAML::Node& map, std::string_view key, std::string* value) {
  const YAML::Node n = Field(map, key);
  if (!n.IsDefined()) return false;
  *value = String(file, n, key);
  return true;
}

YAML::Node LoadText(const std::string& text, const std::string& file) {
  // the same cap as a file's: yaml-cpp's memory grows with the text (fuzzers and tests call this)
  if (text.size() > kMaxInputFileBytes) {
    throw InputError(
        file, 0,
        fmt::format("is {} bytes, over the {} MiB an input file may have", text.size(), kMaxInputFileBytes >> 20));
  }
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

std::string ReadTextFile(const std::string& path) { return ReadInputFile(path); }

YAML::Node LoadFile(const std::string& path) { return LoadText(ReadTextFile(path), path); }

}  // namespace mexi::yaml
