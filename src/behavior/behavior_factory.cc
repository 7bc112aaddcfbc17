#include "behavior/behavior_factory.h"

#include <fmt/format.h>

#include "behavior/behaviors/avoid_tux.h"
#include "behavior/behaviors/follow_face.h"
#include "behavior/behaviors/follow_toy.h"
#include "behavior/behaviors/look_angry.h"
#include "behavior/behaviors/look_around.h"
#include "behavior/behaviors/look_disgusted.h"
#include "behavior/behaviors/look_sad.h"
#include "behavior/behaviors/neutral.h"
#include "behavior/behaviors/smile.h"
#include "behavior/behaviors/turn_to_sound.h"

namespace mexi {

void BehaviorFactory::Register(const std::string& type, BehaviorCreator creator) {
  creators_[type] = std::move(creator);
}

std::unique_ptr<Behavior> BehaviorFactory::Create(const BehaviorSpec& spec) const {
  const auto it = creators_.find(spec.type);
  if (it == creators_.end()) {
    std::string known;
    for (const auto& [name, creator] : creators_) known += (known.empty() ? "" : ", ") + name;
    FailAt(spec.source, spec.node,
           fmt::format("unknown behaviour type '{}' (known: {})", spec.type, known));
  }
  return it->second(spec);
}

BehaviorFactory MakeDefaultBehaviorFactory() {
  BehaviorFactory f;
  f.Register<LookAround>("LookAround");
  f.Register<FollowFace>("FollowFace");
  f.Register<FollowToy>("FollowToy");
  f.Register<TurnToSound>("TurnToSound");
  f.Register<AvoidTux>("AvoidTux");
  f.Register<Smile>("Smile");
  f.Register<LookSad>("LookSad");
  f.Register<LookAngry>("LookAngry");
  f.Register<LookDisgusted>("LookDisgusted");
  f.Register<Neutral>("Neutral");
  return f;
}

void CheckBehaviorKeys(const BehaviorSpec& spec, std::initializer_list<std::string_view> own) {
  if (!spec.node.IsMap()) FailAt(spec.source, spec.node, "a behaviour entry must be a map");
  for (const auto& kv : spec.node) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (std::string_view k : BehaviorSpec::kCommonKeys) known = known || k == key;
    for (std::string_view k : own) known = known || k == key;
    if (!known) {
      FailAt(spec.source, kv.first,
             fmt::format("unknown key '{}' for behaviour {} (type {})", key, spec.name, spec.type));
    }
  }
}

VoteMode ReadVoteMode(const BehaviorSpec& spec, const char* key, VoteMode fallback) {
  const YAML::Node node = spec.node[key];
  if (!node) return fallback;
  if (!node.IsScalar()) FailAt(spec.source, node, fmt::format("'{}' must be a string", key));
  const std::string text = node.as<std::string>();
  if (text == "cooperative") return VoteMode::kCooperative;
  if (text == "competitive") return VoteMode::kCompetitive;
  FailAt(spec.source, node,
         fmt::format("'{}' must be cooperative or competitive, not '{}'", key, text));
}

std::size_t ReadServo(const YamlSource& src, const YAML::Node& node) {
  if (!node.IsScalar()) FailAt(src, node, "a servo name must be a string");
  const std::string name = node.as<std::string>();
  const auto index = ServoIndex(name);
  if (!index) FailAt(src, node, fmt::format("unknown servo '{}'", name));
  return *index;
}

LedLevels ReadLedLevels(const BehaviorSpec& spec, const char* key) {
  LedLevels levels{};
  const YAML::Node node = spec.node[key];
  if (!node) return levels;
  if (!node.IsSequence() || node.size() != kLedBlockCount) {
    FailAt(spec.source, node,
           fmt::format("'{}' must list {} LED levels (left brow inner..outer, then right)", key,
                       kLedBlockCount));
  }
  for (std::size_t i = 0; i < kLedBlockCount; ++i) {
    int level = -1;
    try {
      level = node[i].as<int>();
    } catch (const YAML::Exception&) {
    }
    if (level < 0 || level > 255) FailAt(spec.source, node[i], "an LED level must be 0..255");
    levels[i] = static_cast<std::uint8_t>(level);
  }
  return levels;
}

}  // namespace mexi
