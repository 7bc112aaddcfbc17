#include "behavior/behaviors/expression_behavior.h"

#include <fmt/format.h>

namespace mexi {

namespace {
// pose and posture: servo_name: angle_rad, each servo in one of them only
void ReadPose(const yaml::Slot& s, std::array<bool, kServoCount>* in, ExpressionParams* p) {
  if (!s.value.IsMap()) yaml::Fail(s.file, s.value, fmt::format("{}: expected a mapping servo_name: angle_rad", s.key));
  for (const auto& kv : s.value) {
    const std::size_t servo = ReadServo(s.file, kv.first);
    if (p->in_pose[servo] || p->in_posture[servo]) {
      yaml::Fail(s.file, kv.first, fmt::format("servo '{}' appears twice in pose/posture", kServoNames[servo]));
    }
    p->angle_rad[servo] = yaml::NumberIn(s.file, kv.second, fmt::format("{}.{}", s.key, kServoNames[servo]), -3.2, 3.2);
    (*in)[servo] = true;
  }
}

// the eyebrow pattern; without one the expression has no say on the eyebrows
void ReadLeds(const yaml::Slot& s, ExpressionParams* p) {
  if (s.value.IsDefined()) {
    p->leds = ReadLedLevels(s);
  } else {
    p->led_vote = 0.0;
  }
}
}  // namespace

ExpressionBehavior::ExpressionBehavior(const BehaviorSpec& spec) : Behavior(spec.name) {
  using P = ExpressionParams;
  const yaml::Key<P> keys[] = {
      yaml::Optional("vote", &P::vote, 0.0, 1.0),
      yaml::Optional("posture_vote", &P::posture_vote, 0.0, 1.0),
      yaml::Optional("led_vote", &P::led_vote, 0.0, 1.0),
      yaml::Optional("velocity_rad_s", &P::velocity_rad_s, 0.0, 100.0),
      VoteModeKey("mode", &P::mode),
      yaml::Optional<P>("pose", [](const yaml::Slot& s, P* p) { ReadPose(s, &p->in_pose, p); }),
      yaml::Optional<P>("posture", [](const yaml::Slot& s, P* p) { ReadPose(s, &p->in_posture, p); }),
      yaml::Always<P>("leds", ReadLeds)};
  ReadBehaviorKeys(spec, keys, &params_);
}

void ExpressionBehavior::Compute(const BehaviorInput& /*in*/, BehaviorOutput* out) {
  for (std::size_t s = 0; s < kServoCount; ++s) {
    if (!params_.in_pose[s] && !params_.in_posture[s]) continue;
    ServoVote& sv = out->servo[s];
    sv.nominal_rad = params_.angle_rad[s];
    sv.vote = params_.in_pose[s] ? params_.vote : params_.posture_vote;
    sv.mode = params_.mode;
    sv.velocity_rad_s = params_.velocity_rad_s;
  }
  out->led_vote = params_.led_vote;
  out->led_level = params_.leds;
}

}  // namespace mexi
