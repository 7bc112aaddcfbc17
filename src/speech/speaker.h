#pragma once
// The voice the Speak behaviour uses (through rig/speech_director.h): triggers become
// utterances on the run's sound track (with cooldowns, one utterance at a time), and each
// tick's audio moves the mouth.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "speech/mouth_envelope.h"
#include "speech/speech_config.h"
#include "speech/speech_synth.h"
#include "speech/speech_track.h"

namespace mexi {

class Speaker {
 public:
  /// One line of what was said (for the trace or a log).
  struct Said {
    double t_s = 0.0;
    std::string trigger;
    std::string emotion;
    std::string text;
    double duration_s = 0.0;
  };

  /// `synth` must outlive the speaker. The track lasts `duration_s` (the run's length).
  Speaker(const SpeechConfig& config, SpeechSynth* synth, double duration_s);

  /// Fires `trigger` at simulated time `t_s`. Says the trigger's next text (in turn) unless the
  /// trigger is unknown, cooling down, or an utterance is still playing (MEXI does not talk over
  /// itself; the trigger is then dropped, not queued). Returns what was said (valid until the
  /// next Trigger), or nullptr.
  const Said* Trigger(const std::string& trigger, double t_s);

  /// The mouth offsets for the tick [t_s, t_s + period) (call once per tick, in time order):
  /// the envelope of that tick's audio, shaped by the speaking emotion's MouthShape.
  MouthAngles MouthOffsets(double t_s);

  double opening() const { return envelope_.opening(); }
  bool IsSpeaking(double t_s) const { return track_.IsSpeaking(t_s); }
  const SpeechTrack& track() const { return track_; }
  const std::vector<Said>& said() const { return said_; }

 private:
  const Utterance& Synthesized(const std::string& text, const std::string& emotion);

  const SpeechConfig& config_;
  SpeechSynth* synth_;
  SpeechTrack track_;
  MouthEnvelope envelope_;
  std::map<std::string, double> last_said_s_;                       // per trigger
  std::map<std::string, std::size_t> next_text_;                    // per trigger
  std::map<std::pair<std::string, std::string>, Utterance> cache_;  // (emotion, text)
  std::vector<Said> said_;
  std::string speaking_emotion_ = "neutral";
};

}  // namespace mexi
