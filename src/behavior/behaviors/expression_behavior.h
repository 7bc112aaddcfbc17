#pragma once
// Shared base of the facial-expression behaviours (Smile, LookSad, LookAngry, LookDisgusted,
// Neutral): a fixed pose from config, shown through the accumulator.

#include <array>

#include "behavior/behavior.h"
#include "behavior/behavior_factory.h"

namespace mexi {

/// Config of an expression:
///   pose:    {servo: angle_rad}  face servos (mouth, ears), voted with `vote`
///   posture: {servo: angle_rad}  neck posture, voted with the smaller `posture_vote` so that
///                                a tracking behaviour (competitive) keeps the neck
///   leds:    8 levels 0..255     eyebrow pattern, voted with `led_vote`
///   mode, velocity_rad_s
struct ExpressionParams {
  double vote = 1.0;
  double posture_vote = 0.3;
  double led_vote = 1.0;
  double velocity_rad_s = 1.0;
  VoteMode mode = VoteMode::kCooperative;
  std::array<bool, kServoCount> in_pose{};
  std::array<bool, kServoCount> in_posture{};
  std::array<double, kServoCount> angle_rad{};
  LedLevels leds{};
};

class ExpressionBehavior : public Behavior {
 public:
  explicit ExpressionBehavior(const BehaviorSpec& spec);

  VoteMode primary_mode() const override { return params_.mode; }
  const ExpressionParams& params() const { return params_; }

 protected:
  void Compute(const BehaviorInput& in, BehaviorOutput* out) override;

 private:
  ExpressionParams params_;
};

}  // namespace mexi
