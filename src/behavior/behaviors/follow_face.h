#pragma once

#include "behavior/behaviors/tracking_behavior.h"

namespace mexi {

/// Turns neck and eyes towards the strongest face percept; vote = its strength.
/// Competitive by default (paper §6). Config: see TrackingParams.
class FollowFace final : public TrackingBehavior {
 public:
  explicit FollowFace(const BehaviorSpec& spec);

  static TrackingParams Defaults();
};

}  // namespace mexi
