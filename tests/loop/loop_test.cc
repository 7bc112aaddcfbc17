// The loop on its own, through fake seams (as model_tower_test does for the tower): the head
// model in MuJoCo with no actors, no rendering, no firmware. One test per seam, then the
// script command source and the tick record's signals.

#include "loop/loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <memory>
#include <vector>

#include "rig/command_sources.h"
#include "loop/tick_record.h"
#include "perception/perception.h"
#include "perception/perception_config.h"

namespace mexi {
namespace {

constexpr double kTick_s = 0.04;
constexpr std::size_t kNeck = Index(Servo::kNeckPan);

// the head alone: the model file as shipped, no scene actors
struct HeadOnly {
  Scenario scenario;
  std::unique_ptr<SceneWorld> world;
  HeadOnly() {
    scenario.duration_s = 10.0;
    const std::string model = MEXI_SOURCE_DIR "/models/mexi.xml";
    world = std::make_unique<SceneWorld>(scenario, BuiltScene{model, {}},
                                         std::make_unique<MujocoWorld>(LoadModel(model)), CameraModel{});
  }
};

// eyes that see one colour, and run out after `frames` ticks
class FakeEyes final : public EyeSource {
 public:
  FakeEyes(cv::Scalar bgr, int frames) : image_(48, 64, CV_8UC3, bgr), frames_(frames) {}
  bool Capture(cv::Mat* left, cv::Mat* right) override {
    *left = image_;
    *right = image_;
    return ++captured_ <= frames_;
  }
  cv::Mat image_;
  int frames_, captured_ = 0;
};

// each tick: the neck to 0.1 rad per tick so far; remembers what it was shown
class FakeCommands final : public CommandSource {
 public:
  struct Call {
    double t_s, dt_s, neck_state_rad;
    std::size_t percepts;
  };
  double Decide(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states,
                ServoCommands* commands) override {
    calls.push_back({t_s, dt_s, states.position_rad[kNeck], percepts.percepts.size()});
    commands->target_rad[kNeck] = hold_rad ? *hold_rad : 0.1 * static_cast<double>(calls.size());
    return 0.0;
  }
  void Describe(TickRecord* record) const override {
    record->model_signals.assign(1, static_cast<double>(calls.size()));
  }
  std::vector<Call> calls;
  std::optional<double> hold_rad;  // set: the neck's target from then on
};

// a plant that puts the neck's set point where it was commanded, reports it as its state,
// and answers a read-back status of our choice
class FakePlant final : public ServoPlant {
 public:
  explicit FakePlant(MujocoWorld& world) : world_(world) {}
  const ServoStates& states() const override { return states_; }
  double pulse_us(std::size_t servo) const override { return 1000.0 + static_cast<double>(servo); }
  BusStatus Write(double t_s, const ServoCommands& commands) override {
    written.push_back({t_s, commands.target_rad[kNeck]});
    target_rad_ = commands.target_rad[kNeck];
    return BusStatus::kOk;
  }
  BusStatus Advance(int step, double t_step_s, const ServoCommands& /*commands*/) override {
    steps.push_back({step, t_step_s});
    world_.SetServoTarget(kNeck, target_rad_);
    return step == 1 ? advance_status : BusStatus::kOk;
  }
  void Finish(double t_end_s) override {
    finished.push_back(t_end_s);
    states_.position_rad[kNeck] = target_rad_;
  }

  struct Written {
    double t_s, neck_rad;
  };
  struct Step {
    int step;
    double t_s;
  };
  std::vector<Written> written;
  std::vector<Step> steps;
  std::vector<double> finished;
  BusStatus advance_status = BusStatus::kOk;

