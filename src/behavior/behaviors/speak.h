#pragma once
// Speech as a behaviour (paper §3: the Behavior System's nominal values are for the mechanics
// and the audio output). Speak chooses an utterance when one of its configured situations
// begins, starts its sound, and while the sound plays votes on the four mouth servos for the
// lip pose that follows the audio, merged by the accumulator like any other vote.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "behavior/behavior.h"
#include "behavior/behavior_factory.h"
#include "behavior/speech_port.h"

namespace mexi {

/// When an utterance is said. Each fires on its rising edge (the situation begins).
struct SpeechCue {
  enum class When : std::uint8_t { kBehaviorWins, kEmotionAbove, kPercept };
  std::string utterance;  // trigger name in config/speech.yaml
  When when = When::kBehaviorWins;
  std::string subject;  // behaviour or emotion name
  PerceptType percept = PerceptType::kFace;
  std::optional<double> level;  // emotion: default its threshold; percept: strength (default 0.5)
  int line = 0;
  // resolved by Connect
  std::size_t index = 0;
  double resolved_level = 0.0;
  bool before = false;  // the situation held in the previous tick
};

/// Config (config/behavior.yaml, type Speak):
///   vote            the lower lip corners' vote while speaking (default 1)
///   upper_vote      the upper corners' vote (default `vote`); below 1, an expression at full
///                   gain keeps its upper lip (and so stays dominant) while the lower one speaks
///   mode            default competitive: the speaking mouth is one pose, not a blend
///   min_gap_s       no utterance starts sooner than this after the last one began (default 0)
///   says            list of {utterance, when: {behavior_wins: B} | {emotion_above: E, level}
///                   | {percept: face|toy|tux|noise, strength}}
class Speak final : public Behavior {
 public:
  explicit Speak(const BehaviorSpec& spec);

  VoteMode primary_mode() const override { return mode_; }
  /// Resolves the cues' names; `port` null disconnects. @throws InputError for an unknown
  /// behaviour or emotion name (at the cue's line).
  void Connect(SpeechPort* port);
  std::vector<std::string> utterances() const override;
  bool ConnectSpeech(SpeechPort* port) override {
    Connect(port);
    return true;
  }

  const std::vector<SpeechCue>& cues() const { return cues_; }
  /// The cue whose utterance is playing (index into cues()), or -1.
  int speaking_cue() const { return speaking_cue_; }
  double opening() const { return opening_; }

 protected:
  void Compute(const BehaviorInput& in, BehaviorOutput* out) override;

 private:
  bool Holds(const SpeechCue& cue, const PerceptFrame& percepts) const;
  void StartUtterances(const BehaviorInput& in);

  std::string file_;
  double vote_ = 1.0;
  std::optional<double> upper_vote_;
  VoteMode mode_ = VoteMode::kCompetitive;
  double min_gap_s_ = 0.0;
  std::vector<SpeechCue> cues_;
  SpeechPort* port_ = nullptr;
  int speaking_cue_ = -1;
  std::optional<double> last_start_s_;
  MouthPoseRad rest_rad_{};
  bool voicing_ = false;  // the mouth is Speak's (sound plays or the lips still close)
  double opening_ = 0.0;
};

}  // namespace mexi
