#include "behavior/behaviors/avoid_tux.h"

#include <algorithm>

namespace mexi {

AvoidTux::AvoidTux(const BehaviorSpec& spec) : Behavior(spec.name) {
  CheckBehaviorKeys(spec, {"vote_scale", "min_strength", "away_rad", "eye_avert_rad", "neck_pan_limit_rad",
                           "eye_pan_limit_rad", "neck_velocity_rad_s", "eye_velocity_rad_s", "mode"});
  const std::string& file = spec.file;
  const YAML::Node& n = spec.node;
  Params& p = params_;
  yaml::Get(file, n, "vote_scale", &p.vote_scale, 0.0, 100.0);
  yaml::Get(file, n, "min_strength", &p.min_strength, 0.0, 1.0);
  yaml::Get(file, n, "away_rad", &p.away_rad, 0.0, 3.2);
  yaml::Get(file, n, "eye_avert_rad", &p.eye_avert_rad, 0.0, 3.2);
  yaml::Get(file, n, "neck_pan_limit_rad", &p.neck_pan_limit_rad, 0.0, 3.2);
  yaml::Get(file, n, "eye_pan_limit_rad", &p.eye_pan_limit_rad, 0.0, 3.2);
  yaml::Get(file, n, "neck_velocity_rad_s", &p.neck_velocity_rad_s, 0.0, 100.0);
  yaml::Get(file, n, "eye_velocity_rad_s", &p.eye_velocity_rad_s, 0.0, 100.0);
  p.mode = ReadVoteMode(spec, "mode", p.mode);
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
