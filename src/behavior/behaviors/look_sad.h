#pragma once

#include "behavior/behaviors/expression_behavior.h"

namespace mexi {

/// The expression of sadness: pose, posture and eyebrows from its config entry.
class LookSad final : public ExpressionBehavior {
 public:
  explicit LookSad(const BehaviorSpec& spec) : ExpressionBehavior(spec) {}
};

}  // namespace mexi