 private:
  MujocoWorld& world_;
  ServoStates states_;
  double target_rad_ = 0.0;
};

TEST(LoopEyeSourceTest, ThePerceptionSeesTheSourcesImagesAndTheSourceCanEndTheRun) {
  HeadOnly head;
  FakeEyes eyes(cv::Scalar(0, 0, 0), 2);  // black: perception refuses both eyes each tick
  Perception perception(LoadPerceptionConfig(MEXI_SOURCE_DIR "/config/perception.yaml"),
                        CameraIntrinsics{64, 48, 60.0});
  Loop dut({head.world.get(), &eyes, &perception}, kTick_s);
  EXPECT_EQ(dut.Tick(0), TickOutcome::kRan);
  EXPECT_EQ(dut.record().left_eye.data, eyes.image_.data);  // the image itself, no copy
  EXPECT_EQ(dut.record().left_seen, &perception.left());
  EXPECT_EQ(perception.rejected_frames(FrameFault::kBlack), 2u);
  EXPECT_EQ(dut.Tick(1), TickOutcome::kRan);
  EXPECT_EQ(dut.Tick(2), TickOutcome::kEyesEnded);
  EXPECT_EQ(perception.rejected_frames(FrameFault::kBlack), 6u);
  EXPECT_TRUE(dut.record().percepts.percepts.empty());
  EXPECT_DOUBLE_EQ(dut.record().percepts.t_s, 2 * kTick_s);
}

TEST(LoopCommandSourceTest, TheSourceSeesTheTicksTimeAndThePlantsStatesAndItsCommandsAreWritten) {
  HeadOnly head;
  FakeCommands commands;
  FakePlant plant(head.world->world());
  Loop dut({head.world.get(), nullptr, nullptr, &commands, &plant}, kTick_s);
  for (int k = 0; k < 3; ++k) dut.Tick(k);
  ASSERT_EQ(commands.calls.size(), 3u);
  EXPECT_DOUBLE_EQ(commands.calls[0].dt_s, 0.0);  // the first tick has no previous one
  EXPECT_DOUBLE_EQ(commands.calls[1].dt_s, kTick_s);
  EXPECT_DOUBLE_EQ(commands.calls[2].t_s, 2 * kTick_s);
  // the states of the previous tick's end, as the plant reported them
  EXPECT_DOUBLE_EQ(commands.calls[0].neck_state_rad, 0.0);
  EXPECT_DOUBLE_EQ(commands.calls[2].neck_state_rad, 0.2);
  ASSERT_EQ(plant.written.size(), 3u);
  EXPECT_DOUBLE_EQ(plant.written[2].t_s, 2 * kTick_s);
  EXPECT_DOUBLE_EQ(plant.written[2].neck_rad, 0.3);
  EXPECT_DOUBLE_EQ(dut.record().commands.target_rad[kNeck], 0.3);
  ASSERT_EQ(dut.record().model_signals.size(), 1u);  // Describe ran after the tick
  EXPECT_DOUBLE_EQ(dut.record().model_signals[0], 3.0);
}

TEST(LoopServoPlantTest, ThePlantIsAdvancedEveryPhysicsStepAndTheSimulatedServosFollowIt) {
  HeadOnly head;
  FakeCommands commands;
  FakePlant plant(head.world->world());
  Loop dut({head.world.get(), nullptr, nullptr, &commands, &plant}, kTick_s);
  const double step_s = head.world->world().timestep_s();
  const int steps = dut.steps_per_tick();
  ASSERT_EQ(steps, static_cast<int>(std::lround(kTick_s / step_s)));
  dut.Tick(0);
  ASSERT_EQ(plant.steps.size(), static_cast<std::size_t>(steps));
  EXPECT_EQ(plant.steps.back().step, steps - 1);
  EXPECT_DOUBLE_EQ(plant.steps.back().t_s, (steps - 1) * step_s);
  ASSERT_EQ(plant.finished.size(), 1u);
  EXPECT_DOUBLE_EQ(plant.finished[0], kTick_s);
  EXPECT_EQ(dut.record().pulse_us[3], 1003.0);  // the pulses in force, from the plant
  // a bad read-back during the tick shows in the record
  plant.advance_status = BusStatus::kTimeout;
  dut.Tick(1);
  EXPECT_EQ(dut.record().bus_status, BusStatus::kTimeout);
  plant.advance_status = BusStatus::kOk;
  // the simulated neck follows the plant's set point (0.1 rad more each tick) within a second
  for (int k = 2; k < 5; ++k) dut.Tick(k);
  commands.hold_rad = 0.1;
  for (int k = 5; k < 30; ++k) dut.Tick(k);
  EXPECT_NEAR(dut.record().position_rad[kNeck], 0.1, 0.02);
  EXPECT_EQ(dut.record().bus_status, BusStatus::kOk);
  EXPECT_GT(dut.times().physics_s, 0.0);
}

TEST(LoopTest, WithoutPartsTheWorldStillSteps) {
  HeadOnly head;
  Loop dut({head.world.get()}, kTick_s);
  dut.Tick(0);
  dut.Tick(1);
  EXPECT_NEAR(head.world->world().time_s(), 2 * kTick_s, 1e-9);
  EXPECT_TRUE(dut.record().left_eye.empty());
  EXPECT_EQ(dut.record().left_seen, nullptr);
  EXPECT_THROW({ Loop no_world(LoopParts{}, kTick_s); }, std::invalid_argument);
}

TEST(ScriptCommandsTest, KeyframesApplyFromTheirTimeOnAndTheTowerRunsBeside) {
  auto tower = ModelTower::FromFiles(MEXI_SOURCE_DIR "/config/behavior.yaml", MEXI_SOURCE_DIR "/config/emotion.yaml");
  std::vector<ServoKeyframe> script(2);
  script[0].t_s = 0.0;
  script[0].target_rad[kNeck] = 0.4;
  script[0].velocity_rad_s = 2.0;
  script[1].t_s = 0.08;
  script[1].target_rad[kNeck] = -0.2;
  LedLevels leds{};
  leds[5] = 200;
  script[1].led_level = leds;
  ScriptCommands dut(script, *tower);
  ServoCommands commands;
  PerceptFrame percepts;
  dut.Decide(0.0, 0.0, percepts, ServoStates{}, &commands);
  EXPECT_DOUBLE_EQ(commands.target_rad[kNeck], 0.4);
  EXPECT_DOUBLE_EQ(commands.velocity_rad_s[kNeck], 2.0);
  dut.Decide(0.04, 0.04, percepts, ServoStates{}, &commands);
  EXPECT_DOUBLE_EQ(commands.target_rad[kNeck], 0.4);  // held until the next keyframe
  dut.Decide(0.08, 0.04, percepts, ServoStates{}, &commands);
  EXPECT_DOUBLE_EQ(commands.target_rad[kNeck], -0.2);
  EXPECT_EQ(commands.led_level[5], 200);
  TickRecord record;
  dut.Describe(&record);
  EXPECT_EQ(record.model_signals.size(), tower->signal_names().size());
  EXPECT_FALSE(record.speech.has_value());
}

TEST(TickSignalsTest, NamesMatchTheFilledValuesAndAbsentValuesAreNaN) {
  const TickSignals dut({"visitor"}, {"emotion.joy", "drive.communication"});
  const auto& names = dut.names();
  EXPECT_EQ(names.front(), "t");
  EXPECT_EQ(names[dut.model_offset()], "emotion.joy");
  EXPECT_EQ(dut.model_count(), 2u);
  TickRecord r;
  r.t_s = 1.5;
  r.truth.resize(1);
  r.truth[0].distance_m = 2.25;
  r.model_signals = {0.75, -0.5};
  r.commands.led_level[7] = 9;
  r.bus_status = BusStatus::kTimeout;
  Percept face;
  face.strength = 0.6;
  face.distance_m = 1.2;
  r.percepts.percepts.push_back(face);
  std::vector<double> values(names.size());
  dut.Fill(r, values);
  const auto at = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return values[static_cast<std::size_t>(it - names.begin())];
  };
  EXPECT_DOUBLE_EQ(at("t"), 1.5);
  EXPECT_DOUBLE_EQ(at("percept.face.strength"), 0.6);
  EXPECT_DOUBLE_EQ(at("percept.face.distance"), 1.2);
  EXPECT_DOUBLE_EQ(at("percept.toy.strength"), 0.0);
  EXPECT_TRUE(std::isnan(at("percept.toy.distance")));
  EXPECT_DOUBLE_EQ(at("truth.visitor.distance"), 2.25);
  EXPECT_DOUBLE_EQ(at("drive.communication"), -0.5);
  EXPECT_DOUBLE_EQ(at("led.brow_right_3.level"), 9.0);
  EXPECT_DOUBLE_EQ(at("bus.ok"), 0.0);
  EXPECT_TRUE(std::isnan(at("speech.opening")));  // a run that does not speak
  r.speech = SpeechSample{0.25, true};
  dut.Fill(r, values);
  EXPECT_DOUBLE_EQ(at("speech.opening"), 0.25);
  EXPECT_DOUBLE_EQ(at("speech.speaking"), 1.0);
}

}  // namespace
}  // namespace mexi
