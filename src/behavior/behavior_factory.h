#pragma once
// Behaviours are registered by type name (BehaviorTree.CPP-style); the Behavior System
// builds one instance per config entry. A new behaviour is one class, one Register line in
// behavior_factory.cc and one entry in config/behavior.yaml.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "behavior/behavior.h"
#include "common/yaml_keys.h"

namespace mexi {

/// One `behaviors:` entry of config/behavior.yaml.
struct BehaviorSpec {
  std::string name;   // instance name (trace, Emotion Engine)
  std::string type;   // registered class; defaults to name
  double gain = 1.0;  // initial gain g[b]
  YAML::Node node;    // the whole entry; the behaviour reads its own keys (ReadBehaviorKeys)
  std::string file;   // the config file, for errors
  int name_line = 0;  // where its name is, for errors about the entry
};

/// The keys every entry may carry besides the behaviour's own (name, type, gain).
std::vector<yaml::Key<BehaviorSpec>> BehaviorSpecKeys();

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

/// "behaviour <name> (type <type>)": how errors name an entry.
std::string BehaviorWhere(const BehaviorSpec& spec);

/// Refuses a key of spec.node that is neither common (BehaviorSpecKeys) nor in `own`, then
/// reads `own` into *params.
template <typename T>
void ReadBehaviorKeys(const BehaviorSpec& spec, std::type_identity_t<std::span<const yaml::Key<T>>> own, T* params) {
  const std::string where = BehaviorWhere(spec);
  yaml::CheckKeys(spec.file, spec.node, where, yaml::Names(BehaviorSpecKeys()), yaml::Names(own));
  yaml::ReadKeys({spec.file, spec.node, where}, own, params);
}

/// The value as "cooperative" | "competitive".
VoteMode ReadVoteMode(const yaml::Slot& s);

/// An optional vote mode key, read into out->*member.
template <typename T>
yaml::Key<T> VoteModeKey(std::string_view key, VoteMode T::*member) {
  return yaml::Optional<T>(key, [member](const yaml::Slot& s, T* out) { out->*member = ReadVoteMode(s); });
}

/// Resolves a servo name (SPEC §2) at `node`.
std::size_t ReadServo(const std::string& file, const YAML::Node& node);

/// The value as kLedBlockCount levels in 0..255.
LedLevels ReadLedLevels(const yaml::Slot& s);

}  // namespace mexi
