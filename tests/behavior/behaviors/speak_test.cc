#include "behavior/behaviors/speak.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "behavior/behavior_system.h"
#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace mexi {
namespace {

// a voice that says what it is told unless busy, with a fixed envelope per tick
class FakePort final : public SpeechPort {
 public:
  std::optional<std::size_t> BehaviorIndex(std::string_view name) const override {
    if (name == "FollowFace") return 0;
    return std::nullopt;
  }
  std::optional<std::size_t> EmotionIndex(std::string_view name) const override {
    if (name == "anger") return 0;
    return std::nullopt;
  }
  double Influence(std::size_t /*b*/) const override { return influence; }
  double Emotion(std::size_t /*e*/) const override { return anger; }
  double EmotionThreshold(std::size_t /*e*/) const override { return 0.6; }
  bool Say(std::string_view utterance, double t_s) override {
    if (t_s < busy_until_s && !talks_over_itself) return false;
    said.push_back({std::string(utterance), t_s});
    busy_until_s = t_s + utterance_s;
    return true;
  }
  bool Speaking(double t_s) const override { return !said.empty() && t_s < busy_until_s; }
  MouthPoseRad LastMouthCommand() const override {
    if (system == nullptr) return commanded;
    MouthPoseRad pose{};
    for (std::size_t i = 0; i < kMouthServos.size(); ++i)
      pose[i] = system->commands().target_rad[Index(kMouthServos[i])];
    return pose;
  }
  MouthPoseRad Mouth(double t_s, const MouthPoseRad& rest_rad, double* opening) override {
    *opening = Speaking(t_s) ? 0.5 : 0.0;
    MouthPoseRad pose = rest_rad;
    pose[0] += 0.1 * *opening;  // upper corners up, lower down
    pose[1] += 0.1 * *opening;
    pose[2] -= 0.3 * *opening;
    pose[3] -= 0.3 * *opening;
    return pose;
  }

  struct Line {
    std::string utterance;
    double t_s;
  };
  double influence = 0.0, anger = 0.0, utterance_s = 0.2, busy_until_s = -1.0;
  bool talks_over_itself = false;  // a voice that would say anything at any time
  MouthPoseRad commanded{};        // the last mouth command, unless `system` has it
  const BehaviorSystem* system = nullptr;
  std::vector<Line> said;
};

BehaviorSpec SpecOf(const std::string& text) {
  BehaviorSpec spec;
  spec.file = "test.yaml";
  spec.node = yaml::LoadText(text, "test.yaml");
  spec.name = spec.type = "Speak";
  return spec;
}

constexpr char kTwoCues[] = R"(
vote: 0.9
says:
  - {utterance: greet_face, when: {behavior_wins: FollowFace}}
  - {utterance: face_too_close, when: {emotion_above: anger}}
  - {utterance: tux, when: {percept: tux, strength: 0.7}}
)";

struct Ticker {
  Speak& dut;
  PerceptFrame frame;
  BehaviorInput in;
  BehaviorOutput out;
  explicit Ticker(Speak& s) : dut(s) { in.percepts = &frame; }
  const BehaviorOutput& At(double t_s) {
    in.t_s = t_s;
    dut.Tick(in, &out);
    return out;
  }
};

GTEST_TEST(Speak, SaysOnTheRisingEdgeOfItsSituationOnly) {
  Speak dut(SpecOf(kTwoCues));
  FakePort port;
  dut.Connect(&port);
  Ticker tick(dut);
  tick.At(0.00);
  EXPECT_TRUE(port.said.empty());
  port.influence = 1.0;
  tick.At(0.04);
  tick.At(0.08);
  tick.At(0.40);  // still winning, no longer speaking: no second greeting
  ASSERT_EQ(port.said.size(), 1u);
  EXPECT_EQ(port.said[0].utterance, "greet_face");
  EXPECT_DOUBLE_EQ(port.said[0].t_s, 0.04);
  port.influence = 0.5;
  tick.At(0.44);
  port.influence = 1.0;
  tick.At(0.48);
  ASSERT_EQ(port.said.size(), 2u);
  EXPECT_DOUBLE_EQ(port.said[1].t_s, 0.48);
}

