// The head model: the SPEC's servos, limits that agree with the calibration, servo dynamics.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "common/input_error.h"
#include "sim/mujoco_world.h"
#include "sim_fixture.h"

namespace mexi {
namespace {

using testing::ModelPath;

TEST(ModelTest, HasTheFifteenSpecServosInChannelOrder) {
  MujocoWorld world(LoadModel(ModelPath()));
  const mjModel* m = world.model();
  EXPECT_EQ(m->nu, 15);
  EXPECT_EQ(m->njnt, 15);
  for (std::size_t s = 0; s < kServoCount; ++s) {
    const std::string name(kServoNames[s]);
    EXPECT_EQ(mj_name2id(m, mjOBJ_ACTUATOR, name.c_str()), static_cast<int>(s)) << name;
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    ASSERT_GE(j, 0) << name;
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_TRUE(m->jnt_limited[j]) << name;
    // hobby servos turn well under +-90 degrees in the head's mechanics
    EXPECT_GT(m->jnt_range[2 * j + 1], 0.2) << name;
    EXPECT_LT(m->jnt_range[2 * j + 1], std::numbers::pi / 2) << name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], -m->jnt_range[2 * j + 1]) << name;
    EXPECT_TRUE(m->actuator_forcelimited[s]) << name << ": a servo's torque is limited";
  }
}

TEST(ModelTest, JointRangesAgreeWithTheCalibration) {
  // config/servos.yaml is the one source of truth: angle = direction * (pulse - home) * rad_per_us
  const YAML::Node cal = YAML::LoadFile(std::string(MEXI_SOURCE_DIR) + "/config/servos.yaml");
  const double rad_per_us = cal["rad_per_us"].as<double>();
  MujocoWorld world(LoadModel(ModelPath()));
  const mjModel* m = world.model();
  ASSERT_EQ(cal["servos"].size(), kServoCount);
  for (const auto& s : cal["servos"]) {
    const std::string name = s["name"].as<std::string>();
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    ASSERT_GE(j, 0) << name;
    EXPECT_EQ(s["channel"].as<int>(), mj_name2id(m, mjOBJ_ACTUATOR, name.c_str())) << name;
    const double a = (s["min_us"].as<double>() - s["home_us"].as<double>()) * rad_per_us * s["direction"].as<double>();
    const double b = (s["max_us"].as<double>() - s["home_us"].as<double>()) * rad_per_us * s["direction"].as<double>();
    EXPECT_NEAR(std::min(a, b), m->jnt_range[2 * j], 1e-9) << name;
    EXPECT_NEAR(std::max(a, b), m->jnt_range[2 * j + 1], 1e-9) << name;
    EXPECT_NEAR(std::min(a, b), m->actuator_ctrlrange[2 * mj_name2id(m, mjOBJ_ACTUATOR, name.c_str())], 1e-9) << name;
  }
}

struct StepResponse {
  double t90_s = -1;
  double overshoot_rad = 0;
};

// steps a servo from `from` to `to` and measures when it reaches 90 % and how far it overshoots
StepResponse Step(std::size_t servo, double from, double to) {
  MujocoWorld world(LoadModel(ModelPath()));
  world.SetServoTarget(servo, from);
  world.Step(1000);  // settle at the start (2 s)
  const double start = world.ServoPosition(servo);
  world.SetServoTarget(servo, to);
  StepResponse r;
  const double t0 = world.time_s();
  for (int i = 0; i < 1000; ++i) {
    world.Step(1);
    const double q = world.ServoPosition(servo);
    if (r.t90_s < 0 && (q - start) / (to - start) >= 0.9) r.t90_s = world.time_s() - t0;
    r.overshoot_rad = std::max(r.overshoot_rad, (q - to) * (to > from ? 1 : -1));
  }
  return r;
}

TEST(ModelTest, SixtyDegreeStepTakesHobbyServoTime) {
  const double half = std::numbers::pi / 6;  // +-30 degrees = a 60 degree step
  for (Servo s : {Servo::kNeckPan, Servo::kEyeLeftPan, Servo::kEarLeftTilt, Servo::kEarRightTilt,
                  Servo::kMouthUpperLeft, Servo::kMouthLowerRight}) {
    const StepResponse r = Step(Index(s), -half, half);
    EXPECT_GE(r.t90_s, 0.08) << Name(s) << ": too fast for a hobby servo";
    EXPECT_LE(r.t90_s, 0.3) << Name(s);
    EXPECT_LT(r.overshoot_rad, 5.0 * std::numbers::pi / 180) << Name(s);
  }
}

TEST(ModelTest, ShortRangeServosMoveAtServoSpeed) {
  // the neck's tilt and draw cannot turn 60 degrees: check their speed over their full range
  for (Servo s : {Servo::kNeckTilt, Servo::kNeckDraw, Servo::kEyeLeftTilt}) {
    MujocoWorld world(LoadModel(ModelPath()));
    const auto range = world.ServoRange(Index(s));
    const StepResponse r = Step(Index(s), 0.9 * range[0], 0.9 * range[1]);
    const double travel = 0.9 * (range[1] - range[0]);
    ASSERT_GT(r.t90_s, 0) << Name(s);
    // between the MG996R's 0.17 s/60 degrees and a slow 0.5 s/60 degrees
    EXPECT_GT(travel * 0.9 / r.t90_s, 1.0) << Name(s);
    EXPECT_LT(travel * 0.9 / r.t90_s, 11.0) << Name(s);
    EXPECT_LT(r.overshoot_rad, 5.0 * std::numbers::pi / 180) << Name(s);
  }
}

TEST(ModelTest, HeadHoldsItsPoseAgainstGravity) {
  MujocoWorld world(LoadModel(ModelPath()));
  world.SetServoTarget(Index(Servo::kNeckDraw), 0.25);
  world.SetServoTarget(Index(Servo::kNeckTilt), -0.3);
  world.Step(1500);
  EXPECT_NEAR(world.ServoPosition(Index(Servo::kNeckDraw)), 0.25, 0.03);
  EXPECT_NEAR(world.ServoPosition(Index(Servo::kNeckTilt)), -0.3, 0.03);
}

TEST(ModelTest, HasSensorsAndLeds) {
  MujocoWorld world(LoadModel(ModelPath()));
  const mjModel* m = world.model();
  for (const char* site : {"mic_left", "mic_right", "speaker"}) EXPECT_GE(mj_name2id(m, mjOBJ_SITE, site), 0) << site;
  const double mic_y = world.SitePosition(world.mic_site_id(0)).y();
  EXPECT_GT(mic_y, 0.05) << "the left microphone is on the head's left (+y)";
  EXPECT_LT(world.SitePosition(world.mic_site_id(1)).y(), -0.05);
  for (int eye = 0; eye < 2; ++eye) {
    const int cam = world.eye_camera_id(eye);
    EXPECT_EQ(m->cam_bodyid[cam], mj_name2id(m, mjOBJ_BODY, eye == 0 ? "eye_left" : "eye_right"))
        << "the camera moves with the eye";
  }
}

TEST(ModelTest, BadModelIsAnInputErrorWithMujocosMessage) {
  const auto path = std::filesystem::temp_directory_path() / "mexi_bad_model.xml";
  std::ofstream(path) << "<mujoco><worldbody><geom type='sphere' size='x'/></worldbody></mujoco>";
  try {
    LoadModel(path.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "<mujoco><worldbody/></mujoco>";
  EXPECT_THROW(MujocoWorld(LoadModel(path.string())), InputError) << "a model without MEXI's servos";
}

}  // namespace
}  // namespace mexi
