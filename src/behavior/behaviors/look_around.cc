#include "behavior/behaviors/look_around.h"

#include <cmath>
#include <numbers>

namespace mexi {

LookAround::LookAround(const BehaviorSpec& spec) : Behavior(spec.name) {
  CheckBehaviorKeys(spec, {"vote", "velocity_rad_s", "mode", "motions"});
  const YamlSource& src = spec.source;
  params_.vote = ReadDouble(src, spec.node, "vote", params_.vote, 0.0, 1.0);
  params_.velocity_rad_s = ReadDouble(src, spec.node, "velocity_rad_s", params_.velocity_rad_s, 0.0, 100.0);
  params_.mode = ReadVoteMode(spec, "mode", params_.mode);
  const YAML::Node motions = spec.node["motions"];
  if (!motions || !motions.IsSequence() || motions.size() == 0) {
    FailAt(src, motions ? motions : spec.node, "LookAround needs a non-empty 'motions' list");
  }
  for (const auto& m : motions) {
    CheckMapKeys(src, m, "a LookAround motion", {"servos", "amplitude_rad", "period_s", "phase_rad"});
    Motion motion;
    const YAML::Node servos = m["servos"];
    if (!servos || !servos.IsSequence() || servos.size() == 0) {
      FailAt(src, m, "a motion needs a non-empty 'servos' list");
    }
    for (const auto& s : servos) motion.servos.push_back(ReadServo(src, s));
    motion.amplitude_rad = ReadRequiredDouble(src, m, "amplitude_rad", 0.0, 3.2);
    motion.period_s = ReadRequiredDouble(src, m, "period_s", 1e-3, 1e6);
    motion.phase_rad = ReadDouble(src, m, "phase_rad", 0.0, -100.0, 100.0);
    for (std::size_t s : motion.servos) voted_[s] = true;
    params_.motions.push_back(std::move(motion));
  }
}

void LookAround::Compute(const BehaviorInput& in, BehaviorOutput* out) {
  for (std::size_t s = 0; s < kServoCount; ++s) {
    if (!voted_[s]) continue;
    out->servo[s].vote = params_.vote;
    out->servo[s].mode = params_.mode;
    out->servo[s].velocity_rad_s = params_.velocity_rad_s;
  }
  // a pure function of time: the same run gives the same gaze path
  for (const Motion& m : params_.motions) {
    const double value =
        m.amplitude_rad * std::sin(2.0 * std::numbers::pi * in.t_s / m.period_s + m.phase_rad);
    for (std::size_t s : m.servos) out->servo[s].nominal_rad += value;
  }
}

}  // namespace mexi
