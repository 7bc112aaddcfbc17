#include "behavior/behaviors/follow_toy.h"

namespace mexi {

TrackingParams FollowToy::Defaults() { return TrackingParams{}; }

FollowToy::FollowToy(const BehaviorSpec& spec) : TrackingBehavior(spec, PerceptType::kToy, Defaults()) {}

}  // namespace mexi
