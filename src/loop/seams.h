#pragma once
// The loop's three seams (docs/architecture.md). The loop runs read -> perceive -> decide ->
// write through them and never knows which implementation it has, as ros2_control's
// controller manager does not know its hardware components:
//   EyeSource      the eye images: rendered from the model's eye cameras, or a real camera
//   CommandSource  the servo commands: the model tower (with speech), or a servo script
//   ServoPlant     where the commands go: the emulated firmware driving the simulated servos
//                  PWM frame by PWM frame, or a bus whose read-back the simulated servos follow
// Implementations: eye_sources.h, command_sources.h, servo_plants.h; fakes in tests/loop.

#include <cstddef>
#include <string_view>

#include <opencv2/core.hpp>

#include "common/percept.h"
#include "common/servo_types.h"
#include "hardware/servo_bus.h"

namespace mexi {

struct TickRecord;

class EyeSource {
 public:
  virtual ~EyeSource() = default;
  /// The eye images at the tick's start (after the world moved to it). Returns false once the
  /// source ran out (a video file's end); the images then hold its last frame, or black.
  virtual bool Capture(cv::Mat* left, cv::Mat* right) = 0;
};

class CommandSource {
 public:
  virtual ~CommandSource() = default;
  /// Decides the commands at t_s from this tick's percepts and the servos as the bus reported
  /// them; `commands` keeps what the source does not change. dt_s is 0 in the first tick.
  /// Returns the seconds of this call that speech took (timed apart from the model).
  virtual double Decide(double t_s, double dt_s, const PerceptFrame& percepts, const ServoStates& states,
                        ServoCommands* commands) = 0;
  /// Adds what the source knows about this tick to the record (model signals, speech).
  virtual void Describe(TickRecord* /*record*/) const {}
};

class ServoPlant {
 public:
  virtual ~ServoPlant() = default;
  /// The servos as the bus reports them (what the command source sees).
  virtual const ServoStates& states() const = 0;
  /// The pulse width in force for a servo now, us (0: no pulse).
  virtual double pulse_us(std::size_t servo) const = 0;
  /// The commands go on the wire at t_s.
  virtual BusStatus Write(double t_s, const ServoCommands& commands) = 0;
  /// Before physics step `step` (0-based) of the tick, at t_step_s: moves the bus on and sets
  /// the simulated servos' set points. Returns a read-back's status, kOk when nothing was read.
  virtual BusStatus Advance(int step, double t_step_s, const ServoCommands& commands) = 0;
  /// After the tick's last physics step: the states for the next tick, as of t_end_s.
  virtual void Finish(double t_end_s) = 0;
};

}  // namespace mexi