GTEST_TEST(Speak, EmotionAtItsThresholdAndPerceptAtItsStrength) {
  Speak dut(SpecOf(kTwoCues));
  FakePort port;
  dut.Connect(&port);
  Ticker tick(dut);
  port.anger = 0.59;
  tick.At(0.0);
  EXPECT_TRUE(port.said.empty()) << "anger below its threshold 0.6";
  port.anger = 0.6;
  tick.At(0.04);
  ASSERT_EQ(port.said.size(), 1u);
  EXPECT_EQ(port.said[0].utterance, "face_too_close");
  tick.frame.percepts.push_back({.type = PerceptType::kTux, .strength = 0.69});
  tick.At(1.0);
  EXPECT_EQ(port.said.size(), 1u) << "tux weaker than the cue's 0.7";
  tick.frame.percepts[0].strength = 0.7;
  tick.At(1.04);
  ASSERT_EQ(port.said.size(), 2u);
  EXPECT_EQ(port.said[1].utterance, "tux");
}

GTEST_TEST(Speak, VotesOnTheMouthOnlyWhileTheSoundPlays) {
  Speak dut(SpecOf(kTwoCues));
  FakePort port;
  dut.Connect(&port);
  Ticker tick(dut);
  port.commanded = {0.1, 0.2, 0.3, 0.4};
  EXPECT_EQ(tick.At(0.0).servo[Index(Servo::kMouthLowerLeft)].vote, 0.0) << "silent: no say on the mouth";
  port.influence = 1.0;
  const BehaviorOutput& out = tick.At(0.04);
  const ServoVote& lower = out.servo[Index(Servo::kMouthLowerLeft)];
  EXPECT_EQ(lower.vote, 0.9);
  EXPECT_EQ(lower.mode, VoteMode::kCompetitive);
  EXPECT_EQ(lower.velocity_rad_s, 0.0);
  // the lips open from the pose commanded before the sound started
  EXPECT_NEAR(lower.nominal_rad, 0.3 - 0.3 * 0.5, 1e-12);
  EXPECT_NEAR(out.servo[Index(Servo::kMouthUpperLeft)].nominal_rad, 0.1 + 0.1 * 0.5, 1e-12);
  EXPECT_EQ(out.servo[Index(Servo::kNeckPan)].vote, 0.0);
  EXPECT_EQ(dut.speaking_cue(), 0);
  // the rest pose stays that of the start even when the command moves on
  port.commanded[2] = -0.5;
  EXPECT_NEAR(tick.At(0.08).servo[Index(Servo::kMouthLowerLeft)].nominal_rad, 0.15, 1e-12);
  EXPECT_EQ(tick.At(0.28).servo[Index(Servo::kMouthLowerLeft)].vote, 0.0) << "the sound ended at 0.24";
  EXPECT_EQ(dut.speaking_cue(), -1);
}

// Speak itself keeps MEXI from talking over itself: a situation that begins while it speaks
// is dropped (not queued), even with a voice that would take it
GTEST_TEST(Speak, NothingNewWhileItSpeaks) {
  Speak dut(SpecOf(kTwoCues));
  FakePort port;
  port.talks_over_itself = true;
  dut.Connect(&port);
  Ticker tick(dut);
  port.influence = 1.0;
  tick.At(0.00);  // greet_face, playing until 0.20
  port.anger = 0.7;
  tick.At(0.04);  // anger begins while it speaks
  tick.At(0.08);
  tick.frame.percepts.push_back({.type = PerceptType::kTux, .strength = 0.9});
  tick.At(0.16);
  ASSERT_EQ(port.said.size(), 1u) << port.said.back().utterance;
  EXPECT_EQ(dut.speaking_cue(), 0);
  tick.At(0.40);  // silent again, but anger and tux began long ago: no late remark
  EXPECT_EQ(port.said.size(), 1u);
  tick.frame.percepts.clear();
  tick.At(0.44);
  tick.frame.percepts.push_back({.type = PerceptType::kTux, .strength = 0.9});
  tick.At(0.48);
  ASSERT_EQ(port.said.size(), 2u);
  EXPECT_EQ(port.said[1].utterance, "tux");
  EXPECT_EQ(dut.speaking_cue(), 2);
}

