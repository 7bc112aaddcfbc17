#include "behavior/behavior_system.h"

#include <algorithm>

#include <fmt/format.h>

#include "common/input_error.h"

namespace mexi {

BehaviorSystemConfig ParseBehaviorSystemConfig(const YAML::Node& root, const std::string& file) {
  yaml::CheckKeys(file, root, "behavior config", {"behaviors"});
  const YAML::Node list = yaml::List(file, yaml::Require(file, root, "behaviors", "behavior config"), "behaviors", 1);
  BehaviorSystemConfig config;
  for (const auto& entry : list) {
    if (!entry.IsMap()) yaml::Fail(file, entry, "behaviors: an entry must be a mapping (key: value)");
    BehaviorSpec spec;
    spec.file = file;
    spec.node = static_cast<const YAML::Node&>(entry);
    spec.name = yaml::String(file, yaml::Require(file, entry, "name", "a behaviour"), "name");
    spec.type = spec.name;
    yaml::Get(file, entry, "type", &spec.type);
    yaml::Get(file, entry, "gain", &spec.gain, 0.0, 1.0);
    for (const auto& other : config.behaviors) {
      if (other.name == spec.name) {
        yaml::Fail(file, entry["name"], fmt::format("behaviour '{}' is listed twice", spec.name));
      }
    }
    config.behaviors.push_back(std::move(spec));
  }
  return config;
}

BehaviorSystemConfig LoadBehaviorSystemConfig(const std::string& path) {
  return ParseBehaviorSystemConfig(yaml::LoadFile(path), path);
}

BehaviorSystem::BehaviorSystem(const BehaviorSystemConfig& config, const BehaviorFactory& factory)
    : outputs_(config.behaviors.size()), accumulator_(config.behaviors.size()) {
  for (const BehaviorSpec& spec : config.behaviors) {
    if (!factory.Has(spec.type)) {
      yaml::Fail(spec.file, spec.node, fmt::format("unknown behaviour type '{}'", spec.type));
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
