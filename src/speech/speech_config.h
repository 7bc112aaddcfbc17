#pragma once
// config/speech.yaml: the voice of each emotion, how the mouth follows the audio, and the short
// utterances per situation (docs/speech-and-viewer.md).

#include <map>
#include <string>
#include <vector>

#include "speech/mouth_envelope.h"
#include "speech/speech_synth.h"

namespace mexi {

struct SpeechConfig {
  /// One emotion's voice and mouth shape.
  struct EmotionVoice {
    VoiceSettings voice;
    MouthShape mouth;
  };
  /// Something MEXI says in a situation.
  struct Utterances {
    std::string trigger;             // what the Speak behaviour says ("greet_face", ...)
    std::string emotion;             // whose voice speaks it (a key of `emotions`)
    std::vector<std::string> texts;  // said in turn, one per trigger
    double cooldown_s = 10.0;        // no repeat of this trigger sooner than this
    int line = 0;                    // where it was defined, for messages
  };

  bool enabled = true;
  std::string data_path;                         // espeak-ng data folder; empty = default
  std::map<std::string, EmotionVoice> emotions;  // must contain "neutral"
  EnvelopeParams envelope;
  std::vector<Utterances> utterances;

  /// The voice of `emotion`, or neutral's when it has none.
  const EmotionVoice& VoiceFor(const std::string& emotion) const;
  /// The utterances of `trigger`, or nullptr.
  const Utterances* Find(const std::string& trigger) const;
};

/// Parses speech YAML text; `file` names it in errors. @throws InputError(file, line, what).
SpeechConfig ParseSpeechConfig(const std::string& text, const std::string& file);
/// Loads config/speech.yaml or another file. @throws InputError.
SpeechConfig LoadSpeechConfig(const std::string& path);

}  // namespace mexi
