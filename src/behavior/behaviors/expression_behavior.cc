#include "behavior/behaviors/expression_behavior.h"

#include <fmt/format.h>

namespace mexi {

namespace {
void ReadPose(const BehaviorSpec& spec, const char* key, std::array<bool, kServoCount>* in, ExpressionParams* p) {
  const YAML::Node node = spec.node[key];
  if (!node) return;
  if (!node.IsMap()) yaml::Fail(spec.file, node, fmt::format("{}: expected a mapping servo_name: angle_rad", key));
  for (const auto& kv : node) {
    const std::size_t s = ReadServo(spec.file, kv.first);
    if (p->in_pose[s] || p->in_posture[s]) {
      yaml::Fail(spec.file, kv.first, fmt::format("servo '{}' appears twice in pose/posture", kServoNames[s]));
    }
    p->angle_rad[s] = yaml::NumberIn(spec.file, kv.second, fmt::format("{}.{}", key, kServoNames[s]), -3.2, 3.2);
    (*in)[s] = true;
  }
}
}  // namespace

ExpressionBehavior::ExpressionBehavior(const BehaviorSpec& spec) : Behavior(spec.name) {
  CheckBehaviorKeys(spec, {"vote", "posture_vote", "led_vote", "velocity_rad_s", "mode", "pose", "posture", "leds"});
  const std::string& file = spec.file;
  ExpressionParams& p = params_;
  yaml::Get(file, spec.node, "vote", &p.vote, 0.0, 1.0);
  yaml::Get(file, spec.node, "posture_vote", &p.posture_vote, 0.0, 1.0);
  yaml::Get(file, spec.node, "led_vote", &p.led_vote, 0.0, 1.0);
  yaml::Get(file, spec.node, "velocity_rad_s", &p.velocity_rad_s, 0.0, 100.0);
  p.mode = ReadVoteMode(spec, "mode", p.mode);
  ReadPose(spec, "pose", &p.in_pose, &p);
  ReadPose(spec, "posture", &p.in_posture, &p);
  if (spec.node["leds"]) {
    p.leds = ReadLedLevels(spec, "leds");
  } else {
    p.led_vote = 0.0;  // no pattern: no say on the eyebrows
  }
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
