#include "run/expectations.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace mexi {
namespace {

// t = 0..9 s; a rises 0..9; b is 5 throughout; pulse is 1 at t = 2 and t = 6
Trace MakeTrace() {
  Trace trace;
  const int t = trace.AddColumn("t"), a = trace.AddColumn("a"), b = trace.AddColumn("b"), p = trace.AddColumn("pulse");
  for (int i = 0; i < 10; ++i) {
    trace.Set(t, i);
    trace.Set(a, i);
    trace.Set(b, 5);
    trace.Set(p, i == 2 || i == 6 ? 1 : 0);
    trace.CommitRow();
  }
  return trace;
}

std::vector<ExpectationResult> Evaluate(const std::string& expect_yaml) {
  const Scenario s = ParseScenario("duration: 10\nexpect:\n" + expect_yaml, "e.yaml");
  const Trace trace = MakeTrace();
  CheckExpectationSignals(s, trace);
  return EvaluateExpectations(s, trace);
}

TEST(ExpectationsTest, EventFindsTheFirstRisingEdge) {
  const auto r = Evaluate("  - {event: 'a > b', name: over}\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_DOUBLE_EQ(*r[0].time_s, 6.0);
}

TEST(ExpectationsTest, OccurrenceWindowAndAfter) {
  const auto r = Evaluate(
      "  - {event: 'pulse >= 1', name: second, occurrence: 2}\n"
      "  - {event: 'a >= 1', name: late, within: [7, 9]}\n"
      "  - {event: 'pulse >= 1', name: after_late, after: late}\n"
      "  - {event: 'a > 100', name: never}\n");
  EXPECT_DOUBLE_EQ(*r[0].time_s, 6.0);
  EXPECT_DOUBLE_EQ(*r[1].time_s, 7.0) << "a condition already true when the window opens counts";
  EXPECT_FALSE(r[2].passed) << "no pulse after t = 7";
  EXPECT_FALSE(r[3].passed);
}

TEST(ExpectationsTest, RangeBetweenEventsWithItsShape) {
  // a rises by 1 per tick; pulse steps 0 -> 1 -> 0
  const auto r = Evaluate(
      "  - {event: 'pulse >= 1', name: p1}\n"
      "  - {event: 'pulse >= 1', name: p2, occurrence: 2}\n"
      "  - {event: 'a > 100', name: never}\n"
      "  - {range: a, between: [p1, p2], min: 2, max: 6, trend: rising, min_change: 3.5}\n"
      "  - {range: a, between: [p1, p2], trend: rising, min_change: 4}\n"
      "  - {range: a, between: [p1, p2], trend: falling}\n"
      "  - {range: a, between: [p1, p2], max_step: 1}\n"
      "  - {range: a, between: [p1, p2], max_step: 0.5}\n"
      "  - {range: pulse, within: [1, 7], trend: rising, slack: 0.9}\n"
      "  - {range: pulse, within: [1, 7], max_step: 1, trend: rising, slack: 1}\n"
      "  - {range: a, between: [p1, never]}\n"
      "  - {range: a, between: [p2, p2], min: 6, max: 6}\n");
  EXPECT_TRUE(r[3].passed) << r[3].detail;  // a: 2..6, +4 net
  EXPECT_FALSE(r[4].passed) << "net change 4 is not > 4";
  EXPECT_FALSE(r[5].passed);
  EXPECT_TRUE(r[6].passed);
  EXPECT_FALSE(r[7].passed);
  EXPECT_NE(r[7].detail.find("a step of 1 at t = 3.00 s"), std::string::npos) << r[7].detail;
  EXPECT_FALSE(r[8].passed) << "pulse steps back by 1 > slack 0.9 (and the net change is 0)";
  EXPECT_FALSE(r[9].passed) << "net change 0 is not > 0";
  EXPECT_FALSE(r[10].passed);
  EXPECT_NE(r[10].detail.find("not looked at"), std::string::npos);
  EXPECT_TRUE(r[11].passed) << r[11].detail;
}

TEST(ExpectationsTest, OrderAndRange) {
  const auto r = Evaluate(
      "  - {event: 'pulse >= 1', name: p1}\n"
      "  - {event: 'a > b', name: over}\n"
      "  - {order: [p1, over]}\n"
      "  - {order: [over, p1]}\n"
      "  - {range: a, min: 0, max: 9}\n"
      "  - {range: a, min: 0, max: 8}\n"
      "  - {range: a, max: 3, within: [0, 3]}\n");
  EXPECT_TRUE(r[2].passed);
  EXPECT_FALSE(r[3].passed);
  EXPECT_TRUE(r[4].passed);
  EXPECT_FALSE(r[5].passed);
  EXPECT_NE(r[5].detail.find("t = 9"), std::string::npos) << r[5].detail;
  EXPECT_TRUE(r[6].passed);
}

TEST(ExpectationsTest, UnknownSignalIsBadInputWithTheLine) {
  const Scenario s = ParseScenario("duration: 1\nexpect:\n  - {event: 'a > nope'}\n", "e.yaml");
  try {
    CheckExpectationSignals(s, MakeTrace());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("unknown signal 'nope'"), std::string::npos);
  }
}

}  // namespace
}  // namespace mexi
