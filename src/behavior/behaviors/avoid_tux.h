#pragma once

#include "behavior/behavior.h"
#include "behavior/behavior_factory.h"

namespace mexi {

/// Turns the head away from Tux: the neck pans to `away_rad` from Tux's direction (towards
/// the far side) and the eyes avert; vote = tux strength (scaled). Competitive by default.
class AvoidTux final : public Behavior {
 public:
  struct Params {
    double vote_scale = 1.0;
    double min_strength = 0.0;
    double away_rad = 0.9;       // neck target = tux direction -/+ away_rad
    double eye_avert_rad = 0.3;  // eyes look to the far side by this much
    double neck_pan_limit_rad = 1.0;
    double eye_pan_limit_rad = 0.6;
    double neck_velocity_rad_s = 2.0;
    double eye_velocity_rad_s = 3.0;
    VoteMode mode = VoteMode::kCompetitive;
  };

  explicit AvoidTux(const BehaviorSpec& spec);

  VoteMode primary_mode() const override { return params_.mode; }
  const Params& params() const { return params_; }

 protected:
  void Compute(const BehaviorInput& in, BehaviorOutput* out) override;

 private:
  Params params_;
};

}  // namespace mexi
