#include "scenario/expectation.h"

#include <gtest/gtest.h>

namespace mexi {
namespace {

TEST(ConditionTest, SignalAgainstNumber) {
  std::string error;
  const auto c = ParseCondition("emotion.joy >= 0.9", &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->lhs, "emotion.joy");
  EXPECT_EQ(c->op, ">=");
  EXPECT_FALSE(c->rhs_signal);
  EXPECT_DOUBLE_EQ(c->rhs_value, 0.9);
}

TEST(ConditionTest, SignalAgainstSignal) {
  std::string error;
  const auto c = ParseCondition("behavior.FollowFace.weight > behavior.LookAround.weight", &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(*c->rhs_signal, "behavior.LookAround.weight");
}

TEST(ConditionTest, RejectsBadSyntax) {
  std::string error;
  EXPECT_FALSE(ParseCondition("a >", &error));
  EXPECT_FALSE(ParseCondition("a > 1 extra", &error));
  EXPECT_FALSE(ParseCondition("a != 1", &error));
  EXPECT_FALSE(ParseCondition("a > inf", &error));
  EXPECT_NE(error.find("finite"), std::string::npos);
}

}  // namespace
}  // namespace mexi
