#pragma once

#include "behavior/behaviors/tracking_behavior.h"

namespace mexi {

/// Turns neck and eyes towards the strongest toy percept; vote = its strength.
/// Competitive by default (paper §6). Config: see TrackingParams.
class FollowToy final : public TrackingBehavior {
 public:
  explicit FollowToy(const BehaviorSpec& spec);

  static TrackingParams Defaults();
};

}  // namespace mexi