GTEST_TEST(Speak, MinimumGapBetweenUtterances) {
  Speak dut(SpecOf(R"(
min_gap_s: 1.0
says:
  - {utterance: greet_face, when: {behavior_wins: FollowFace}}
  - {utterance: face_too_close, when: {emotion_above: anger, level: 0.3}}
)"));
  FakePort port;
  port.utterance_s = 0.1;
  dut.Connect(&port);
  Ticker tick(dut);
  port.influence = 1.0;
  tick.At(0.0);
  port.anger = 0.3;
  tick.At(0.5);  // the first utterance is over, but the gap is not
  port.anger = 0.0;
  tick.At(1.0);
  port.anger = 0.4;
  tick.At(1.04);
  ASSERT_EQ(port.said.size(), 2u);
  EXPECT_EQ(port.said[1].utterance, "face_too_close");
  EXPECT_DOUBLE_EQ(port.said[1].t_s, 1.04);
}

GTEST_TEST(Speak, SilentWithoutAPort) {
  Speak dut(SpecOf(kTwoCues));
  Ticker tick(dut);
  for (const auto& v : tick.At(0.0).servo) EXPECT_EQ(v.vote, 0.0);
}

GTEST_TEST(Speak, BadConfigIsAnInputErrorAtItsLine) {
  const auto fails_at = [](const std::string& text, int line) {
    try {
      Speak dut(SpecOf(text));
      FakePort port;
      dut.Connect(&port);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  };
  fails_at("says:\n  - {utterance: a, when: {behavior_wins: FollowFace, percept: tux}}\n", 2);
  fails_at("says:\n  - {utterance: a, when: {percept: penguin}}\n", 2);
  fails_at("says:\n  - {utterance: a, when: {emotion_above: anger, level: 1.5}}\n", 2);
  fails_at("says:\n  - {utterance: a}\n", 2);
  fails_at("says:\n  - {utterance: a, when: {behavior_wins: Dance}}\n", 2);  // unknown at Connect
  fails_at("says:\n  - {utterance: a, when: {emotion_above: boredom}}\n", 2);
  fails_at("shout: true\n", 1);
}

// merged by the accumulator like any other vote: while Speak speaks its pose wins the mouth
// over the expression's (listed before it, equal weight), afterwards the expression has it back
GTEST_TEST(Speak, TheAccumulatorGivesTheMouthToSpeakWhileItSpeaks) {
  BehaviorSystem system(ParseBehaviorSystemConfig(yaml::LoadText(R"(
behaviors:
  - {name: FollowFace, gain: 1.0}
  - name: Speak
    says: [{utterance: greet_face, when: {behavior_wins: FollowFace}}]
  - name: Smile
    gain: 1.0
    pose: {mouth_upper_left: 0.35, mouth_upper_right: 0.35, mouth_lower_left: 0.45, mouth_lower_right: 0.45}
)",
                                                                 "test.yaml"),
                                                  "test.yaml"));
  auto& speak = dynamic_cast<Speak&>(system.behavior(*system.Find("Speak")));
  FakePort port;
  port.system = &system;
  speak.Connect(&port);
  PerceptFrame frame;
  BehaviorInput in;
  in.percepts = &frame;
  system.Tick(in);
  const std::size_t lower = Index(Servo::kMouthLowerLeft);
  EXPECT_DOUBLE_EQ(system.commands().target_rad[lower], 0.45) << "silent: the smile";
  port.influence = 1.0;
  in.t_s = 0.04;
  system.Tick(in);
  EXPECT_NEAR(system.commands().target_rad[lower], 0.45 - 0.3 * 0.5, 1e-12);
  EXPECT_EQ(system.accumulator().top(lower), static_cast<int>(*system.Find("Speak")));
  EXPECT_EQ(system.commands().velocity_rad_s[lower], 0.0);
  EXPECT_DOUBLE_EQ(system.influence()[*system.Find("Speak")], 1.0);
  in.t_s = 0.4;
  system.Tick(in);
  EXPECT_DOUBLE_EQ(system.commands().target_rad[lower], 0.45) << "the utterance is over";
  EXPECT_DOUBLE_EQ(system.influence()[*system.Find("Speak")], 0.0);
}

}  // namespace
}  // namespace mexi
