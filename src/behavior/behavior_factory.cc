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

std::vector<yaml::Key<BehaviorSpec>> BehaviorSpecKeys() {
  return {yaml::Required<BehaviorSpec>("name",
                                       [](const yaml::Slot& s, BehaviorSpec* spec) {
                                         spec->name = yaml::String(s.file, s.value, s.what);
                                         spec->name_line = yaml::LineOf(s.value);
                                       }),
          // the type defaults to the name
          yaml::Always<BehaviorSpec>("type",
                                     [](const yaml::Slot& s, BehaviorSpec* spec) {
                                       spec->type =
                                           s.value.IsDefined() ? yaml::String(s.file, s.value, s.what) : spec->name;
                                     }),
          yaml::Optional("gain", &BehaviorSpec::gain, 0.0, 1.0)};
}

std::string BehaviorWhere(const BehaviorSpec& spec) {
  return fmt::format("behaviour {} (type {})", spec.name, spec.type);
}

VoteMode ReadVoteMode(const yaml::Slot& s) {
  const std::string text = yaml::String(s.file, s.value, s.what);
  if (text == "cooperative") return VoteMode::kCooperative;
  if (text == "competitive") return VoteMode::kCompetitive;
  yaml::Fail(s.file, s.value, fmt::format("{}: '{}' is neither cooperative nor competitive", s.key, text));
}

std::size_t ReadServo(const std::string& file, const YAML::Node& node) {
  const std::string name = yaml::String(file, node, "a servo name");
  const auto index = ServoIndex(name);
  if (!index) yaml::Fail(file, node, fmt::format("unknown servo '{}'", name));
  return *index;
}

LedLevels ReadLedLevels(const yaml::Slot& s) {
  if (!s.value.IsSequence() || s.value.size() != kLedBlockCount) {
    yaml::Fail(
        s.file, s.value,
        fmt::format("{}: expected {} LED levels 0..255 (left brow inner..outer, then right)", s.key, kLedBlockCount));
  }
  return yaml::Vector<LedLevels>(s.file, s.value, s.what, kLedBlockCount, 0, 255);
}

}  // namespace mexi
