#include "speech/speech_config.h"

#include <fmt/format.h>

#include <set>

#include "common/yaml_fields.h"

namespace mexi {

namespace {

using yaml::CheckKeys;
using yaml::Fail;
using yaml::Field;
using yaml::Get;
using yaml::Integer;
using yaml::NumberIn;
using yaml::Require;
using yaml::String;

SpeechConfig::EmotionVoice ReadEmotionVoice(const std::string& file, const YAML::Node& n, const std::string& name,
                                            const std::string& language) {
  const std::string where = "emotions." + name;
  CheckKeys(file, n, where, {"language", "pitch", "range", "rate_wpm", "volume", "mouth_upper_rad", "mouth_lower_rad"});
  SpeechConfig::EmotionVoice e;
  e.voice.language = Field(n, "language") ? String(file, Field(n, "language"), where + ".language") : language;
  if (e.voice.language.empty()) Fail(file, n, where + ".language: must not be empty");
  e.voice.pitch = static_cast<int>(Integer(file, Require(file, n, "pitch", where), where + ".pitch", 0, 100));
  if (Field(n, "range")) e.voice.range = static_cast<int>(Integer(file, Field(n, "range"), where + ".range", 0, 100));
  e.voice.rate_wpm = static_cast<int>(Integer(file, Require(file, n, "rate_wpm", where), where + ".rate_wpm", 80, 450));
  if (Field(n, "volume"))
    e.voice.volume = static_cast<int>(Integer(file, Field(n, "volume"), where + ".volume", 0, 200));
  if (Field(n, "mouth_upper_rad")) {
    e.mouth.upper_rad = NumberIn(file, Field(n, "mouth_upper_rad"), where + ".mouth_upper_rad", 0.0, 0.6);
  }
  if (Field(n, "mouth_lower_rad")) {
    e.mouth.lower_rad = NumberIn(file, Field(n, "mouth_lower_rad"), where + ".mouth_lower_rad", 0.0, 0.6);
  }
  return e;
}

EnvelopeParams ReadEnvelope(const std::string& file, const YAML::Node& n) {
  CheckKeys(file, n, "mouth", {"period_s", "full_open_rms", "gate_rms", "attack_s", "release_s"});
  EnvelopeParams p;
  if (Field(n, "period_s")) p.period_s = NumberIn(file, Field(n, "period_s"), "mouth.period_s", 1e-3, 1.0);
  if (Field(n, "full_open_rms")) {
    p.full_open_rms = NumberIn(file, Field(n, "full_open_rms"), "mouth.full_open_rms", 1e-3, 1.0);
  }
  if (Field(n, "gate_rms")) p.gate_rms = NumberIn(file, Field(n, "gate_rms"), "mouth.gate_rms", 0.0, 0.5);
  if (Field(n, "attack_s")) p.attack_s = NumberIn(file, Field(n, "attack_s"), "mouth.attack_s", 0.0, 2.0);
  if (Field(n, "release_s")) p.release_s = NumberIn(file, Field(n, "release_s"), "mouth.release_s", 0.0, 2.0);
  if (p.gate_rms >= p.full_open_rms) Fail(file, n, "mouth: gate_rms must be below full_open_rms");
  return p;
}

SpeechConfig::Utterances ReadUtterances(const std::string& file, const YAML::Node& n, const SpeechConfig& config) {
  CheckKeys(file, n, "an utterance", {"trigger", "emotion", "text", "texts", "cooldown_s"});
  SpeechConfig::Utterances u;
  u.line = yaml::LineOf(n);
  u.trigger = String(file, Require(file, n, "trigger", "an utterance"), "trigger");
  if (u.trigger.empty()) Fail(file, n, "trigger: must not be empty");
  const std::string where = "utterance '" + u.trigger + "'";
  u.emotion = Field(n, "emotion") ? String(file, Field(n, "emotion"), where + ".emotion") : "neutral";
  if (!config.emotions.contains(u.emotion)) {
    Fail(file, Field(n, "emotion"), fmt::format("{}: emotion '{}' has no voice in 'emotions'", where, u.emotion));
  }
  const YAML::Node one = Field(n, "text"), many = Field(n, "texts");
  if (one && many) Fail(file, n, where + ": give 'text' or 'texts', not both");
  if (one) {
    u.texts.push_back(String(file, one, where + ".text"));
  } else {
    const YAML::Node list = yaml::List(file, Require(file, n, "texts", where), where + ".texts", 1);
    for (const auto& t : list) u.texts.push_back(String(file, t, where + ".texts"));
  }
  for (const auto& t : u.texts) {
    if (t.find_first_not_of(" \t") == std::string::npos) Fail(file, n, where + ": a text is empty");
    if (t.size() > 300) Fail(file, n, where + ": a text is longer than 300 characters (keep utterances short)");
  }
  u.cooldown_s = NumberIn(file, Require(file, n, "cooldown_s", where), where + ".cooldown_s", 0.0, 3600.0);
  return u;
}

SpeechConfig Parse(const YAML::Node& root, const std::string& file) {
  CheckKeys(file, root, "speech config", {"enabled", "data_path", "language", "emotions", "mouth", "utterances"});
  SpeechConfig c;
  Get(file, root, "enabled", &c.enabled);
  Get(file, root, "data_path", &c.data_path);
  std::string language = "en";
  Get(file, root, "language", &language);

  const YAML::Node emotions = Require(file, root, "emotions", "speech config");
  if (!emotions.IsMap()) Fail(file, emotions, "emotions: expected a mapping of emotion name to voice");
  for (const auto& kv : emotions) {
    const std::string name = String(file, kv.first, "emotions: an emotion name");
    c.emotions[name] = ReadEmotionVoice(file, kv.second, name, language);
  }
  if (!c.emotions.contains("neutral")) Fail(file, emotions, "emotions: a 'neutral' voice is required");
  if (Field(root, "mouth")) c.envelope = ReadEnvelope(file, Field(root, "mouth"));

  const YAML::Node list = yaml::List(file, Require(file, root, "utterances", "speech config"), "utterances");
  std::set<std::string> seen;
  for (const auto& n : list) {
    SpeechConfig::Utterances u = ReadUtterances(file, n, c);
    if (!seen.insert(u.trigger).second) Fail(file, n, fmt::format("trigger '{}' is defined twice", u.trigger));
    c.utterances.push_back(std::move(u));
  }
  return c;
}

}  // namespace

const SpeechConfig::EmotionVoice& SpeechConfig::VoiceFor(const std::string& emotion) const {
  const auto it = emotions.find(emotion);
  return it != emotions.end() ? it->second : emotions.at("neutral");
}

const SpeechConfig::Utterances* SpeechConfig::Find(const std::string& trigger) const {
  for (const auto& u : utterances) {
    if (u.trigger == trigger) return &u;
  }
  return nullptr;
}

SpeechConfig ParseSpeechConfig(const std::string& text, const std::string& file) {
  return Parse(yaml::LoadText(text, file), file);
}

SpeechConfig LoadSpeechConfig(const std::string& path) { return Parse(yaml::LoadFile(path), path); }

}  // namespace mexi
