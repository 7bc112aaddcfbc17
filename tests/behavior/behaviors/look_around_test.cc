#include "behavior/behaviors/look_around.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace mexi {
namespace {

BehaviorSpec Spec(const std::string& text) {
  BehaviorSpec spec;
  spec.file = "test.yaml";
  spec.node = yaml::LoadText(text, "test.yaml");
  spec.name = spec.type = "LookAround";
  return spec;
}

GTEST_TEST(LookAround, ConstantVoteAndASumOfSines) {
  LookAround dut(Spec(R"({vote: 0.5, velocity_rad_s: 0.8, motions: [
      {servos: [neck_pan], amplitude_rad: 0.6, period_s: 10.0},
      {servos: [neck_pan, eye_left_pan], amplitude_rad: 0.1, period_s: 4.0, phase_rad: 0.5}]})"));
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  in.t_s = 2.5;
  BehaviorOutput out;
  dut.Tick(in, &out);
  const double pi = std::numbers::pi;
  const double wave2 = 0.1 * std::sin(2.0 * pi * 2.5 / 4.0 + 0.5);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kNeckPan)].nominal_rad, 0.6 * std::sin(pi / 2.0) + wave2);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kEyeLeftPan)].nominal_rad, wave2);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.5);
  EXPECT_EQ(out.servo[Index(Servo::kEyeLeftPan)].mode, VoteMode::kCooperative);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].velocity_rad_s, 0.8);
  EXPECT_EQ(out.servo[Index(Servo::kEyeRightPan)].vote, 0.0);  // not in any motion
  EXPECT_EQ(out.servo[Index(Servo::kMouthUpperLeft)].vote, 0.0);

  // deterministic and smooth: one 25 Hz step moves at most amplitude * 2 pi / period * dt
  BehaviorOutput next;
  in.t_s = 2.54;
  dut.Tick(in, &next);
  const double bound = (0.6 * 2.0 * pi / 10.0 + 0.1 * 2.0 * pi / 4.0) * 0.04;
  EXPECT_LE(std::abs(next.servo[0].nominal_rad - out.servo[0].nominal_rad), bound);
  in.t_s = 2.5;
  BehaviorOutput again;
  dut.Tick(in, &again);
  EXPECT_EQ(again.servo[0].nominal_rad, out.servo[0].nominal_rad);
}

GTEST_TEST(LookAround, NeedsMotions) {
  EXPECT_THROW(LookAround(Spec("{vote: 0.5}")), InputError);
  EXPECT_THROW(LookAround(Spec("{motions: [{servos: [neck_pan], amplitude_rad: 0.1, period_s: 0}]}")), InputError);
}

}  // namespace
}  // namespace mexi
