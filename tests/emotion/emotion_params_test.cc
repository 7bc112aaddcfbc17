#include "emotion/emotion_params.h"

#include <gtest/gtest.h>

#include "behavior/behavior_system.h"
#include "common/bad_number_cases.h"
#include "common/input_error.h"
#include "common/yaml_fields.h"
#include "emotion/emotion_engine.h"

namespace mexi {
namespace {

EmotionParams Parse(const std::string& text) {
  return ParseEmotionParams(yaml::LoadText(text, "emo.yaml"), "emo.yaml");
}

const std::vector<BehaviorInfo> kBehaviors = {{"LookAround", VoteMode::kCooperative},
                                              {"FollowFace", VoteMode::kCompetitive},
                                              {"FollowToy", VoteMode::kCompetitive},
                                              {"Smile", VoteMode::kCooperative}};

template <class F>
int ErrorLine(F f, std::string* message) {
  try {
    f();
  } catch (const InputError& e) {
    *message = e.what();
    return e.line();
  }
  return -1;
}

GTEST_TEST(EmotionParams, ShippedConfigMatchesTheShippedBehaviours) {
  const BehaviorSystem behaviors(LoadBehaviorSystemConfig(MEXI_SOURCE_DIR "/config/behavior.yaml"));
  const EmotionEngine dut(LoadEmotionParams(MEXI_SOURCE_DIR "/config/emotion.yaml"), behaviors);
  EXPECT_EQ(dut.emotion_count(), 4u);
  EXPECT_EQ(dut.emotion_name(0), "joy");
  EXPECT_EQ(dut.drive_count(), 2u);
  EXPECT_EQ(dut.params().drives[0].satisfied_by, std::vector<std::string>{"FollowFace"});
  const std::vector<std::string> signals = {"emotion.joy",      "emotion.anger",       "emotion.sadness",
                                            "emotion.disgust",  "drive.communication", "drive.playing",
                                            "drive.exploration"};
  EXPECT_EQ(dut.signal_names(), signals);
  EXPECT_EQ(dut.params().emotions[0].threshold, 1.0);  // paper §6: joy threshold 1
  EXPECT_EQ(dut.params().drives[0].upper_threshold, 0.0);
  EXPECT_EQ(dut.params().drives[0].lower_threshold, 0.0);
}

GTEST_TEST(EmotionParams, ParseErrorsNameTheLine) {
  std::string m;
  EXPECT_EQ(ErrorLine([] { Parse("emotions:\n  - {name: joy, treshold: 1}\n"); }, &m), 2);
  EXPECT_NE(m.find("unknown field 'treshold'"), std::string::npos) << m;
  EXPECT_EQ(ErrorLine([] { Parse("emotions:\n  - name: joy\n    threshold: 2\n"); }, &m), 3);
  EXPECT_EQ(ErrorLine(
                [] {
                  Parse(
                      "emotions: []\ndrives:\n  - {name: c, priority: 1, satisfied_by: [A],\n"
                      "     upper_threshold: -0.1, lower_threshold: 0.1}\n");
                },
                &m),
            3);
  EXPECT_NE(m.find("lower_threshold"), std::string::npos) << m;
  EXPECT_EQ(ErrorLine([] { Parse("emotions: []\nstimuli:\n  - {emotion: joy, on: percept, percept: face}\n"); }, &m),
            3);
  EXPECT_NE(m.find("exactly one of"), std::string::npos) << m;
  EXPECT_EQ(
      ErrorLine([] { Parse("emotions: []\nstimuli:\n  - {emotion: joy, on: percept, percept: cat, set_to: 1}\n"); },
                &m),
      3);
  EXPECT_EQ(ErrorLine([] { Parse("emotions: []\ndrives: {a: 1}\n"); }, &m), 2);
}

using testing::BadField;

class BadEmotionNumber : public ::testing::TestWithParam<testing::BadNumberCase> {};

TEST_P(BadEmotionNumber, IsAnInputErrorNamingFileLineAndField) {
  testing::ExpectBadNumberRejected([](const std::string& text) { Parse(text); }, "emo.yaml", GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Fields, BadEmotionNumber,
    testing::BadNumbers(
        {BadField{"threshold", "emotions:\n  - name: joy\n    threshold: @\n", 3, "threshold"},
         BadField{"decay", "emotions:\n  - {name: joy, decay_per_s: @}\n", 2, "decay_per_s"},
         BadField{"priority", "emotions: []\ndrives:\n  - name: c\n    satisfied_by: [A]\n    priority: @\n", 5,
                  "priority"},
         BadField{"excitation",
                  "emotions: []\ndrives:\n  - {name: c, priority: 1, satisfied_by: [A],\n"
                  "     excitation_per_s: @}\n",
                  4, "excitation_per_s"},
         BadField{"rate", "emotions: []\nstimuli:\n  - {emotion: joy, on: percept, percept: face, rate_per_s: @}\n", 3,
                  "rate_per_s"},
         BadField{"max_distance",
                  "emotions: []\nstimuli:\n  - emotion: anger\n    on: percept\n    percept: face\n"
                  "    max_distance_m: @\n    set_to: 1\n",
                  6, "max_distance_m"},
         BadField{"link", "emotions: []\ninterdependencies:\n  - {from: joy, to: sadness, rate_per_s: @}\n", 3,
                  "rate_per_s"},
         BadField{"dominance", "emotions: []\ndominance:\n  cooperative_influence: @\n", 3, "cooperative_influence"}}),
    testing::BadNumberCaseName);

GTEST_TEST(EmotionParams, NamesAreResolvedAgainstTheBehaviours) {
  std::string m;
  EXPECT_EQ(ErrorLine(
                [] {
                  EmotionEngine(Parse("emotions:\n  - {name: joy}\n  - {name: anger, behaviors: [Frown]}\n"),
                                kBehaviors);
                },
                &m),
            3);
  EXPECT_NE(m.find("unknown behaviour 'Frown'"), std::string::npos) << m;
  EXPECT_EQ(ErrorLine(
                [] {
                  EmotionEngine(Parse("emotions:\n  - {name: joy, behaviors: [FollowFace]}\ndrives:\n"
                                      "  - {name: c, priority: 1, satisfied_by: [FollowFace]}\n"),
                                kBehaviors);
                },
                &m),
            4);
  EXPECT_NE(m.find("managed by both"), std::string::npos) << m;
  EXPECT_EQ(ErrorLine(
                [] {
                  EmotionEngine(Parse("emotions: []\ndrives:\n"
                                      "  - {name: c, priority: 1, satisfied_by: [FollowFace]}\n"
                                      "  - {name: p, priority: 1, satisfied_by: [FollowToy]}\n"),
                                kBehaviors);
                },
                &m),
            4);
  EXPECT_NE(m.find("share priority"), std::string::npos) << m;
  EXPECT_EQ(ErrorLine(
                [] {
                  EmotionEngine(Parse("emotions: [{name: joy}]\nstimuli:\n"
                                      "  - {emotion: glee, on: percept, percept: toy, rate_per_s: 1}\n"),
                                kBehaviors);
                },
                &m),
            3);
  EXPECT_NE(m.find("unknown emotion 'glee'"), std::string::npos) << m;
}

}  // namespace
}  // namespace mexi
