#include "behavior/behaviors/follow_face.h"
#include "behavior/behaviors/follow_toy.h"
#include "behavior/behaviors/turn_to_sound.h"

#include <gtest/gtest.h>

#include "common/yaml_fields.h"

namespace mexi {
namespace {

BehaviorSpec Spec(const std::string& name, const std::string& text) {
  BehaviorSpec spec;
  spec.file = "test.yaml";
  spec.node = yaml::LoadText(text, "test.yaml");
  spec.name = spec.type = name;
  return spec;
}

GTEST_TEST(FollowFace, VoteIsFaceStrengthAndTargetsTrackIt) {
  FollowFace dut(Spec("FollowFace",
                      "{neck_pan_gain: 0.5, neck_tilt_gain: 0.25, eye_pan_gain: 1.0, "
                      "eye_tilt_gain: 1.0, eye_pan_limit_rad: 0.6}"));
  PerceptFrame frame;
  frame.percepts.push_back({.type = PerceptType::kToy, .strength = 0.9, .azimuth_rad = -0.5});
  frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.3, .azimuth_rad = 0.9});
  frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.7, .azimuth_rad = 0.2, .elevation_rad = -0.1});
  BehaviorInput in;
  in.percepts = &frame;
  in.position_rad[Index(Servo::kNeckPan)] = 0.3;
  in.position_rad[Index(Servo::kNeckTilt)] = 0.1;
  BehaviorOutput out;
  dut.Tick(in, &out);
  const auto& neck = out.servo[Index(Servo::kNeckPan)];
  EXPECT_EQ(neck.vote, 0.7);  // the strongest face
  EXPECT_EQ(neck.mode, VoteMode::kCompetitive);
  EXPECT_DOUBLE_EQ(neck.nominal_rad, 0.3 + 0.5 * 0.2);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kNeckTilt)].nominal_rad, 0.1 - 0.25 * 0.1);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kEyeLeftPan)].nominal_rad, 0.2);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kEyeRightTilt)].nominal_rad, -0.1);
  EXPECT_EQ(out.servo[Index(Servo::kNeckDraw)].vote, 0.0);
  EXPECT_EQ(out.servo[Index(Servo::kMouthLowerLeft)].vote, 0.0);

  // the eyes are clamped to their limit
  frame.percepts[2].azimuth_rad = 0.8;
  dut.Tick(in, &out);
  EXPECT_EQ(out.servo[Index(Servo::kEyeLeftPan)].nominal_rad, 0.6);

  // no face: no votes at all
  frame.percepts.erase(frame.percepts.begin() + 1, frame.percepts.end());
  dut.Tick(in, &out);
  for (const auto& sv : out.servo) EXPECT_EQ(sv.vote, 0.0);
}

GTEST_TEST(FollowToy, FollowsTheToyOnly) {
  FollowToy dut(Spec("FollowToy", "{vote_scale: 2.0}"));
  PerceptFrame frame;
  frame.percepts.push_back({.type = PerceptType::kToy, .strength = 0.3, .azimuth_rad = -0.4});
  BehaviorInput in;
  in.percepts = &frame;
  BehaviorOutput out;
  dut.Tick(in, &out);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.6);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kNeckPan)].nominal_rad, -0.2);
}

GTEST_TEST(TurnToSound, PansOnlyAndIgnoresQuietNoise) {
  TurnToSound dut(Spec("TurnToSound", "{min_strength: 0.2, neck_pan_gain: 0.8}"));
  PerceptFrame frame;
  frame.percepts.push_back({.type = PerceptType::kNoise, .strength = 0.1, .azimuth_rad = 1.0});
  BehaviorInput in;
  in.percepts = &frame;
  BehaviorOutput out;
  dut.Tick(in, &out);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.0);
  frame.percepts[0].strength = 0.9;
  dut.Tick(in, &out);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.9);
  EXPECT_DOUBLE_EQ(out.servo[Index(Servo::kNeckPan)].nominal_rad, 0.8);
  EXPECT_EQ(out.servo[Index(Servo::kNeckTilt)].vote, 0.0);
  EXPECT_EQ(out.servo[Index(Servo::kEyeLeftTilt)].vote, 0.0);
}

}  // namespace
}  // namespace mexi
