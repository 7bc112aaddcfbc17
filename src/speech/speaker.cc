#include "speech/speaker.h"

#include <stdexcept>

namespace mexi {

Speaker::Speaker(const SpeechConfig& config, SpeechSynth* synth, double duration_s)
    : config_(config),
      synth_(synth),
      track_(synth != nullptr ? synth->sample_rate_hz() : 1, duration_s),
      envelope_(config.envelope) {
  if (synth == nullptr) throw std::invalid_argument("Speaker needs a SpeechSynth");
}

const Utterance& Speaker::Synthesized(const std::string& text, const std::string& emotion) {
  // synthesis is deterministic, so each (voice, text) is synthesised once per run
  const auto key = std::make_pair(emotion, text);
  auto it = cache_.find(key);
  if (it == cache_.end()) it = cache_.emplace(key, synth_->Synthesize(text, config_.VoiceFor(emotion).voice)).first;
  return it->second;
}

const Speaker::Said* Speaker::Trigger(const std::string& trigger, double t_s) {
  const SpeechConfig::Utterances* u = config_.Find(trigger);
  if (u == nullptr || !config_.enabled) return nullptr;
  const auto last = last_said_s_.find(trigger);
  if (last != last_said_s_.end() && t_s - last->second < u->cooldown_s) return nullptr;
  if (t_s < track_.busy_until_s()) return nullptr;

  std::size_t& next = next_text_[trigger];
  const std::string& text = u->texts[next % u->texts.size()];
  ++next;
  const Utterance& audio = Synthesized(text, u->emotion);
  track_.Add(t_s, audio);
  last_said_s_[trigger] = t_s;
  speaking_emotion_ = u->emotion;
  said_.push_back({t_s, trigger, u->emotion, text, audio.duration_s()});
  return &said_.back();
}

MouthAngles Speaker::MouthOffsets(double t_s) {
  const double opening = envelope_.Update(track_.Window(t_s, config_.envelope.period_s));
  return MouthPose(opening, config_.VoiceFor(speaking_emotion_).mouth);
}

}  // namespace mexi
