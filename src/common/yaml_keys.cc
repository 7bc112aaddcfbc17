#include "common/yaml_keys.h"

namespace mexi::yaml {

YAML::Node Slot::Require(std::string_view other_where) const {
  return yaml::Require(file, map, key, other_where.empty() ? where : other_where);
}

namespace internal {

std::optional<Slot> SlotOf(const Map& map, std::string_view key, Presence presence, std::string_view what) {
  const YAML::Node value =
      presence == Presence::kRequired ? Require(map.file, map.node, key, map.where) : Field(map.node, key);
  if (presence == Presence::kOptional && !value.IsDefined()) return std::nullopt;
  std::string label = what.empty() ? std::string(map.label_prefix) + std::string(key) : std::string(what);
  return Slot{map.file, map.node, map.where, key, std::move(label), value};
}

}  // namespace internal

}  // namespace mexi::yaml
