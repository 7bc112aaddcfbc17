#include "behavior/behaviors/look_around.h"

#include <cmath>
#include <numbers>

namespace mexi {

namespace {

using Motion = LookAround::Motion;

std::vector<yaml::Key<Motion>> MotionKeys() {
  return {yaml::Required<Motion>("servos",
                                 [](const yaml::Slot& s, Motion* m) {
                                   for (const auto& servo : yaml::List(s.file, s.value, s.what, 1)) {
                                     m->servos.push_back(ReadServo(s.file, servo));
                                   }
                                 }),
          yaml::Required("amplitude_rad", &Motion::amplitude_rad, 0.0, 3.2),
          yaml::Required("period_s", &Motion::period_s, 1e-3, 1e6),
          yaml::Optional("phase_rad", &Motion::phase_rad, -100.0, 100.0)};
}

void ReadMotions(const yaml::Slot& s, LookAround::Params* p) {
  const std::vector<yaml::Key<Motion>> keys = MotionKeys();
  for (const auto& node : yaml::List(s.file, s.Require("LookAround"), s.what, 1)) {
    Motion motion;
    yaml::Read({s.file, node, "a LookAround motion"}, keys, &motion);
    p->motions.push_back(std::move(motion));
  }
}

}  // namespace

LookAround::LookAround(const BehaviorSpec& spec) : Behavior(spec.name) {
  const yaml::Key<Params> keys[] = {yaml::Optional("vote", &Params::vote, 0.0, 1.0),
                                    yaml::Optional("velocity_rad_s", &Params::velocity_rad_s, 0.0, 100.0),
                                    VoteModeKey("mode", &Params::mode), yaml::Always<Params>("motions", ReadMotions)};
  ReadBehaviorKeys(spec, keys, &params_);
  for (const Motion& m : params_.motions) {
    for (std::size_t s : m.servos) voted_[s] = true;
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
