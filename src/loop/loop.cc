#include "loop/loop.h"

#include <cmath>
#include <stdexcept>

#include "loop/stage_clock.h"
#include "perception/perception.h"

namespace mexi {

Loop::Loop(const LoopParts& parts, double tick_s) : parts_(parts), tick_s_(tick_s) {
  if (parts_.world == nullptr) throw std::invalid_argument("Loop: no world");
  steps_per_tick_ = static_cast<int>(std::lround(tick_s_ / parts_.world->world().timestep_s()));
  record_.percepts.percepts.reserve(16);
}

TickOutcome Loop::Tick(int k) {
  TickRecord& r = record_;
  r.k = k;
  r.t_s = k * tick_s_;
  r.times = {};
  StageClock clock;
  const bool eyes_ok = Read(r);
  r.times.render_s = clock.Lap();
  Perceive(r);
  r.times.perception_s = clock.Lap();
  r.times.speech_s = Decide(r);
  r.times.model_s = clock.Lap() - r.times.speech_s;
  Write(r);
  if (parts_.commands != nullptr) parts_.commands->Describe(&r);
  totals_ += r.times;
  return eyes_ok ? TickOutcome::kRan : TickOutcome::kEyesEnded;
}

bool Loop::Read(TickRecord& r) {
  parts_.world->MoveTo(r.t_s);
  const MujocoWorld& world = parts_.world->world();
  for (std::size_t s = 0; s < kServoCount; ++s) {
    r.position_rad[s] = world.ServoPosition(s);
    r.pulse_us[s] = parts_.plant ? parts_.plant->pulse_us(s) : 0.0;
  }
  const bool eyes_ok = parts_.eyes == nullptr || parts_.eyes->Capture(&r.left_eye, &r.right_eye);
  parts_.world->Sense(r.t_s, &r.truth, &sound_);
  return eyes_ok;
}

void Loop::Perceive(TickRecord& r) {
  r.percepts.t_s = r.t_s;
  if (parts_.perception == nullptr) {
    r.percepts.percepts.clear();
    return;
  }
  // the eyes look where their servos point at the tick's start
  const auto& p = r.position_rad;
  const SensorPoses poses{{p[Index(Servo::kEyeLeftPan)], p[Index(Servo::kEyeLeftTilt)]},
                          {p[Index(Servo::kEyeRightPan)], p[Index(Servo::kEyeRightTilt)]},
                          {p[Index(Servo::kNeckPan)], p[Index(Servo::kNeckTilt)]}};
  parts_.perception->Process(r.left_eye, r.right_eye, sound_, poses, &r.percepts);
  r.percepts.t_s = r.t_s;
  r.left_seen = &parts_.perception->left();
  r.right_seen = &parts_.perception->right();
}

double Loop::Decide(TickRecord& r) {
  if (parts_.commands == nullptr) return 0.0;
  const ServoStates& states = parts_.plant ? parts_.plant->states() : no_plant_states_;
  return parts_.commands->Decide(r.t_s, r.k == 0 ? 0.0 : tick_s_, r.percepts, states, &r.commands);
}

void Loop::Write(TickRecord& r) {
  StageClock clock;
  MujocoWorld& world = parts_.world->world();
  r.bus_status = parts_.plant ? parts_.plant->Write(r.t_s, r.commands) : BusStatus::kOk;
  r.times.firmware_s += clock.Lap();
  for (int i = 0; i < steps_per_tick_; ++i) {
    if (parts_.plant != nullptr) {
      const BusStatus read = parts_.plant->Advance(i, r.t_s + i * world.timestep_s(), r.commands);
      if (read != BusStatus::kOk) r.bus_status = read;
    }
    r.times.firmware_s += clock.Lap();
    world.Step(1);
    r.times.physics_s += clock.Lap();
  }
  if (parts_.plant != nullptr) {
    parts_.plant->Finish(r.t_s + tick_s_);
    r.times.firmware_s += clock.Lap();
  }
}

}  // namespace mexi
