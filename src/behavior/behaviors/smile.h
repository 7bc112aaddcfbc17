#pragma once

#include "behavior/behaviors/expression_behavior.h"

namespace mexi {

/// The expression of joy: pose, posture and eyebrows from its config entry.
class Smile final : public ExpressionBehavior {
 public:
  explicit Smile(const BehaviorSpec& spec) : ExpressionBehavior(spec) {}
};

}  // namespace mexi
