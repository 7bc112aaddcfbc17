#include "behavior/behavior_system.h"

#include <algorithm>

#include <fmt/format.h>

#include "common/input_error.h"

namespace mexi {

BehaviorSystemConfig ParseBehaviorSystemConfig(const YAML::Node& root, const YamlSource& source) {
  if (!root || !root.IsMap()) throw InputError(source.file, 0, "expected a map with 'behaviors'");
  CheckMapKeys(source, root, "behavior config", {"behaviors"});
  const YAML::Node list = root["behaviors"];
  if (!list || !list.IsSequence() || list.size() == 0) {
    FailAt(source, list ? list : root, "'behaviors' must be a non-empty list");
  }
  BehaviorSystemConfig config;
  for (const auto& entry : list) {
    if (!entry.IsMap()) FailAt(source, entry, "a behaviour entry must be a map");
    BehaviorSpec spec;
    spec.source = source;
    spec.node = static_cast<const YAML::Node&>(entry);
    spec.name = ReadRequiredString(source, entry, "name");
    spec.type = ReadString(source, entry, "type", spec.name);
    spec.gain = ReadDouble(source, entry, "gain", 1.0, 0.0, 1.0);
    for (const auto& other : config.behaviors) {
      if (other.name == spec.name) {
        FailAt(source, entry["name"], fmt::format("behaviour '{}' is listed twice", spec.name));
      }
    }
    config.behaviors.push_back(std::move(spec));
  }
  return config;
}

BehaviorSystemConfig LoadBehaviorSystemConfig(const std::string& path) {
  return ParseBehaviorSystemConfig(LoadYamlFile(path), YamlSource{path});
}

BehaviorSystem::BehaviorSystem(const BehaviorSystemConfig& config, const BehaviorFactory& factory)
    : outputs_(config.behaviors.size()), accumulator_(config.behaviors.size()) {
  for (const BehaviorSpec& spec : config.behaviors) {
    if (!factory.Has(spec.type)) {
      FailAt(spec.source, spec.node, fmt::format("unknown behaviour type '{}'", spec.type));
    }
    behaviors_.push_back(factory.Create(spec));
    gains_.push_back(spec.gain);
  }
}

std::optional<std::size_t> BehaviorSystem::Find(std::string_view name) const {
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    if (behaviors_[b]->name() == name) return b;
  }
  return std::nullopt;
}

std::vector<std::string> BehaviorSystem::Names() const {
  std::vector<std::string> names;
  for (const auto& b : behaviors_) names.push_back(b->name());
  return names;
}

void BehaviorSystem::set_gain(std::size_t b, double gain) { gains_[b] = std::clamp(gain, 0.0, 1.0); }

void BehaviorSystem::Tick(const BehaviorInput& in) {
  for (double& g : gains_) g = std::clamp(g, 0.0, 1.0);
  for (std::size_t b = 0; b < behaviors_.size(); ++b) behaviors_[b]->Tick(in, &outputs_[b]);
  accumulator_.Accumulate(outputs_, gains_);
}

}  // namespace mexi
