#include "app/command_sources.h"

#include <chrono>

#include "app/speech_director.h"
#include "app/tick_record.h"

namespace mexi {

namespace {
void DescribeTower(const ModelTower& tower, TickRecord* record) {
  record->model_signals.resize(tower.signal_names().size());
  tower.ReadSignals(record->model_signals);
}
}  // namespace

double TowerCommands::Decide(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states,
                             ServoCommands* commands) {
  *commands = tower_.Tick(t_s, dt_s, percepts, states);
  if (speech_ == nullptr) return 0.0;
  // timed apart: synthesising an utterance is not the model tower's cost
  const auto s0 = std::chrono::steady_clock::now();
  speech_->Tick(t_s, percepts, tower_, commands);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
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
