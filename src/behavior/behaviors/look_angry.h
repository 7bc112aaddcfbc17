#pragma once

#include "behavior/behaviors/expression_behavior.h"

namespace mexi {

/// The expression of anger: pose, posture and eyebrows from its config entry.
class LookAngry final : public ExpressionBehavior {
 public:
  explicit LookAngry(const BehaviorSpec& spec) : ExpressionBehavior(spec) {}
};

}  // namespace mexi
