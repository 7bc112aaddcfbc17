#include "rig/command_sources.h"

#include "rig/speech_director.h"
#include "loop/tick_record.h"

namespace mexi {

namespace {
void DescribeTower(const ModelTower& tower, TickRecord* record) {
  record->model_signals.resize(tower.signal_names().size());
  tower.ReadSignals(record->model_signals);
}
}  // namespace

double TowerCommands::Decide(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states,
                             ServoCommands* commands) {
  // the Speak behaviour speaks and votes on the mouth inside the tower's tick
  *commands = tower_.Tick(t_s, dt_s, percepts, states);
  // timed apart: synthesising an utterance is not the model tower's cost
  return speech_ == nullptr ? 0.0 : speech_->TakeVoiceSeconds();
}

void TowerCommands::Describe(TickRecord* record) const {
  DescribeTower(tower_, record);
  if (speech_ != nullptr) record->speech = SpeechSample{speech_->opening(), speech_->speaker().IsSpeaking(record->t_s)};
}

double ScriptCommands::Decide(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states,
                              ServoCommands* commands) {
  tower_.Tick(t_s, dt_s, percepts, states);
  for (; next_ < script_.size() && script_[next_].t_s <= t_s + 1e-9; ++next_) {
    const ServoKeyframe& key = script_[next_];
    for (std::size_t s = 0; s < kServoCount; ++s) {
      if (!key.target_rad[s]) continue;
      commands->target_rad[s] = *key.target_rad[s];
      commands->velocity_rad_s[s] = key.velocity_rad_s;
    }
    if (key.led_level) commands->led_level = *key.led_level;
  }
  return 0.0;
}

void ScriptCommands::Describe(TickRecord* record) const { DescribeTower(tower_, record); }

}  // namespace mexi
