#include "behavior/behaviors/expression_behavior.h"

#include <gtest/gtest.h>

#include "behavior/behavior_system.h"
#include "common/yaml_fields.h"

namespace mexi {
namespace {

GTEST_TEST(ExpressionBehavior, PoseWithVotePostureWithPostureVoteAndLeds) {
  BehaviorSpec spec;
  spec.file = "test.yaml";
  spec.node = yaml::LoadText(R"({vote: 1.0, posture_vote: 0.3, led_vote: 0.8, velocity_rad_s: 1.2,
      pose: {mouth_upper_left: 0.35, ear_left_tilt: -0.3}, posture: {neck_draw: 0.1},
      leds: [1, 2, 3, 4, 5, 6, 7, 8]})",
                             "test.yaml");
  spec.name = spec.type = "Smile";
  ExpressionBehavior dut(spec);
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  BehaviorOutput out;
  dut.Tick(in, &out);
  EXPECT_EQ(out.servo[Index(Servo::kMouthUpperLeft)].nominal_rad, 0.35);
  EXPECT_EQ(out.servo[Index(Servo::kMouthUpperLeft)].vote, 1.0);
  EXPECT_EQ(out.servo[Index(Servo::kEarLeftTilt)].nominal_rad, -0.3);
  EXPECT_EQ(out.servo[Index(Servo::kNeckDraw)].nominal_rad, 0.1);
  EXPECT_EQ(out.servo[Index(Servo::kNeckDraw)].vote, 0.3);
  EXPECT_EQ(out.servo[Index(Servo::kNeckDraw)].velocity_rad_s, 1.2);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.0);
  EXPECT_EQ(out.led_vote, 0.8);
  EXPECT_EQ(out.led_level[7], 8);
}

// with the shipped poses: the tracker keeps the neck while an expression shows on the face,
// and two expressions blend through the weighted median
GTEST_TEST(ExpressionBehavior, ShippedExpressionsLeaveTheNeckToFollowFace) {
  BehaviorSystem dut(LoadBehaviorSystemConfig(MEXI_SOURCE_DIR "/config/behavior.yaml"));
  const std::size_t follow = *dut.Find("FollowFace");
  const std::size_t smile = *dut.Find("Smile");
  const std::size_t sad = *dut.Find("LookSad");
  dut.set_gain(smile, 1.0);
  PerceptFrame frame;
  frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.6, .elevation_rad = 0.1});
  BehaviorInput in;
  in.percepts = &frame;
  dut.Tick(in);
  const auto& acc = dut.accumulator();
  EXPECT_EQ(acc.top(Index(Servo::kNeckTilt)), static_cast<int>(follow));
  EXPECT_EQ(acc.top(Index(Servo::kNeckPan)), static_cast<int>(follow));
  EXPECT_EQ(acc.top(Index(Servo::kNeckDraw)), static_cast<int>(smile));
  EXPECT_EQ(acc.top(Index(Servo::kMouthUpperLeft)), static_cast<int>(smile));
  EXPECT_EQ(dut.influence()[follow], 1.0);
  EXPECT_GE(dut.influence()[smile], 0.5);  // Smile dominates its (cooperative) face
  EXPECT_EQ(dut.commands().led_level, dut.output(smile).led_level);
  EXPECT_EQ(dut.commands().target_rad[Index(Servo::kMouthUpperLeft)], 0.35);

  // smile and sadness at once: mouth corner sorted -0.35 (1), 0 (0.2), 0.35 (1); the
  // cumulative weight reaches half of 2.2 at Neutral's 0
  dut.set_gain(sad, 1.0);
  dut.Tick(in);
  EXPECT_EQ(dut.commands().target_rad[Index(Servo::kMouthUpperLeft)], 0.0);
  EXPECT_DOUBLE_EQ(acc.servo_influence(Index(Servo::kMouthUpperLeft), smile), 1.0 / 2.2);
}

}  // namespace
}  // namespace mexi
