#include "behavior/behaviors/follow_face.h"

namespace mexi {

TrackingParams FollowFace::Defaults() { return TrackingParams{}; }

FollowFace::FollowFace(const BehaviorSpec& spec) : TrackingBehavior(spec, PerceptType::kFace, Defaults()) {}

}  // namespace mexi
