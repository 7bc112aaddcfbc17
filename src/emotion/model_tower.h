#pragma once
// The model tower (paper §3, SPEC §1): the Behavior System and the Emotion Engine closed
// into one tick. Tick k: behaviours with the gains g_k -> accumulator -> commands R_k and
// influences I_k -> Emotion Engine (sees I_k of the same tick) -> gains g_{k+1}.

#include <memory>
#include <string>

#include "behavior/behavior_system.h"
#include "emotion/emotion_engine.h"

namespace mexi {

class ModelTower {
 public:
  /// @throws InputError for bad configs.
  ModelTower(const BehaviorSystemConfig& behaviors, EmotionParams emotions,
             const BehaviorFactory& factory = MakeDefaultBehaviorFactory());

  /// From config/behavior.yaml and config/emotion.yaml. @throws InputError.
  static std::unique_ptr<ModelTower> FromFiles(const std::string& behavior_yaml, const std::string& emotion_yaml);

  /// One tick at simulated time t_s (dt_s since the last). No allocation.
  const ServoCommands& Tick(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states);

  BehaviorSystem& behaviors() { return behaviors_; }
  const BehaviorSystem& behaviors() const { return behaviors_; }
  EmotionEngine& emotions() { return emotions_; }
  const EmotionEngine& emotions() const { return emotions_; }
  const ServoCommands& commands() const { return behaviors_.commands(); }

  /// Trace columns (SPEC §8): "behavior.<Name>.vote|gain|weight|influence" per behaviour in
  /// listing order, then the Emotion Engine's "emotion.<name>" and "drive.<name>".
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  /// Fills `values` (size of signal_names()) after a Tick. No allocation.
  void ReadSignals(std::span<double> values) const;

 private:
  BehaviorSystem behaviors_;
  EmotionEngine emotions_;
  BehaviorInput input_;
  std::vector<std::string> signal_names_;
};

}  // namespace mexi
