#include "behavior/behaviors/look_around.h"

#include <cmath>
#include <numbers>

namespace mexi {

LookAround::LookAround(const BehaviorSpec& spec) : Behavior(spec.name) {
  CheckBehaviorKeys(spec, {"vote", "velocity_rad_s", "mode", "motions"});
  const std::string& file = spec.file;
  yaml::Get(file, spec.node, "vote", &params_.vote, 0.0, 1.0);
  yaml::Get(file, spec.node, "velocity_rad_s", &params_.velocity_rad_s, 0.0, 100.0);
  params_.mode = ReadVoteMode(spec, "mode", params_.mode);
  const YAML::Node motions = yaml::List(file, yaml::Require(file, spec.node, "motions", "LookAround"), "motions", 1);
  for (const auto& m : motions) {
    yaml::CheckKeys(file, m, "a LookAround motion", {"servos", "amplitude_rad", "period_s", "phase_rad"});
    Motion motion;
    const YAML::Node servos = yaml::List(file, yaml::Require(file, m, "servos", "a LookAround motion"), "servos", 1);
    for (const auto& s : servos) motion.servos.push_back(ReadServo(file, s));
    motion.amplitude_rad =
        yaml::NumberIn(file, yaml::Require(file, m, "amplitude_rad", "a LookAround motion"), "amplitude_rad", 0.0, 3.2);
    motion.period_s =
        yaml::NumberIn(file, yaml::Require(file, m, "period_s", "a LookAround motion"), "period_s", 1e-3, 1e6);
    yaml::Get(file, m, "phase_rad", &motion.phase_rad, -100.0, 100.0);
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
    const double value = m.amplitude_rad * std::sin(2.0 * std::numbers::pi * in.t_s / m.period_s + m.phase_rad);
    for (std::size_t s : m.servos) out->servo[s].nominal_rad += value;
  }
}

}  // namespace mexi
