#pragma once
// Text to speech with libespeak-ng: int16 mono PCM at espeak's sample rate, synthesised
// synchronously in the caller's thread (no audio device, no background thread).

#include <cstdint>
#include <string>
#include <vector>

namespace mexi {

/// One espeak-ng voice setting (an emotion's voice, see config/speech.yaml).
struct VoiceSettings {
  std::string language = "en";  // espeak-ng voice name ("en", "en-us", "de", ...)
  int pitch = 50;               // base pitch 0..100, 50 = normal
  int range = 50;               // pitch range 0..100, 0 = monotone
  int rate_wpm = 175;           // words per minute, 80..450
  int volume = 100;             // amplitude 0..200, 100 = normal
};

/// Synthesised audio: mono, signed 16 bit.
struct Utterance {
  std::vector<int16_t> pcm;
  int sample_rate_hz = 0;
  double duration_s() const { return sample_rate_hz > 0 ? static_cast<double>(pcm.size()) / sample_rate_hz : 0.0; }
};

/// Wraps espeak-ng's process-wide synthesiser, initialised at the first utterance of the
/// process (its sample rate read from the data before) and kept until the process ends
/// (espeak-ng cannot be initialised twice): a run that never speaks does not start it. Same text and voice give the
/// same samples: each utterance is synthesised in a short-lived forked child from the same
/// initial state (a few ms per utterance). Thread-safe; instances share the one synthesiser.
class SpeechSynth {
 public:
  /// Uses espeak-ng's data in `data_path` (empty: the library's default data folder), which the
  /// process's first SpeechSynth chose.
  /// @throws std::runtime_error naming the cause when the data is missing, or when the process
  /// chose another path. A missing voice throws at the first utterance.
  explicit SpeechSynth(const std::string& data_path = "");
  ~SpeechSynth();
  SpeechSynth(const SpeechSynth&) = delete;
  SpeechSynth& operator=(const SpeechSynth&) = delete;

  /// Speaks `text` (UTF-8, plain text) with `voice`, initialising espeak-ng first if nobody did.
  /// @throws std::runtime_error when espeak-ng cannot be initialised, the voice is unknown or
  /// synthesis fails.
  Utterance Synthesize(const std::string& text, const VoiceSettings& voice);

  int sample_rate_hz() const { return sample_rate_hz_; }

 private:
  std::string data_path_;
  int sample_rate_hz_ = 0;
};

}  // namespace mexi
