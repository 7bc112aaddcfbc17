#pragma once

#include "behavior/behaviors/expression_behavior.h"

namespace mexi {

/// The expression of disgust: pose, posture and eyebrows from its config entry.
class LookDisgusted final : public ExpressionBehavior {
 public:
  explicit LookDisgusted(const BehaviorSpec& spec) : ExpressionBehavior(spec) {}
};

}  // namespace mexi
