#pragma once
// Speech in the loop (paper §3, §4.3): the Behavior System's Speak behaviours choose what MEXI
// says and when (config/behavior.yaml) and vote on the mouth; this is their SpeechPort. It
// owns the voice (config/speech.yaml: espeak-ng, the sound track, the mouth envelope) and
// shows Speak the model tower's state. The audio track is written beside the trace and muxed
// into the video.
//
// Sound and mouth in step: an utterance's sound is placed on the track at the tick in which
// Speak starts it, and the same tick's Speak vote already carries the mouth pose for that
// tick's audio, so the first mouth frame goes out in the Write that belongs to the sound's
// first tick (docs/speech-and-viewer.md, "Action Control: sound and mouth in step").

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "behavior/behaviors/speak.h"
#include "emotion/model_tower.h"
#include "speech/speaker.h"
#include "speech/speech_config.h"
#include "speech/speech_synth.h"

namespace mexi {

class SpeechDirector final : public SpeechPort {
 public:
  /// Connects every Speak behaviour of `tower`, which must outlive this object.
  /// @throws InputError for a bad speech config or a Speak cue naming an unknown behaviour,
  /// emotion or utterance; std::runtime_error when espeak-ng is unusable.
  SpeechDirector(const std::string& speech_config_path, double duration_s, ModelTower& tower);
  ~SpeechDirector() override;
  SpeechDirector(const SpeechDirector&) = delete;
  SpeechDirector& operator=(const SpeechDirector&) = delete;

  const Speaker& speaker() const { return *speaker_; }
  double opening() const { return speaker_->opening(); }
  /// Seconds spent in the voice (synthesis, envelope) since the last call; for the loop's timing.
  double TakeVoiceSeconds();

  // SpeechPort
  std::optional<std::size_t> BehaviorIndex(std::string_view name) const override;
  std::optional<std::size_t> EmotionIndex(std::string_view name) const override;
  double Influence(std::size_t behavior) const override;
  double Emotion(std::size_t emotion) const override;
  double EmotionThreshold(std::size_t emotion) const override;
  bool Say(std::string_view utterance, double t_s) override;
  bool Speaking(double t_s) const override;
  MouthPoseRad LastMouthCommand() const override;
  MouthPoseRad Mouth(double t_s, const MouthPoseRad& rest_rad, double* opening) override;

 private:
  // connects every behaviour that speaks, after checking its utterances
  void ConnectSpeakers(const std::string& speech_config_path);
  void Disconnect();

  SpeechConfig config_;
  SpeechSynth synth_;
  std::unique_ptr<Speaker> speaker_;
  ModelTower& tower_;
  // the behaviours that speak (at most one), connected to this port
  std::vector<Behavior*> speakers_;
  double voice_s_ = 0.0;
};

}  // namespace mexi
