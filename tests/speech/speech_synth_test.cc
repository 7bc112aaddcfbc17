// espeak-ng synthesis: audio of a plausible length, deterministic, voices that differ, and a
// clear error when the data is missing.

#include "speech/speech_synth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace mexi {
namespace {

double Rms(const std::vector<int16_t>& pcm) {
  double s = 0.0;
  for (int16_t v : pcm) s += static_cast<double>(v) * v;
  return pcm.empty() ? 0.0 : std::sqrt(s / pcm.size()) / 32768.0;
}

// mean pitch proxy: zero crossings per second of the voiced part
double ZeroCrossingsPerS(const Utterance& u) {
  int crossings = 0;
  for (std::size_t i = 1; i < u.pcm.size(); ++i) crossings += (u.pcm[i - 1] < 0) != (u.pcm[i] < 0);
  return crossings / u.duration_s();
}

TEST(SpeechSynthTest, KnownTextHasTheExpectedLength) {
  SpeechSynth dut;
  EXPECT_GE(dut.sample_rate_hz(), 8000);
  EXPECT_LE(dut.sample_rate_hz(), 48000);
  VoiceSettings voice;
  voice.rate_wpm = 175;
  // 7 words at 175 wpm: about 2.4 s of speech, plus espeak's pauses
  const Utterance u = dut.Synthesize("Hello, my name is MEXI. Nice to meet you.", voice);
  EXPECT_EQ(u.sample_rate_hz, dut.sample_rate_hz());
  EXPECT_GT(u.duration_s(), 1.5);
  EXPECT_LT(u.duration_s(), 4.5);
  EXPECT_GT(Rms(u.pcm), 0.02) << "the audio is (nearly) silent";
}

TEST(SpeechSynthTest, SameTextGivesTheSameSamples) {
  SpeechSynth dut;
  VoiceSettings joy;
  joy.pitch = 70;
  const Utterance a = dut.Synthesize("Hello there!", joy);
  const Utterance b = dut.Synthesize("Is anybody there?", VoiceSettings{});
  const Utterance c = dut.Synthesize("Hello there!", joy);
  ASSERT_FALSE(a.pcm.empty());
  EXPECT_EQ(a.pcm, c.pcm);
  EXPECT_NE(a.pcm, b.pcm);
}

TEST(SpeechSynthTest, SlowerRateIsLongerAndHigherPitchIsHigher) {
  SpeechSynth dut;
  VoiceSettings slow, fast, low, high;
  slow.rate_wpm = 110;
  fast.rate_wpm = 220;
  low.pitch = 20;
  high.pitch = 80;
  const std::string text = "I am so lonely, is anybody there?";
  const Utterance s = dut.Synthesize(text, slow), f = dut.Synthesize(text, fast);
  EXPECT_GT(s.duration_s(), 1.4 * f.duration_s());
  const Utterance l = dut.Synthesize(text, low), h = dut.Synthesize(text, high);
  EXPECT_GT(ZeroCrossingsPerS(h), ZeroCrossingsPerS(l));
}

TEST(SpeechSynthTest, EmptyTextIsSilence) {
  SpeechSynth dut;
  EXPECT_TRUE(dut.Synthesize("", VoiceSettings{}).pcm.empty());
}

TEST(SpeechSynthTest, MissingDataOrVoiceThrowsAClearMessage) {
  try {
    SpeechSynth bad("/nonexistent/espeak-ng-data");
    FAIL() << "no error for a missing data folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/espeak-ng-data"), std::string::npos) << e.what();
  }
  // a good folder still works afterwards
  SpeechSynth dut;
  VoiceSettings klingon;
  klingon.language = "no-such-voice";
  EXPECT_THROW(dut.Synthesize("hello", klingon), std::runtime_error);
  EXPECT_FALSE(dut.Synthesize("hello", VoiceSettings{}).pcm.empty());
  SpeechSynth second;  // shares the one synthesiser
  EXPECT_EQ(second.Synthesize("hello", VoiceSettings{}).pcm, dut.Synthesize("hello", VoiceSettings{}).pcm);
  EXPECT_THROW(SpeechSynth("/usr"), std::runtime_error) << "cannot switch data folders";
}

}  // namespace
}  // namespace mexi
