// Numbers that go wrong (docs/reliability.md, "Summary"): a behaviour emitting NaN or an
// infinity is caught at the behaviour -> accumulator boundary: that contribution is dropped for
// the tick, counted and logged (rate-limited); a servo left without a valid vote holds its last
// command; the commands stay finite; and the tick still allocates nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <tuple>

#include "behavior/behavior_system.h"
#include "behavior/faulty_behavior.h"
#include "common/allocation_counter.h"
#include "common/captured_log.h"
#include "common/yaml_fields.h"

namespace mexi {
namespace {

constexpr double kDt = 0.04;
constexpr std::size_t kNeckPan = Index(Servo::kNeckPan);
constexpr std::size_t kEyePan = Index(Servo::kEyeLeftPan);

BehaviorSystem Build(const std::string& yaml) {
  return BehaviorSystem(ParseBehaviorSystemConfig(yaml::LoadText(yaml, "bad.yaml"), "bad.yaml"),
                        testing::FactoryWithFaulty());
}

using testing::CapturedLog;

void ExpectFiniteAndWithinLimits(const ServoCommands& c, int tick) {
  for (std::size_t s = 0; s < kServoCount; ++s) {
    ASSERT_TRUE(std::isfinite(c.target_rad[s])) << "tick " << tick << " servo " << s;
    ASSERT_TRUE(std::isfinite(c.velocity_rad_s[s])) << "tick " << tick << " servo " << s;
    ASSERT_LE(std::abs(c.target_rad[s]), MotorAccumulator::kMaxNominalRad);
    ASSERT_GE(c.velocity_rad_s[s], 0.0);
    ASSERT_LE(c.velocity_rad_s[s], MotorAccumulator::kMaxVelocityRadS);
  }
}

// field x value: Bad (competitive, vote 1, 0.9 rad) wins neck_pan and eye_left_pan until it
// emits the bad value from 0.4 s to 1.2 s; then Calm (cooperative, 0.2 rad, vote 0.5) has
// neck_pan and eye_left_pan, where only Bad votes, holds Bad's last command
class FaultyBehaviour : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(FaultyBehaviour, IsDroppedCountedLoggedAndTheOthersWin) {
  const auto [field, value] = GetParam();
  BehaviorSystem dut = Build(std::string(R"(behaviors:
  - {name: Bad, type: Faulty, servos: [neck_pan, eye_left_pan], field: )") +
                             field + ", value: '" + value +
                             R"(', vote: 1.0, nominal_rad: 0.9, velocity_rad_s: 2.0, bad_from_s: 0.4, bad_until_s: 1.2}
  - {name: Calm, type: Neutral, vote: 0.5, velocity_rad_s: 0.7, pose: {neck_pan: 0.2, mouth_upper_left: 0.1}}
)");
  CapturedLog log;
  PerceptFrame frame;
  frame.percepts.reserve(4);
  BehaviorInput in;
  in.percepts = &frame;
  long allocations = 0;
  std::uint64_t bad_ticks = 0;
  for (int k = 1; k <= 50; ++k) {
    in.t_s = k * kDt;
    in.dt_s = kDt;
    testing::CountAllocations counting;
    dut.Tick(in);
    allocations += counting.Stop();
    const ServoCommands& c = dut.commands();
    ExpectFiniteAndWithinLimits(c, k);
    const bool bad = in.t_s >= 0.4 && in.t_s < 1.2;
    bad_ticks += bad ? 1 : 0;
    if (bad) {
      ASSERT_EQ(c.target_rad[kNeckPan], 0.2) << "the normal behaviour wins, tick " << k;
      ASSERT_EQ(c.velocity_rad_s[kNeckPan], 0.7);
      ASSERT_EQ(dut.accumulator().top(kNeckPan), 1);
      ASSERT_EQ(c.target_rad[kEyePan], 0.9) << "only the bad one votes: the servo holds, tick " << k;
      ASSERT_EQ(c.velocity_rad_s[kEyePan], 2.0);
      ASSERT_EQ(dut.accumulator().top(kEyePan), -1);
      ASSERT_EQ(dut.influence()[0], 0.0);
      ASSERT_EQ(dut.max_vote()[0], 0.0);
      ASSERT_EQ(dut.influence()[1], 1.0);
    } else {
      ASSERT_EQ(c.target_rad[kNeckPan], 0.9) << "tick " << k;
      ASSERT_EQ(c.target_rad[kEyePan], 0.9);
      ASSERT_EQ(dut.influence()[0], 1.0);
    }
    ASSERT_EQ(c.target_rad[Index(Servo::kMouthUpperLeft)], 0.1);
  }
  EXPECT_EQ(bad_ticks, 20u);
  EXPECT_EQ(dut.rejected_values(), 2 * bad_ticks) << "two servos a bad tick";
  EXPECT_EQ(dut.accumulator().rejected_values(0), 2 * bad_ticks);
  EXPECT_EQ(dut.accumulator().rejected_values(1), 0u);
  EXPECT_EQ(dut.rejected_gains(), 0u);
  EXPECT_EQ(allocations, 0) << "the guard and its log allocate nothing per tick";
  // logged once, then at 10 (40 values: no 100 yet)
  EXPECT_EQ(log.lines(), 2) << log.text();
  EXPECT_NE(log.text().find("behaviour Bad: "), std::string::npos) << log.text();
  EXPECT_NE(log.text().find("for neck_pan at t = 0.40 s dropped"), std::string::npos) << log.text();
}

INSTANTIATE_TEST_SUITE_P(Values, FaultyBehaviour,
                         ::testing::Combine(::testing::Values("vote", "nominal", "velocity"),
                                            ::testing::Values("nan", "inf", "-inf")),
                         [](const auto& test) {
                           std::string v = std::get<1>(test.param);
                           if (v[0] == '-') v = "minus_" + v.substr(1);
                           return std::string(std::get<0>(test.param)) + "_" + v;
                         });

TEST(FaultyBehaviourTest, TheAllocationCounterCounts) {
  testing::CountAllocations counting;
  auto p = std::make_unique<int>(3);
  EXPECT_GE(counting.Stop(), 1) << "else the zero-allocation checks above prove nothing";
}

TEST(FaultyBehaviourTest, ABadLedVoteLeavesTheEyebrowsToTheOthers) {
  BehaviorSystem dut = Build(R"(behaviors:
  - {name: Bad, type: Faulty, servos: [ear_left_tilt], field: led_vote, value: nan, vote: 1.0}
  - {name: Grin, type: Smile, led_vote: 0.3, pose: {mouth_upper_left: 0.2}, leds: [9, 9, 9, 9, 9, 9, 9, 9]}
)");
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  in.t_s = 1.0;
  dut.Tick(in);
  EXPECT_EQ(dut.commands().led_level[0], 9);
  EXPECT_EQ(dut.rejected_values(), 1u);
  EXPECT_EQ(dut.commands().target_rad[Index(Servo::kEarLeftTilt)], 0.3) << "its servo vote is fine";
}

TEST(FaultyBehaviourTest, ManyBadTicksLogAFewLinesNotOneATick) {
  BehaviorSystem dut = Build(R"(behaviors:
  - {name: Bad, type: Faulty, servos: [neck_pan], field: nominal, value: nan}
)");
  CapturedLog log;
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  for (int k = 1; k <= 2000; ++k) {
    in.t_s = k * kDt;
    dut.Tick(in);
  }
  EXPECT_EQ(dut.rejected_values(), 2000u);
  EXPECT_EQ(log.lines(), 4) << "at 1, 10, 100 and 1000:\n" << log.text();
  EXPECT_NE(log.text().find("behaviour Bad: 1000 NaN or infinite values dropped so far"), std::string::npos)
      << log.text();
  EXPECT_EQ(dut.commands().target_rad[kNeckPan], 0.0) << "never a valid vote: the start position";
}

TEST(FaultyBehaviourTest, ANonFiniteGainHoldsItsLastValue) {
  BehaviorSystem dut = Build(R"(behaviors:
  - {name: Calm, type: Neutral, gain: 0.5, pose: {neck_pan: 0.2}}
  - {name: Grin, type: Smile, gain: 0.0, vote: 1.0, pose: {neck_pan: -0.4}}
)");
  CapturedLog log;
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  dut.set_gain(1, 0.8);
  dut.set_gain(1, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(dut.gain(1), 0.8) << "held";
  dut.mutable_gains()[0] = std::numeric_limits<double>::infinity();  // as the Emotion Engine writes
  dut.mutable_gains()[1] = -std::numeric_limits<double>::infinity();
  in.t_s = 1.0;
  testing::CountAllocations counting;
  dut.Tick(in);
  EXPECT_EQ(counting.Stop(), 0);
  EXPECT_EQ(dut.gain(0), 0.5);
  EXPECT_EQ(dut.gain(1), 0.8);
  EXPECT_EQ(dut.rejected_gains(), 3u);
  EXPECT_EQ(dut.rejected_values(), 3u);
  // the held gains decide: 0.8 * 1 beats 0.5 * 0.5 in the weighted median
  EXPECT_EQ(dut.commands().target_rad[kNeckPan], -0.4);
  EXPECT_EQ(dut.max_weight()[1], 0.8);
  EXPECT_NE(log.text().find("behaviour Grin: gain nan refused"), std::string::npos) << log.text();
  EXPECT_NE(log.text().find("behaviour Calm: gain inf refused at t = 1.00 s, it holds 0.5"), std::string::npos)
      << log.text();
  // finite values outside [0, 1] are clamped, not refused
  dut.set_gain(0, 7.0);
  EXPECT_EQ(dut.gain(0), 1.0);
  EXPECT_EQ(dut.rejected_gains(), 3u);
}

}  // namespace
}  // namespace mexi
