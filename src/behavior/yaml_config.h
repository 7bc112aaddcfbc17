#pragma once
// Small helpers to read plain config structs from yaml-cpp nodes with errors that name the
// file and the 1-based line (InputError). Used by the behaviour and emotion configs.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <string_view>

namespace mexi {

/// The file a config node came from; carried so that errors can name it.
struct YamlSource {
  std::string file;
};

/// Throws InputError at `node`'s line.
[[noreturn]] void FailAt(const YamlSource& src, const YAML::Node& node, const std::string& what);

/// Throws unless `node` is a map whose keys are all in `allowed` (catches typos).
void CheckMapKeys(const YamlSource& src, const YAML::Node& node, std::string_view what,
                  std::initializer_list<std::string_view> allowed);

/// Reads a scalar node as a double in [lo, hi]; `what` names it in errors.
double ReadNodeDouble(const YamlSource& src, const YAML::Node& node, const char* what, double lo,
                      double hi);

/// Reads map[key] as a double in [lo, hi], or `fallback` when the key is absent.
double ReadDouble(const YamlSource& src, const YAML::Node& map, const char* key, double fallback,
                  double lo, double hi);

/// Reads map[key] as a double in [lo, hi]; the key is required.
double ReadRequiredDouble(const YamlSource& src, const YAML::Node& map, const char* key,
                          double lo, double hi);

/// Reads map[key] as a string, or `fallback` when absent.
std::string ReadString(const YamlSource& src, const YAML::Node& map, const char* key,
                       const std::string& fallback);

/// Reads map[key] as a string; the key is required.
std::string ReadRequiredString(const YamlSource& src, const YAML::Node& map, const char* key);

/// Loads a whole YAML file; a missing file or a syntax error becomes InputError.
YAML::Node LoadYamlFile(const std::string& path);

/// Parses YAML text; `file` names it in errors.
YAML::Node LoadYamlText(const std::string& text, const std::string& file);

}  // namespace mexi
