#pragma once
// Behaviours are registered by type name (BehaviorTree.CPP-style); the Behavior System
// builds one instance per config entry. A new behaviour is one class, one Register line in
// behavior_factory.cc and one entry in config/behavior.yaml.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "behavior/behavior.h"
#include "common/yaml_fields.h"

namespace mexi {

/// One `behaviors:` entry of config/behavior.yaml.
struct BehaviorSpec {
  std::string name;   // instance name (trace, Emotion Engine)
  std::string type;   // registered class; defaults to name
  double gain = 1.0;  // initial gain g[b]
  YAML::Node node;    // the whole entry; the behaviour reads its own keys (common/yaml_fields.h)
  std::string file;   // the config file, for errors

  /// Keys every entry may carry besides the behaviour's own.
  static constexpr std::string_view kCommonKeys[] = {"name", "type", "gain"};
};

using BehaviorCreator = std::function<std::unique_ptr<Behavior>(const BehaviorSpec&)>;

/// Maps type names to creators. Registering an existing name replaces it (test doubles).
class BehaviorFactory {
 public:
  void Register(const std::string& type, BehaviorCreator creator);

  template <class T>
  void Register(const std::string& type) {
    Register(type, [](const BehaviorSpec& spec) { return std::make_unique<T>(spec); });
  }

  bool Has(const std::string& type) const { return creators_.count(type) > 0; }

  /// @throws InputError (at the entry's line) for an unknown type or bad parameters.
  std::unique_ptr<Behavior> Create(const BehaviorSpec& spec) const;

 private:
  std::map<std::string, BehaviorCreator, std::less<>> creators_;
};

/// A factory with every built-in behaviour (LookAround, FollowFace, FollowToy, TurnToSound,
/// AvoidTux, Smile, LookSad, LookAngry, LookDisgusted, Neutral, Speak).
BehaviorFactory MakeDefaultBehaviorFactory();

// helpers for behaviour constructors

/// Throws unless spec.node is a map and every key is a common key or in `own`.
void CheckBehaviorKeys(const BehaviorSpec& spec, std::initializer_list<std::string_view> own);

/// Reads spec.node[key] as "cooperative" | "competitive", or `fallback`.
VoteMode ReadVoteMode(const BehaviorSpec& spec, const char* key, VoteMode fallback);

/// Resolves a servo name (SPEC §2) at `node`.
std::size_t ReadServo(const std::string& file, const YAML::Node& node);

/// Reads spec.node[key] as kLedBlockCount levels in 0..255, or all zero when absent.
LedLevels ReadLedLevels(const BehaviorSpec& spec, const char* key);

}  // namespace mexi
