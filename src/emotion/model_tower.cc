#include "emotion/model_tower.h"

namespace mexi {

ModelTower::ModelTower(const BehaviorSystemConfig& behaviors, EmotionParams emotions, const BehaviorFactory& factory)
    : behaviors_(behaviors, factory), emotions_(std::move(emotions), behaviors_) {
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    for (const char* field : {"vote", "gain", "weight", "influence"}) {
      signal_names_.push_back("behavior." + behaviors_.name(b) + "." + field);
    }
  }
  for (const auto& name : emotions_.signal_names()) signal_names_.push_back(name);
}

void ModelTower::ReadSignals(std::span<double> values) const {
  std::size_t k = 0;
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    values[k++] = behaviors_.max_vote()[b];
    values[k++] = behaviors_.gain(b);
    values[k++] = behaviors_.max_weight()[b];
    values[k++] = behaviors_.influence()[b];
  }
  emotions_.ReadSignals(values.subspan(k));
}

std::unique_ptr<ModelTower> ModelTower::FromFiles(const std::string& behavior_yaml, const std::string& emotion_yaml) {
  return std::make_unique<ModelTower>(LoadBehaviorSystemConfig(behavior_yaml), LoadEmotionParams(emotion_yaml));
}

const ServoCommands& ModelTower::Tick(double t_s, double dt_s, const PerceptFrame& percepts,
                                      const ServoStates& states) {
  input_.t_s = t_s;
  input_.dt_s = dt_s;
  input_.percepts = &percepts;
  input_.position_rad = states.position_rad;
  behaviors_.Tick(input_);
  emotions_.Update(t_s, dt_s, percepts, BehaviorFeedback{behaviors_.influence(), behaviors_.max_vote()},
                   behaviors_.mutable_gains());
  // a NaN or infinite gain is refused here, so that the trace and the next tick see the held one
  behaviors_.AcceptGains(t_s);
  return behaviors_.commands();
}

}  // namespace mexi
