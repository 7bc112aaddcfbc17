#pragma once

#include "behavior/behaviors/tracking_behavior.h"

namespace mexi {

/// Turns neck and eyes towards the strongest noise percept; vote = its strength.
/// Competitive by default (paper §6). Config: see TrackingParams.
class TurnToSound final : public TrackingBehavior {
 public:
  explicit TurnToSound(const BehaviorSpec& spec);

  static TrackingParams Defaults();
};

}  // namespace mexi
