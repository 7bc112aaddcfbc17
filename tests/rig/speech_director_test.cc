// The run's voice and the behaviours that speak: the director connects the one Speak of the
// shipped config without asking any behaviour's type, refuses an utterance speech.yaml lacks
// and a second speaking behaviour, and leaves no behaviour connected to a director it did not
// finish making.

#include "rig/speech_director.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include "common/input_error.h"
#include "behavior/behavior_system.h"
#include "emotion/model_tower.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

const std::string kBehaviors = MEXI_SOURCE_DIR "/config/behavior.yaml";
const std::string kEmotions = MEXI_SOURCE_DIR "/config/emotion.yaml";
const std::string kSpeech = MEXI_SOURCE_DIR "/config/speech.yaml";

std::string Read(const std::string& path) {
  std::ostringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

// a copy of `path` with `from` replaced by `to` (once), in the test's temporary folder
std::string Edited(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = Read(path);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path copy = fs::temp_directory_path() / ("mexi_speech_director_" + fs::path(path).filename().string());
  std::ofstream(copy) << text;
  return copy.string();
}

std::string MessageOf(const std::function<void()>& make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SpeechDirectorTest, OnlySpeakOfTheShippedBehavioursSpeaks) {
  auto tower = ModelTower::FromFiles(kBehaviors, kEmotions);
  const BehaviorSystem& behaviors = tower->behaviors();
  const auto speak = behaviors.Find("Speak");
  ASSERT_TRUE(speak);
  EXPECT_TRUE(behaviors.behavior(*behaviors.Find("FollowFace")).utterances().empty());
  EXPECT_EQ(behaviors.behavior(*speak).utterances().front(), "greet_face");
  // Speak's cues resolved through the director: its behaviours are the tower's
  SpeechDirector director(kSpeech, 5.0, *tower);
  EXPECT_EQ(director.BehaviorIndex("FollowFace"), behaviors.Find("FollowFace"));
  EXPECT_FALSE(director.Speaking(0.0));
}

TEST(SpeechDirectorTest, AnUtteranceSpeechYamlLacksIsBadInput) {
  auto tower = ModelTower::FromFiles(Edited(kBehaviors, "utterance: toy,", "utterance: toys,"), kEmotions);
  const std::string message = MessageOf([&] { SpeechDirector(kSpeech, 5.0, *tower); });
  EXPECT_NE(message.find("behaviour Speak says 'toys', which has no utterances here"), std::string::npos) << message;
}

TEST(SpeechDirectorTest, ASecondSpeakingBehaviourIsRefusedAndNoneStaysConnected) {
  const std::string speak = "  - name: Speak\n    gain: 1.0\n";
  auto tower = ModelTower::FromFiles(
      Edited(kBehaviors, speak, "  - name: Murmur\n    type: Speak\n    gain: 1.0\n    says: []\n" + speak), kEmotions);
  const std::string message = MessageOf([&] { SpeechDirector(kSpeech, 5.0, *tower); });
  EXPECT_NE(message.find("behaviours Murmur and Speak both speak; list one Speak"), std::string::npos) << message;
  // the director that refused them is gone, and Murmur, connected before Speak was seen, was
  // disconnected: its tick asks no port (a dangling one would be a use after free, which the
  // sanitizer build reports)
  BehaviorSystem& behaviors = tower->behaviors();
  for (std::size_t b = 0; b < behaviors.size(); ++b) behaviors.set_gain(b, 1.0);
  PerceptFrame nothing;
  behaviors.Tick(BehaviorInput{0.0, 0.04, &nothing, {}});
}

}  // namespace
}  // namespace mexi
