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
#include "behavior/behaviors/speak.h"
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
    yaml::Fail(spec.file, spec.node, fmt::format("unknown behaviour type '{}' (known: {})", spec.type, known));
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
  f.Register<Speak>("Speak");
  return f;
}

void CheckBehaviorKeys(const BehaviorSpec& spec, std::initializer_list<std::string_view> own) {
  yaml::CheckKeys(spec.file, spec.node, fmt::format("behaviour {} (type {})", spec.name, spec.type),
                  BehaviorSpec::kCommonKeys, std::span<const std::string_view>(own.begin(), own.size()));
}

VoteMode ReadVoteMode(const BehaviorSpec& spec, const char* key, VoteMode fallback) {
  std::string text;
  if (!yaml::Get(spec.file, spec.node, key, &text)) return fallback;
  if (text == "cooperative") return VoteMode::kCooperative;
  if (text == "competitive") return VoteMode::kCompetitive;
  yaml::Fail(spec.file, spec.node[key], fmt::format("{}: '{}' is neither cooperative nor competitive", key, text));
}

std::size_t ReadServo(const std::string& file, const YAML::Node& node) {
  const std::string name = yaml::String(file, node, "a servo name");
  const auto index = ServoIndex(name);
  if (!index) yaml::Fail(file, node, fmt::format("unknown servo '{}'", name));
  return *index;
}

LedLevels ReadLedLevels(const BehaviorSpec& spec, const char* key) {
  LedLevels levels{};
  const YAML::Node node = yaml::Field(spec.node, key);
  if (!node.IsDefined()) return levels;
  if (!node.IsSequence() || node.size() != kLedBlockCount) {
    yaml::Fail(
        spec.file, node,
        fmt::format("{}: expected {} LED levels 0..255 (left brow inner..outer, then right)", key, kLedBlockCount));
  }
  return yaml::Vector<LedLevels>(spec.file, node, key, kLedBlockCount, 0, 255);
}

}  // namespace mexi
