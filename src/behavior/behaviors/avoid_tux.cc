#include "behavior/behaviors/avoid_tux.h"

#include <algorithm>

namespace mexi {

AvoidTux::AvoidTux(const BehaviorSpec& spec) : Behavior(spec.name) {
  const yaml::Key<Params> keys[] = {yaml::Optional("vote_scale", &Params::vote_scale, 0.0, 100.0),
                                    yaml::Optional("min_strength", &Params::min_strength, 0.0, 1.0),
                                    yaml::Optional("away_rad", &Params::away_rad, 0.0, 3.2),
                                    yaml::Optional("eye_avert_rad", &Params::eye_avert_rad, 0.0, 3.2),
                                    yaml::Optional("neck_pan_limit_rad", &Params::neck_pan_limit_rad, 0.0, 3.2),
                                    yaml::Optional("eye_pan_limit_rad", &Params::eye_pan_limit_rad, 0.0, 3.2),
                                    yaml::Optional("neck_velocity_rad_s", &Params::neck_velocity_rad_s, 0.0, 100.0),
                                    yaml::Optional("eye_velocity_rad_s", &Params::eye_velocity_rad_s, 0.0, 100.0),
                                    VoteModeKey("mode", &Params::mode)};
  ReadBehaviorKeys(spec, keys, &params_);
}

void AvoidTux::Compute(const BehaviorInput& in, BehaviorOutput* out) {
  const Percept* tux = in.percepts->Strongest(PerceptType::kTux);
  if (tux == nullptr || tux->strength <= params_.min_strength) return;
  const double vote = std::clamp(params_.vote_scale * tux->strength, 0.0, 1.0);
  if (!(vote > 0.0)) return;

  // tux's direction relative to the neck base; turn to the other side of it
  const double tux_dir_rad = in.position_rad[Index(Servo::kNeckPan)] + tux->azimuth_rad;
  const double side = tux_dir_rad >= 0.0 ? 1.0 : -1.0;
  const auto set = [&](Servo s, double target_rad, double limit_rad, double velocity_rad_s) {
    ServoVote& sv = out->servo[Index(s)];
    sv.nominal_rad = std::clamp(target_rad, -limit_rad, limit_rad);
    sv.vote = vote;
    sv.mode = params_.mode;
    sv.velocity_rad_s = velocity_rad_s;
  };
  set(Servo::kNeckPan, tux_dir_rad - side * params_.away_rad, params_.neck_pan_limit_rad, params_.neck_velocity_rad_s);
  set(Servo::kEyeLeftPan, -side * params_.eye_avert_rad, params_.eye_pan_limit_rad, params_.eye_velocity_rad_s);
  set(Servo::kEyeRightPan, -side * params_.eye_avert_rad, params_.eye_pan_limit_rad, params_.eye_velocity_rad_s);
}

}  // namespace mexi
