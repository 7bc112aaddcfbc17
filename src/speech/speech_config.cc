#include "speech/speech_config.h"

#include <fmt/format.h>

#include <set>

#include "common/yaml_keys.h"

namespace mexi {

namespace {

namespace y = mexi::yaml;

// emotions.<name>: its voice, then its mouth shape (one list of keys in errors)
SpeechConfig::EmotionVoice ReadEmotionVoice(const std::string& file, const YAML::Node& n, const std::string& name,
                                            const std::string& language) {
  const std::string where = "emotions." + name;
  const std::string prefix = where + ".";
  const y::Key<VoiceSettings> voice[] = {
      y::Always<VoiceSettings>("language",
                               [&language](const y::Slot& s, VoiceSettings* v) {
                                 // the file's language unless the voice names its own
                                 v->language = s.value.IsDefined() ? y::String(s.file, s.value, s.what) : language;
                                 if (v->language.empty()) y::Fail(s.file, s.map, s.what + ": must not be empty");
                               }),
      y::Required("pitch", &VoiceSettings::pitch, 0, 100), y::Optional("range", &VoiceSettings::range, 0, 100),
      y::Required("rate_wpm", &VoiceSettings::rate_wpm, 80, 450),
      y::Optional("volume", &VoiceSettings::volume, 0, 200)};
  const y::Key<MouthShape> mouth[] = {y::Optional("mouth_upper_rad", &MouthShape::upper_rad, 0.0, 0.6),
                                      y::Optional("mouth_lower_rad", &MouthShape::lower_rad, 0.0, 0.6)};
  y::CheckKeys(file, n, where, y::Names(voice), y::Names(mouth));
  const y::Map map{file, n, where, prefix};
  SpeechConfig::EmotionVoice e;
  y::ReadKeys(map, voice, &e.voice);
  y::ReadKeys(map, mouth, &e.mouth);
  return e;
}

EnvelopeParams ReadEnvelope(const std::string& file, const YAML::Node& n) {
  const y::Key<EnvelopeParams> keys[] = {y::Optional("period_s", &EnvelopeParams::period_s, 1e-3, 1.0),
                                         y::Optional("full_open_rms", &EnvelopeParams::full_open_rms, 1e-3, 1.0),
                                         y::Optional("gate_rms", &EnvelopeParams::gate_rms, 0.0, 0.5),
                                         y::Optional("attack_s", &EnvelopeParams::attack_s, 0.0, 2.0),
                                         y::Optional("release_s", &EnvelopeParams::release_s, 0.0, 2.0)};
  EnvelopeParams p;
  y::Read({file, n, "mouth", "mouth."}, keys, &p);
  if (p.gate_rms >= p.full_open_rms) y::Fail(file, n, "mouth: gate_rms must be below full_open_rms");
  return p;
}

using Utterances = SpeechConfig::Utterances;

// errors name an utterance by its trigger, read first
std::string WhereOf(const Utterances& u) { return "utterance '" + u.trigger + "'"; }
std::string LabelOf(const y::Slot& s, const Utterances& u) { return WhereOf(u) + "." + std::string(s.key); }

void ReadTrigger(const y::Slot& s, Utterances* u) {
  u->trigger = y::String(s.file, s.value, s.what);
  if (u->trigger.empty()) y::Fail(s.file, s.map, "trigger: must not be empty");
}

// whose voice: neutral's unless given; it must have one
void ReadUtteranceEmotion(const y::Slot& s, const SpeechConfig& config, Utterances* u) {
  u->emotion = s.value.IsDefined() ? y::String(s.file, s.value, LabelOf(s, *u)) : "neutral";
  if (!config.emotions.contains(u->emotion)) {
    y::Fail(s.file, s.value, fmt::format("{}: emotion '{}' has no voice in 'emotions'", WhereOf(*u), u->emotion));
  }
}

void ReadText(const y::Slot& s, Utterances* u) { u->texts.push_back(y::String(s.file, s.value, LabelOf(s, *u))); }

// `texts`, unless `text` (read just before) gave the one text; then every text is checked
void ReadTexts(const y::Slot& s, Utterances* u) {
  const std::string where = WhereOf(*u);
  const bool text_given = !u->texts.empty();
  if (text_given && s.value.IsDefined()) y::Fail(s.file, s.map, where + ": give 'text' or 'texts', not both");
  if (!text_given) {
    const std::string label = LabelOf(s, *u);
    for (const auto& t : y::List(s.file, s.Require(where), label, 1)) u->texts.push_back(y::String(s.file, t, label));
  }
  for (const auto& t : u->texts) {
    if (t.find_first_not_of(" \t") == std::string::npos) y::Fail(s.file, s.map, where + ": a text is empty");
    if (t.size() > 300) {
      y::Fail(s.file, s.map, where + ": a text is longer than 300 characters (keep utterances short)");
    }
  }
}

Utterances ReadUtterances(const std::string& file, const YAML::Node& n, const SpeechConfig& config) {
  const y::Key<Utterances> keys[] = {
      y::Required<Utterances>("trigger", ReadTrigger),
      y::Always<Utterances>("emotion",
                            [&config](const y::Slot& s, Utterances* u) { ReadUtteranceEmotion(s, config, u); }),
      y::Optional<Utterances>("text", ReadText), y::Always<Utterances>("texts", ReadTexts),
      y::Always<Utterances>("cooldown_s", [](const y::Slot& s, Utterances* u) {
        u->cooldown_s = y::NumberIn(s.file, s.Require(WhereOf(*u)), LabelOf(s, *u), 0.0, 3600.0);
      })};
  Utterances u;
  u.line = y::LineOf(n);
  y::Read({file, n, "an utterance"}, keys, &u);
  return u;
}

void ReadEmotions(const y::Slot& s, const std::string& language, SpeechConfig* c) {
  if (!s.value.IsMap()) y::Fail(s.file, s.value, "emotions: expected a mapping of emotion name to voice");
  for (const auto& kv : s.value) {
    const std::string name = y::String(s.file, kv.first, "emotions: an emotion name");
    c->emotions[name] = ReadEmotionVoice(s.file, kv.second, name, language);
  }
  if (!c->emotions.contains("neutral")) y::Fail(s.file, s.value, "emotions: a 'neutral' voice is required");
}

void ReadUtteranceList(const y::Slot& s, SpeechConfig* c) {
  std::set<std::string> seen;
  for (const auto& n : y::List(s.file, s.value, s.what)) {
    Utterances u = ReadUtterances(s.file, n, *c);
    if (!seen.insert(u.trigger).second) y::Fail(s.file, n, fmt::format("trigger '{}' is defined twice", u.trigger));
    c->utterances.push_back(std::move(u));
  }
}

SpeechConfig Parse(const YAML::Node& root, const std::string& file) {
  std::string language = "en";  // every voice's unless it names its own
  const y::Key<SpeechConfig> keys[] = {
      y::Optional("enabled", &SpeechConfig::enabled),
      y::Optional("data_path", &SpeechConfig::data_path),
      y::Optional<SpeechConfig>(
          "language", [&language](const y::Slot& s, SpeechConfig*) { language = y::String(s.file, s.value, s.what); }),
      y::Required<SpeechConfig>("emotions",
                                [&language](const y::Slot& s, SpeechConfig* c) { ReadEmotions(s, language, c); }),
      y::Optional<SpeechConfig>("mouth",
                                [](const y::Slot& s, SpeechConfig* c) { c->envelope = ReadEnvelope(s.file, s.value); }),
      y::Required<SpeechConfig>("utterances", ReadUtteranceList)};
  SpeechConfig c;
  y::Read({file, root, "speech config"}, keys, &c);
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
