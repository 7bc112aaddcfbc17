#include "scenario/expectation.h"

#include <gtest/gtest.h>

#include <limits>

namespace mexi {
namespace {

TEST(ConditionTest, SignalAgainstNumber) {
  std::string error;
  const auto c = ParseCondition("emotion.joy >= 0.9", &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->lhs, "emotion.joy");
  EXPECT_EQ(c->op, CompareOp::kGreaterEqual);
  EXPECT_EQ(ToString(c->op), ">=");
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

TEST(ConditionTest, HoldsForEachOperatorAndNeverOnNaN) {
  Condition c;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.op = CompareOp::kGreater;
  EXPECT_TRUE(c.Holds(2, 1));
  EXPECT_FALSE(c.Holds(1, 1));
  c.op = CompareOp::kGreaterEqual;
  EXPECT_TRUE(c.Holds(1, 1));
  EXPECT_FALSE(c.Holds(0.5, 1));
  c.op = CompareOp::kLess;
  EXPECT_TRUE(c.Holds(0.5, 1));
  EXPECT_FALSE(c.Holds(1, 1));
  c.op = CompareOp::kLessEqual;
  EXPECT_TRUE(c.Holds(1, 1));
  EXPECT_FALSE(c.Holds(nan, 1));
  EXPECT_FALSE(c.Holds(0, nan));
  for (const char* text : {">", ">=", "<", "<="}) EXPECT_EQ(ToString(*ParseCompareOp(text)), text);
  EXPECT_FALSE(ParseCompareOp("==").has_value());
}

}  // namespace
}  // namespace mexi
