#pragma once

#include "behavior/behaviors/expression_behavior.h"

namespace mexi {

/// The expression of no emotion: pose, posture and eyebrows from its config entry.
class Neutral final : public ExpressionBehavior {
 public:
  explicit Neutral(const BehaviorSpec& spec) : ExpressionBehavior(spec) {}
};

}  // namespace mexi
