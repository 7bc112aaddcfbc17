#include "rig/speech_director.h"

#include <fmt/format.h>

#include "common/input_error.h"
#include "loop/stage_clock.h"

namespace mexi {

namespace {
// times a call into the voice on the loop's stage clock: synthesising an utterance is not the
// model tower's cost (the loop takes this time out of the decide stage's)
class VoiceTimer {
 public:
  explicit VoiceTimer(double* total_s) : total_s_(total_s) {}
  ~VoiceTimer() { *total_s_ += clock_.Lap(); }
  VoiceTimer(const VoiceTimer&) = delete;
  VoiceTimer& operator=(const VoiceTimer&) = delete;

 private:
  double* total_s_;
  StageClock clock_;
};
}  // namespace

SpeechDirector::SpeechDirector(const std::string& speech_config_path, double duration_s, ModelTower& tower)
    : config_(LoadSpeechConfig(speech_config_path)), tower_(tower) {
  speaker_ = std::make_unique<Speaker>(config_, &synth_, duration_s);
  try {
    ConnectSpeakers(speech_config_path);
  } catch (...) {
    Disconnect();  // no behaviour keeps a port that is not made
    throw;
  }
}

void SpeechDirector::ConnectSpeakers(const std::string& speech_config_path) {
  BehaviorSystem& behaviors = tower_.behaviors();
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    Behavior& behavior = behaviors.behavior(b);
    for (const std::string& utterance : behavior.utterances()) {
      if (config_.Find(utterance) == nullptr) {
        throw InputError(
            speech_config_path, 0,
            fmt::format("behaviour {} says '{}', which has no utterances here", behavior.name(), utterance));
      }
    }
    if (!behavior.ConnectSpeech(this)) continue;  // it does not speak
    speakers_.push_back(&behavior);
    // one envelope follower per run: a second Speak would advance it twice a tick
    if (speakers_.size() > 1) {
      throw InputError(
          speech_config_path, 0,
          fmt::format("behaviours {} and {} both speak; list one Speak", speakers_[0]->name(), behavior.name()));
    }
  }
}

void SpeechDirector::Disconnect() {
  for (Behavior* behavior : speakers_) behavior->ConnectSpeech(nullptr);
  speakers_.clear();
}

SpeechDirector::~SpeechDirector() { Disconnect(); }

double SpeechDirector::TakeVoiceSeconds() {
  const double s = voice_s_;
  voice_s_ = 0.0;
  return s;
}

std::optional<std::size_t> SpeechDirector::BehaviorIndex(std::string_view name) const {
  return tower_.behaviors().Find(name);
}

std::optional<std::size_t> SpeechDirector::EmotionIndex(std::string_view name) const {
  const EmotionEngine& e = tower_.emotions();
  for (std::size_t i = 0; i < e.emotion_count(); ++i) {
    if (e.emotion_name(i) == name) return i;
  }
  return std::nullopt;
}

double SpeechDirector::Influence(std::size_t behavior) const { return tower_.behaviors().influence()[behavior]; }
double SpeechDirector::Emotion(std::size_t emotion) const { return tower_.emotions().emotion(emotion); }
double SpeechDirector::EmotionThreshold(std::size_t emotion) const {
  return tower_.emotions().params().emotions[emotion].threshold;
}

bool SpeechDirector::Say(std::string_view utterance, double t_s) {
  VoiceTimer timer(&voice_s_);
  // the Speaker drops what comes while it still speaks or while the utterance cools down
  return speaker_->Trigger(std::string(utterance), t_s) != nullptr;
}

bool SpeechDirector::Speaking(double t_s) const { return speaker_->IsSpeaking(t_s); }

MouthPoseRad SpeechDirector::LastMouthCommand() const {
  // the behaviours tick before the accumulator, so this is still the last tick's command
  const ServoCommands& last = tower_.behaviors().commands();
  MouthPoseRad pose{};
  for (std::size_t i = 0; i < kMouthServos.size(); ++i) pose[i] = last.target_rad[Index(kMouthServos[i])];
  return pose;
}

MouthPoseRad SpeechDirector::Mouth(double t_s, const MouthPoseRad& rest_rad, double* opening) {
  VoiceTimer timer(&voice_s_);
  const MouthAngles offsets = speaker_->MouthOffsets(t_s);
  if (opening != nullptr) *opening = speaker_->opening();
  return ApplyMouthOffsets(rest_rad, offsets);
}

}  // namespace mexi
