#pragma once
// The closed loop of one run, tick by tick in simulated time (SPEC §1):
//   read      the world moves to t; the servos' positions and pulses; the eye images; the
//             simulator's truth and what the microphones hear
//   perceive  both eyes and the microphones -> percepts
//   decide    the command source: percepts and the servos as the bus reports them -> commands
//   write     the commands go on the wire at t; physics follows the servo plant step by step
// through three seams (loop/seams.h) whose implementations it never knows. No part reads the
// clock for its logic; the loop passes t to each, and times the stages. After a tick, record()
// holds what the tick saw and decided, as of its start.

#include "loop/scene_world.h"
#include "loop/seams.h"
#include "loop/tick_record.h"
#include "perception/sound.h"

namespace mexi {

class Perception;

/// The parts a loop runs; the world is required, every other part may be left out (null): no
/// eyes (no images), no perception (no percepts), no command source (the commands stay), no
/// plant (the simulated servos keep their set points). `mexi bench`'s passes are such choices.
struct LoopParts {
  SceneWorld* world = nullptr;
  EyeSource* eyes = nullptr;
  Perception* perception = nullptr;
  CommandSource* commands = nullptr;
  ServoPlant* plant = nullptr;
};

enum class TickOutcome { kRan, kEyesEnded };

class Loop {
 public:
  /// `tick_s` must be a whole number of the world's physics steps. The parts must outlive it.
  Loop(const LoopParts& parts, double tick_s);

  /// Tick k: read, perceive, decide and write for [k * tick_s, (k + 1) * tick_s).
  /// kEyesEnded: the eye source ran out during this tick (the tick still ran).
  TickOutcome Tick(int k);

  double tick_s() const { return tick_s_; }
  int steps_per_tick() const { return steps_per_tick_; }
  const TickRecord& record() const { return record_; }
  const LoopTimes& times() const { return totals_; }  // summed over the ticks so far

 private:
  bool Read(TickRecord& r);
  void Perceive(TickRecord& r);
  double Decide(TickRecord& r);
  void Write(TickRecord& r);

  LoopParts parts_;
  double tick_s_;
  int steps_per_tick_;
  ServoStates no_plant_states_;  // what the command source sees without a plant
  SoundInput sound_;
  TickRecord record_;
  LoopTimes totals_;
};

}  // namespace mexi
