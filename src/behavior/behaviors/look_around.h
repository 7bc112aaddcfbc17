#pragma once

#include <vector>

#include "behavior/behavior.h"
#include "behavior/behavior_factory.h"

namespace mexi {

/// Exploration (paper §6): a constant vote (0.5) on eyes and neck whose nominal values
/// follow a smooth, deterministic sum of sines of the simulated time, so MEXI looks around.
/// Config: vote, mode, velocity_rad_s, motions: [{servos: [...], amplitude_rad, period_s,
/// phase_rad}] (a servo's target = sum of its motions).
class LookAround final : public Behavior {
 public:
  struct Motion {
    std::vector<std::size_t> servos;
    double amplitude_rad = 0.0;
    double period_s = 1.0;
    double phase_rad = 0.0;
  };
  struct Params {
    double vote = 0.5;
    double velocity_rad_s = 0.8;
    VoteMode mode = VoteMode::kCooperative;
    std::vector<Motion> motions;
  };

  explicit LookAround(const BehaviorSpec& spec);

  VoteMode primary_mode() const override { return params_.mode; }
  const Params& params() const { return params_; }

 protected:
  void Compute(const BehaviorInput& in, BehaviorOutput* out) override;

 private:
  Params params_;
  std::array<bool, kServoCount> voted_{};
};

}  // namespace mexi
