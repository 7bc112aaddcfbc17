#include "behavior/behaviors/tracking_behavior.h"

#include <algorithm>

namespace mexi {

TrackingParams ReadTrackingParams(const BehaviorSpec& spec, const TrackingParams& d) {
  using P = TrackingParams;
  const yaml::Key<P> keys[] = {yaml::Optional("vote_scale", &P::vote_scale, 0.0, 100.0),
                               yaml::Optional("min_strength", &P::min_strength, 0.0, 1.0),
                               yaml::Optional("neck_pan_gain", &P::neck_pan_gain, 0.0, 10.0),
                               yaml::Optional("neck_tilt_gain", &P::neck_tilt_gain, 0.0, 10.0),
                               yaml::Optional("eye_pan_gain", &P::eye_pan_gain, 0.0, 10.0),
                               yaml::Optional("eye_tilt_gain", &P::eye_tilt_gain, 0.0, 10.0),
                               yaml::Optional("neck_velocity_rad_s", &P::neck_velocity_rad_s, 0.0, 100.0),
                               yaml::Optional("eye_velocity_rad_s", &P::eye_velocity_rad_s, 0.0, 100.0),
                               yaml::Optional("neck_pan_limit_rad", &P::neck_pan_limit_rad, 0.0, 3.2),
                               yaml::Optional("neck_tilt_limit_rad", &P::neck_tilt_limit_rad, 0.0, 3.2),
                               yaml::Optional("eye_pan_limit_rad", &P::eye_pan_limit_rad, 0.0, 3.2),
                               yaml::Optional("eye_tilt_limit_rad", &P::eye_tilt_limit_rad, 0.0, 3.2),
                               VoteModeKey("mode", &P::mode)};
  TrackingParams p = d;
  ReadBehaviorKeys(spec, keys, &p);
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
