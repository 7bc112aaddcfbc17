// The speaker: triggers with cooldowns on the run's track, and the mouth moving with the audio
// tick by tick.

#include "speech/speaker.h"

#include <gtest/gtest.h>

namespace mexi {
namespace {

SpeechConfig Config() {
  return ParseSpeechConfig(R"(
emotions:
  neutral: {pitch: 50, rate_wpm: 170}
  joy: {pitch: 70, rate_wpm: 190, mouth_upper_rad: 0.2, mouth_lower_rad: 0.4}
utterances:
  - {trigger: greet_face, emotion: joy, texts: ["Hello!", "Hi there!"], cooldown_s: 10}
  - {trigger: loud_noise, text: "Whoa!", cooldown_s: 1}
)",
                           "speaker_test.yaml");
}

TEST(SpeakerTest, CooldownsTurnsAndNoTalkingOverItself) {
  const SpeechConfig config = Config();
  SpeechSynth synth;
  Speaker dut(config, &synth, 30.0);
  const Speaker::Said* first = dut.Trigger("greet_face", 1.0);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->text, "Hello!");
  EXPECT_EQ(first->emotion, "joy");
  const double end_s = 1.0 + first->duration_s;
  EXPECT_GT(first->duration_s, 0.3);
  EXPECT_EQ(dut.Trigger("loud_noise", 1.1), nullptr) << "still speaking";
  EXPECT_EQ(dut.Trigger("greet_face", 5.0), nullptr) << "cooling down";
  EXPECT_EQ(dut.Trigger("no_such_trigger", 5.0), nullptr);
  ASSERT_NE(dut.Trigger("loud_noise", end_s + 0.01), nullptr);
  const Speaker::Said* second = dut.Trigger("greet_face", 11.5);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->text, "Hi there!") << "texts are said in turn";
  EXPECT_EQ(dut.said().size(), 3u);
  EXPECT_TRUE(dut.IsSpeaking(11.6));
  EXPECT_FALSE(dut.IsSpeaking(0.5));
}

TEST(SpeakerTest, MouthMovesOnlyWhileSpeaking) {
  const SpeechConfig config = Config();
  SpeechSynth synth;
  Speaker dut(config, &synth, 6.0);
  ASSERT_NE(dut.Trigger("greet_face", 2.0), nullptr);
  double max_before = 0, max_during = 0;
  for (int k = 0; k < 150; ++k) {
    const double t = k * 0.04;
    const MouthAngles a = dut.MouthOffsets(t);
    EXPECT_GE(a[0], 0.0);
    EXPECT_LE(a[2], 0.0);
    EXPECT_LE(a[0], 0.2 + 1e-12);
    EXPECT_GE(a[2], -0.4 - 1e-12);
    if (t < 2.0) max_before = std::max(max_before, dut.opening());
    if (dut.IsSpeaking(t)) max_during = std::max(max_during, dut.opening());
  }
  EXPECT_EQ(max_before, 0.0);
  EXPECT_GT(max_during, 0.5);
  EXPECT_EQ(dut.opening(), 0.0) << "closed after the utterance";
}

TEST(SpeakerTest, SameTriggersGiveTheSameTrack) {
  const SpeechConfig config = Config();
  std::vector<int16_t> first;
  for (int run = 0; run < 2; ++run) {
    SpeechSynth synth;
    Speaker dut(config, &synth, 4.0);
    dut.Trigger("greet_face", 0.5);
    dut.Trigger("loud_noise", 2.5);
    if (run == 0)
      first = dut.track().Samples();
    else
      EXPECT_EQ(dut.track().Samples(), first);
  }
}

}  // namespace
}  // namespace mexi
