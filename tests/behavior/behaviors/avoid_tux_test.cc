#include "behavior/behaviors/avoid_tux.h"

#include <gtest/gtest.h>

#include "common/yaml_fields.h"

namespace mexi {
namespace {

GTEST_TEST(AvoidTux, TurnsToTheOtherSide) {
  BehaviorSpec spec;
  spec.file = "test.yaml";
  spec.node = yaml::LoadText("{away_rad: 0.9, eye_avert_rad: 0.3}", "test.yaml");
  spec.name = spec.type = "AvoidTux";
  AvoidTux dut(spec);
  PerceptFrame frame;
  frame.percepts.push_back({.type = PerceptType::kTux, .strength = 0.6, .azimuth_rad = 0.2});
  BehaviorInput in;
  in.percepts = &frame;
  in.position_rad[Index(Servo::kNeckPan)] = 0.1;
  BehaviorOutput out;
  dut.Tick(in, &out);
  // tux at 0.3 rad left of the neck base: look 0.9 rad to its right
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kNeckPan)].nominal_rad, 0.3 - 0.9);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.6);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].mode, VoteMode::kCompetitive);
  EXPECT_EQ(out.servo[Index(Servo::kEyeRightPan)].nominal_rad, -0.3);
  frame.percepts[0].azimuth_rad = -0.5;  // now on the right: turn left, clamped to 1 rad
  dut.Tick(in, &out);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kNeckPan)].nominal_rad, -0.4 + 0.9);
  frame.percepts.clear();
  dut.Tick(in, &out);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.0);
}

}  // namespace
}  // namespace mexi
