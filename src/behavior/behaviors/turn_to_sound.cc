#include "behavior/behaviors/turn_to_sound.h"

namespace mexi {

// sound only has a left/right direction: no tilt votes unless configured
TrackingParams TurnToSound::Defaults() {
  TrackingParams p;
  p.neck_tilt_gain = 0.0;
  p.eye_tilt_gain = 0.0;
  return p;
}

TurnToSound::TurnToSound(const BehaviorSpec& spec) : TrackingBehavior(spec, PerceptType::kNoise, Defaults()) {}

}  // namespace mexi
