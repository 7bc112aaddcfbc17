#pragma once
// Shared base of the behaviours that turn neck and eyes towards the strongest percept of
// one type (FollowFace, FollowToy, TurnToSound). Vote = the percept's strength (scaled).

#include "behavior/behavior.h"
#include "behavior/behavior_factory.h"

namespace mexi {

/// Parameters of a tracking behaviour (config keys of the same names).
struct TrackingParams {
  double vote_scale = 1.0;      // vote = min(1, vote_scale * strength)
  double min_strength = 0.0;    // weaker percepts are ignored (vote 0)
  double neck_pan_gain = 0.5;   // neck pan target = position + gain * azimuth
  double neck_tilt_gain = 0.3;  // 0: no vote on neck_tilt
  double eye_pan_gain = 1.0;    // eye pan target = gain * azimuth (head-relative)
  double eye_tilt_gain = 1.0;   // 0: no vote on eye tilts
  double neck_velocity_rad_s = 1.5;
  double eye_velocity_rad_s = 3.0;
  double neck_pan_limit_rad = 1.0;  // targets are clamped to +-limit
  double neck_tilt_limit_rad = 0.4;
  double eye_pan_limit_rad = 0.6;
  double eye_tilt_limit_rad = 0.5;
  VoteMode mode = VoteMode::kCompetitive;
};

/// Reads TrackingParams from a behaviour entry (with `defaults` for absent keys).
TrackingParams ReadTrackingParams(const BehaviorSpec& spec, const TrackingParams& defaults);

class TrackingBehavior : public Behavior {
 public:
  TrackingBehavior(const BehaviorSpec& spec, PerceptType type, const TrackingParams& defaults);

  VoteMode primary_mode() const override { return params_.mode; }
  const TrackingParams& params() const { return params_; }

 protected:
  void Compute(const BehaviorInput& in, BehaviorOutput* out) override;

 private:
  PerceptType type_;
  TrackingParams params_;
};

}  // namespace mexi
