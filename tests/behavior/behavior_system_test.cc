#include "behavior/behavior_system.h"

#include <gtest/gtest.h>

#include "common/bad_number_cases.h"
#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace mexi {
namespace {

BehaviorSystemConfig Parse(const std::string& text) {
  return ParseBehaviorSystemConfig(yaml::LoadText(text, "test.yaml"), "test.yaml");
}

// the line of the InputError thrown by f, or -1
template <class F>
int ErrorLine(F f, std::string* message = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return e.line();
  }
  return -1;
}

GTEST_TEST(BehaviorSystem, LoadsTheShippedConfig) {
  const BehaviorSystem dut(LoadBehaviorSystemConfig(MEXI_SOURCE_DIR "/config/behavior.yaml"));
  const std::vector<std::string> expected = {"LookAround", "FollowFace",    "FollowToy", "TurnToSound",
                                             "AvoidTux",   "Speak",         "Smile",     "LookSad",
                                             "LookAngry",  "LookDisgusted", "Neutral"};
  EXPECT_EQ(dut.Names(), expected);
  EXPECT_EQ(dut.gain(*dut.Find("LookAround")), 1.0);
  EXPECT_EQ(LoadBehaviorSystemConfig(MEXI_SOURCE_DIR "/config/behavior.yaml").switch_margin, 0.0);
  EXPECT_EQ(Parse("switch_margin: 0.05\nbehaviors:\n  - name: Neutral\n").switch_margin, 0.05);
  EXPECT_EQ(dut.behavior(*dut.Find("FollowFace")).primary_mode(), VoteMode::kCompetitive);
  EXPECT_EQ(dut.behavior(*dut.Find("Smile")).primary_mode(), VoteMode::kCooperative);
  EXPECT_EQ(dut.behavior(*dut.Find("Speak")).primary_mode(), VoteMode::kCompetitive);
  EXPECT_FALSE(dut.Find("Nobody").has_value());
}

GTEST_TEST(BehaviorSystem, ErrorsNameTheLine) {
  std::string message;
  EXPECT_EQ(ErrorLine([] { BehaviorSystem(Parse("behaviors:\n  - name: Foo\n")); }, &message), 2);
  EXPECT_NE(message.find("unknown behaviour type 'Foo'"), std::string::npos) << message;
  EXPECT_EQ(ErrorLine([] { Parse("behaviors:\n  - name: Neutral\n    gain: 1.5\n"); }, &message), 3);
  EXPECT_NE(message.find("gain"), std::string::npos) << message;
  EXPECT_EQ(ErrorLine(
                [] {
                  BehaviorSystem(
                      Parse("behaviors:\n  - name: Neutral\n    pose: {mouth_upper_left: 0.1}\n"
                            "    voet: 0.3\n"));
                },
                &message),
            4);
  EXPECT_NE(message.find("unknown field 'voet'"), std::string::npos) << message;
  EXPECT_EQ(ErrorLine([] { BehaviorSystem(Parse("behaviors:\n  - name: Neutral\n    pose: {mouth_middle: 0.1}\n")); },
                      &message),
            3);
  EXPECT_NE(message.find("unknown servo 'mouth_middle'"), std::string::npos) << message;
  EXPECT_EQ(ErrorLine([] { Parse("behaviors:\n  - name: Neutral\n  - name: Neutral\n"); }, &message), 3);
  EXPECT_EQ(ErrorLine([] { Parse("behaviours: []\n"); }, &message), 1);
}

using testing::BadField;

class BadBehaviorNumber : public ::testing::TestWithParam<testing::BadNumberCase> {};

TEST_P(BadBehaviorNumber, IsAnInputErrorNamingFileLineAndField) {
  testing::ExpectBadNumberRejected([](const std::string& text) { BehaviorSystem dut(Parse(text)); }, "test.yaml",
                                   GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Fields, BadBehaviorNumber,
    testing::BadNumbers(
        {BadField{"gain", "behaviors:\n  - name: Neutral\n    gain: @\n    pose: {mouth_upper_left: 0.1}\n", 3, "gain"},
         BadField{"vote", "behaviors:\n  - name: Smile\n    pose: {mouth_upper_left: 0.1}\n    vote: @\n", 4, "vote"},
         BadField{"pose", "behaviors:\n  - name: Smile\n    pose:\n      mouth_upper_left: @\n", 4,
                  "pose.mouth_upper_left"},
         BadField{"leds",
                  "behaviors:\n  - name: Smile\n    pose: {ear_left_tilt: 0}\n"
                  "    leds: [0, 0, @, 0, 0, 0, 0, 0]\n",
                  4, "leds"},
         BadField{"period",
                  "behaviors:\n  - name: LookAround\n    motions:\n"
                  "      - {servos: [neck_pan], amplitude_rad: 0.5, period_s: @}\n",
                  4, "period_s"},
         BadField{"vote_scale", "behaviors:\n  - name: FollowFace\n    vote_scale: @\n", 3, "vote_scale"},
         BadField{"away", "behaviors:\n  - name: AvoidTux\n    away_rad: @\n", 3, "away_rad"},
         BadField{"switch_margin", "switch_margin: @\nbehaviors:\n  - name: Neutral\n", 1, "switch_margin"}}),
    testing::BadNumberCaseName);

GTEST_TEST(BehaviorSystem, TwoInstancesOfOneTypeAndGainClamping) {
  BehaviorSystem dut(Parse(R"(behaviors:
  - {name: Calm, type: Neutral, gain: 0.5, pose: {mouth_upper_left: 0.1}}
  - {name: Grin, type: Smile, gain: 0.0, pose: {mouth_upper_left: 0.4}}
)"));
  EXPECT_EQ(dut.size(), 2u);
  EXPECT_EQ(dut.name(1), "Grin");
  dut.set_gain(1, 3.0);
  EXPECT_EQ(dut.gain(1), 1.0);
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  dut.Tick(in);
  EXPECT_EQ(dut.commands().target_rad[Index(Servo::kMouthUpperLeft)], 0.4);
  EXPECT_EQ(dut.influence()[1], 1.0 / 1.5);
  EXPECT_EQ(dut.max_weight()[0], 0.5);
}

// a scripted stand-in swapped in by type name, as BT.CPP's substitution rules do
class ScriptedNeck final : public Behavior {
 public:
  explicit ScriptedNeck(const BehaviorSpec& spec) : Behavior(spec.name) {}
  VoteMode primary_mode() const override { return VoteMode::kCompetitive; }

 protected:
  void Compute(const BehaviorInput& in, BehaviorOutput* out) override {
    out->servo[Index(Servo::kNeckPan)] = {0.01 * in.t_s, 1.0, VoteMode::kCompetitive, 2.0};
  }
};

GTEST_TEST(BehaviorSystem, FactorySubstitutesABehaviour) {
  BehaviorFactory factory = MakeDefaultBehaviorFactory();
  factory.Register<ScriptedNeck>("FollowFace");
  BehaviorSystem dut(LoadBehaviorSystemConfig(MEXI_SOURCE_DIR "/config/behavior.yaml"), factory);
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  in.t_s = 20.0;
  dut.Tick(in);
  EXPECT_EQ(dut.commands().target_rad[Index(Servo::kNeckPan)], 0.2);
  EXPECT_EQ(dut.influence()[*dut.Find("FollowFace")], 1.0);
}

}  // namespace
}  // namespace mexi
