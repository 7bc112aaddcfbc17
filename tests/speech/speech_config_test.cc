// config/speech.yaml loads and every emotion's voice differs as documented; bad input names the
// file and line.

#include "speech/speech_config.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace mexi {
namespace {

const std::string kConfig = std::string(MEXI_SOURCE_DIR) + "/config/speech.yaml";

TEST(SpeechConfigTest, ShippedConfigHasEveryEmotionAndSituation) {
  const SpeechConfig c = LoadSpeechConfig(kConfig);
  for (const char* e : {"neutral", "joy", "sadness", "anger", "disgust"}) EXPECT_TRUE(c.emotions.contains(e)) << e;
  for (const char* t : {"greet_face", "alone", "face_too_close", "tux", "toy", "loud_noise"}) {
    const auto* u = c.Find(t);
    ASSERT_NE(u, nullptr) << t;
    EXPECT_FALSE(u->texts.empty());
    EXPECT_GT(u->cooldown_s, 0.0);
  }
  EXPECT_EQ(c.Find("greet_face")->emotion, "joy");
  EXPECT_EQ(c.Find("alone")->emotion, "sadness");
  EXPECT_EQ(c.Find("face_too_close")->emotion, "anger");
  EXPECT_EQ(c.Find("tux")->emotion, "disgust");
  // joy brighter and faster, sadness lower and slower than neutral
  const auto& n = c.VoiceFor("neutral").voice;
  EXPECT_GT(c.VoiceFor("joy").voice.pitch, n.pitch);
  EXPECT_GT(c.VoiceFor("joy").voice.rate_wpm, n.rate_wpm);
  EXPECT_LT(c.VoiceFor("sadness").voice.pitch, n.pitch);
  EXPECT_LT(c.VoiceFor("sadness").voice.rate_wpm, n.rate_wpm);
  EXPECT_EQ(c.VoiceFor("no-such-emotion").voice.pitch, n.pitch) << "falls back to neutral";
  EXPECT_DOUBLE_EQ(c.envelope.period_s, 0.04);
}

std::string Base(const std::string& utterances) {
  return "emotions:\n"
         "  neutral: {pitch: 50, rate_wpm: 170}\n"
         "  joy: {pitch: 70, rate_wpm: 190}\n"
         "utterances:\n" +
         utterances;
}

void ExpectErrorAtLine(const std::string& text, int line, const std::string& fragment) {
  try {
    ParseSpeechConfig(text, "speech.yaml");
    FAIL() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "speech.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SpeechConfigTest, MinimalConfigParses) {
  const SpeechConfig c = ParseSpeechConfig(Base("  - {trigger: hi, emotion: joy, text: Hello, cooldown_s: 3}\n"), "x");
  ASSERT_EQ(c.utterances.size(), 1u);
  EXPECT_EQ(c.utterances[0].texts, std::vector<std::string>{"Hello"});
  EXPECT_EQ(c.utterances[0].line, 5);
  EXPECT_EQ(c.VoiceFor("joy").voice.language, "en");
}

TEST(SpeechConfigTest, ErrorsNameTheLine) {
  ExpectErrorAtLine(Base("  - {trigger: hi, emotion: joy, text: Hello, cooldown_s: -1}\n"), 5, "cooldown_s");
  ExpectErrorAtLine(Base("  - {trigger: hi, emotion: fear, text: Hello, cooldown_s: 1}\n"), 5, "fear");
  ExpectErrorAtLine(Base("  - {trigger: hi, text: Hello, cooldown_s: 1, colour: red}\n"), 5, "colour");
  ExpectErrorAtLine(Base("  - {trigger: hi, texts: [], cooldown_s: 1}\n"), 5, "texts");
  ExpectErrorAtLine(Base("  - {trigger: hi, text: Hello}\n"), 5, "cooldown_s");
  ExpectErrorAtLine(Base("  - {trigger: hi, text: a, cooldown_s: 1}\n  - {trigger: hi, text: b, cooldown_s: 1}\n"), 6,
                    "twice");
  ExpectErrorAtLine("emotions:\n  joy: {pitch: 70, rate_wpm: 190}\nutterances: []\n", 2, "neutral");
  ExpectErrorAtLine("emotions:\n  neutral: {pitch: 50, rate_wpm: 1000}\nutterances: []\n", 2, "rate_wpm");
  ExpectErrorAtLine("emotions:\n  neutral:\n    pitch: 150\n    rate_wpm: 100\nutterances: []\n", 3, "pitch");
  ExpectErrorAtLine(
      "emotions:\n  neutral: {pitch: 50, rate_wpm: 100}\nmouth: {gate_rms: 0.2, full_open_rms: 0.1}\n"
      "utterances: []\n",
      3, "gate_rms");
  ExpectErrorAtLine("emotions: {neutral: {pitch: 50, rate_wpm: 100}}\nutterances: [\n", 3, "YAML");
  EXPECT_THROW(LoadSpeechConfig("/nonexistent/speech.yaml"), InputError);
}

}  // namespace
}  // namespace mexi
