#include "app/speech_director.h"

#include "common/input_error.h"

namespace mexi {

namespace {
std::size_t Require(std::optional<std::size_t> index, const char* what) {
  if (!index) throw InputError("config/behavior.yaml", 0, std::string("speech needs a behaviour named ") + what);
  return *index;
}
std::size_t EmotionIndex(const EmotionEngine& e, const char* name) {
  for (std::size_t i = 0; i < e.emotion_count(); ++i) {
    if (e.emotion_name(i) == name) return i;
  }
  throw InputError("config/emotion.yaml", 0, std::string("speech needs an emotion named ") + name);
}
// a tux or noise percept this strong is worth a remark
constexpr double kRemarkableStrength = 0.5;
}  // namespace

SpeechDirector::SpeechDirector(const std::string& speech_config_path, double duration_s, const ModelTower& tower)
    : config_(LoadSpeechConfig(speech_config_path)) {
  speaker_ = std::make_unique<Speaker>(config_, &synth_, duration_s);
  const BehaviorSystem& b = tower.behaviors();
  follow_face_ = Require(b.Find("FollowFace"), "FollowFace");
  follow_toy_ = Require(b.Find("FollowToy"), "FollowToy");
  const EmotionEngine& e = tower.emotions();
  joy_ = EmotionIndex(e, "joy");
  sadness_ = EmotionIndex(e, "sadness");
  anger_ = EmotionIndex(e, "anger");
  disgust_ = EmotionIndex(e, "disgust");
  sadness_threshold_ = e.params().emotions[sadness_].threshold;
  anger_threshold_ = e.params().emotions[anger_].threshold;
}

void SpeechDirector::Tick(double t_s, const PerceptFrame& percepts, const ModelTower& tower, ServoCommands* commands) {
  const BehaviorSystem& b = tower.behaviors();
  const EmotionEngine& e = tower.emotions();
  const Percept* tux = percepts.Strongest(PerceptType::kTux);
  const Percept* noise = percepts.Strongest(PerceptType::kNoise);
  // the situations of config/speech.yaml; Speaker drops what comes while it still speaks
  if (greet_.Rises(b.influence()[follow_face_] >= 1.0)) speaker_->Trigger("greet_face", t_s);
  if (toy_.Rises(b.influence()[follow_toy_] >= 1.0)) speaker_->Trigger("toy", t_s);
  if (alone_.Rises(e.emotion(sadness_) >= sadness_threshold_)) speaker_->Trigger("alone", t_s);
  if (too_close_.Rises(e.emotion(anger_) >= anger_threshold_)) speaker_->Trigger("face_too_close", t_s);
  if (tux_.Rises(tux != nullptr && tux->strength >= kRemarkableStrength)) speaker_->Trigger("tux", t_s);
  if (noise_.Rises(noise != nullptr && noise->strength >= kRemarkableStrength)) speaker_->Trigger("loud_noise", t_s);

  // the lips open with the audio of this tick, on top of the expression's pose
  const MouthAngles offsets = speaker_->MouthOffsets(t_s);
  auto& r = commands->target_rad;
  const MouthAngles base = {r[Index(Servo::kMouthUpperLeft)], r[Index(Servo::kMouthUpperRight)],
                            r[Index(Servo::kMouthLowerLeft)], r[Index(Servo::kMouthLowerRight)]};
  const MouthAngles mouth = ApplyMouthOffsets(base, offsets);
  r[Index(Servo::kMouthUpperLeft)] = mouth[0];
  r[Index(Servo::kMouthUpperRight)] = mouth[1];
  r[Index(Servo::kMouthLowerLeft)] = mouth[2];
  r[Index(Servo::kMouthLowerRight)] = mouth[3];
  if (speaker_->IsSpeaking(t_s)) {
    // speech moves the lips at once: the servos' own speed is the limit
    for (Servo s : {Servo::kMouthUpperLeft, Servo::kMouthUpperRight, Servo::kMouthLowerLeft, Servo::kMouthLowerRight}) {
      commands->velocity_rad_s[Index(s)] = 0.0;
    }
  }
}

}  // namespace mexi
