#pragma once
// The CommandSource seam's implementations: the model tower (speech included), or the scenario's
// servo script. Both tick the model tower, so that the trace shows its state either way (a
// scripted run records what the tower would have done, but its commands are the script's).

#include <cstddef>
#include <vector>

#include "loop/seams.h"
#include "emotion/model_tower.h"
#include "scenario/scenario.h"

namespace mexi {

class SpeechDirector;

/// The model tower decides; with speech on, its Speak behaviour says things and moves the mouth.
class TowerCommands final : public CommandSource {
 public:
  /// `speech`: null when the run does not speak. Both must outlive this object.
  TowerCommands(ModelTower& tower, SpeechDirector* speech) : tower_(tower), speech_(speech) {}
  double Decide(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states,
                ServoCommands* commands) override;
  void Describe(TickRecord* record) const override;

 private:
  ModelTower& tower_;
  SpeechDirector* speech_;
};

/// The scenario's servo script: each keyframe's targets, velocity and LEDs from its time on.
class ScriptCommands final : public CommandSource {
 public:
  /// `script` sorted by time; `tower` runs beside it for the record. Both must outlive this.
  ScriptCommands(const std::vector<ServoKeyframe>& script, ModelTower& tower) : script_(script), tower_(tower) {}
  double Decide(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states,
                ServoCommands* commands) override;
  void Describe(TickRecord* record) const override;

 private:
  const std::vector<ServoKeyframe>& script_;
  ModelTower& tower_;
  std::size_t next_ = 0;
};

}  // namespace mexi
