#include "behavior/behaviors/tracking_behavior.h"

#include <algorithm>

namespace mexi {

TrackingParams ReadTrackingParams(const BehaviorSpec& spec, const TrackingParams& d) {
  CheckBehaviorKeys(spec, {"vote_scale", "min_strength", "neck_pan_gain", "neck_tilt_gain", "eye_pan_gain",
                           "eye_tilt_gain", "neck_velocity_rad_s", "eye_velocity_rad_s", "neck_pan_limit_rad",
                           "neck_tilt_limit_rad", "eye_pan_limit_rad", "eye_tilt_limit_rad", "mode"});
  const std::string& file = spec.file;
  const YAML::Node& n = spec.node;
  TrackingParams p = d;
  yaml::Get(file, n, "vote_scale", &p.vote_scale, 0.0, 100.0);
  yaml::Get(file, n, "min_strength", &p.min_strength, 0.0, 1.0);
  yaml::Get(file, n, "neck_pan_gain", &p.neck_pan_gain, 0.0, 10.0);
  yaml::Get(file, n, "neck_tilt_gain", &p.neck_tilt_gain, 0.0, 10.0);
  yaml::Get(file, n, "eye_pan_gain", &p.eye_pan_gain, 0.0, 10.0);
  yaml::Get(file, n, "eye_tilt_gain", &p.eye_tilt_gain, 0.0, 10.0);
  yaml::Get(file, n, "neck_velocity_rad_s", &p.neck_velocity_rad_s, 0.0, 100.0);
  yaml::Get(file, n, "eye_velocity_rad_s", &p.eye_velocity_rad_s, 0.0, 100.0);
  yaml::Get(file, n, "neck_pan_limit_rad", &p.neck_pan_limit_rad, 0.0, 3.2);
  yaml::Get(file, n, "neck_tilt_limit_rad", &p.neck_tilt_limit_rad, 0.0, 3.2);
  yaml::Get(file, n, "eye_pan_limit_rad", &p.eye_pan_limit_rad, 0.0, 3.2);
  yaml::Get(file, n, "eye_tilt_limit_rad", &p.eye_tilt_limit_rad, 0.0, 3.2);
  p.mode = ReadVoteMode(spec, "mode", d.mode);
  return p;
}

TrackingBehavior::TrackingBehavior(const BehaviorSpec& spec, PerceptType type, const TrackingParams& defaults)
    : Behavior(spec.name), type_(type), params_(ReadTrackingParams(spec, defaults)) {}

void TrackingBehavior::Compute(const BehaviorInput& in, BehaviorOutput* out) {
  const Percept* p = in.percepts->Strongest(type_);
  if (p == nullptr || p->strength <= params_.min_strength) return;
  const double vote = std::clamp(params_.vote_scale * p->strength, 0.0, 1.0);
  if (!(vote > 0.0)) return;

  const auto set = [&](Servo s, double target_rad, double limit_rad, double velocity_rad_s) {
    ServoVote& sv = out->servo[Index(s)];
    sv.nominal_rad = std::clamp(target_rad, -limit_rad, limit_rad);
    sv.vote = vote;
    sv.mode = params_.mode;
    sv.velocity_rad_s = velocity_rad_s;
  };
  const TrackingParams& k = params_;
  // the neck closes the head-relative error step by step; the eyes look straight at it
  if (k.neck_pan_gain > 0.0) {
    set(Servo::kNeckPan, in.position_rad[Index(Servo::kNeckPan)] + k.neck_pan_gain * p->azimuth_rad,
        k.neck_pan_limit_rad, k.neck_velocity_rad_s);
  }
  if (k.neck_tilt_gain > 0.0) {
    set(Servo::kNeckTilt, in.position_rad[Index(Servo::kNeckTilt)] + k.neck_tilt_gain * p->elevation_rad,
        k.neck_tilt_limit_rad, k.neck_velocity_rad_s);
  }
  if (k.eye_pan_gain > 0.0) {
    const double pan = k.eye_pan_gain * p->azimuth_rad;
    set(Servo::kEyeLeftPan, pan, k.eye_pan_limit_rad, k.eye_velocity_rad_s);
    set(Servo::kEyeRightPan, pan, k.eye_pan_limit_rad, k.eye_velocity_rad_s);
  }
  if (k.eye_tilt_gain > 0.0) {
    const double tilt = k.eye_tilt_gain * p->elevation_rad;
    set(Servo::kEyeLeftTilt, tilt, k.eye_tilt_limit_rad, k.eye_velocity_rad_s);
    set(Servo::kEyeRightTilt, tilt, k.eye_tilt_limit_rad, k.eye_velocity_rad_s);
  }
}

}  // namespace mexi
