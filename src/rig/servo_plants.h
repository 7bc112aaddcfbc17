#pragma once
// The ServoPlant seam's implementations:
//   FirmwarePlant  the "sim" backend: the emulated firmware advanced physics step by physics
//                  step; each new 20 ms PWM frame sets the simulated servos' set points (the
//                  recipe of hardware/sim_servo_bus.h) and is checked against the calibration
//   ReadBackPlant  any other bus (serial, mock): once a PWM frame the simulated servos follow
//                  the positions the bus reports; on a real line that is the firmware's ramp
//                  as Get Position reads it back

#include <cstdint>
#include <functional>

#include "loop/seams.h"
#include "hardware/servo_calibration.h"
#include "hardware/sim_servo_bus.h"
#include "sim/mujoco_world.h"

namespace mexi {

/// Every PWM frame the firmware sends is checked against the calibrated pulse range of its
/// channel (0, no pulse, is allowed: the servo holds).
struct LimitCheck {
  long frames_checked = 0;
  long violations = 0;  // pulses outside [min_us, max_us], over all frames and channels
};

class FirmwarePlant final : public ServoPlant {
 public:
  /// `bus` active; all three must outlive this object.
  FirmwarePlant(SimServoBus& bus, const ServoCalibration& calibration, MujocoWorld& world);

  const ServoStates& states() const override { return states_; }
  double pulse_us(std::size_t servo) const override { return bus_.pulse_us(servo); }
  BusStatus Write(double t_s, const ServoCommands& commands) override { return bus_.Write(t_s, commands); }
  BusStatus Advance(int step, double t_step_s, const ServoCommands& commands) override;
  void Finish(double t_end_s) override { bus_.Read(t_end_s, &states_); }

  const LimitCheck& limit_check() const { return limit_check_; }

 private:
  void ApplyPwmFrame();

  SimServoBus& bus_;
  const ServoCalibration& calibration_;
  MujocoWorld& world_;
  ServoStates states_;
  std::uint32_t last_frame_ = ~0u;
  LimitCheck limit_check_;
};

class ReadBackPlant final : public ServoPlant {
 public:
  /// `bus` active; `steps_per_frame`: physics steps per 20 ms PWM frame; `wait_until`: real-time
  /// runs wait for the wall clock before each read (empty: never wait).
  ReadBackPlant(ServoBus& bus, const ServoCalibration& calibration, MujocoWorld& world, int steps_per_frame,
                std::function<void(double t_s)> wait_until);

  const ServoStates& states() const override { return states_; }
  double pulse_us(std::size_t servo) const override {
    return calibration_.PulseUsFromAngle(servo, states_.position_rad[servo]);
  }
  BusStatus Write(double t_s, const ServoCommands& commands) override { return bus_.Write(t_s, commands); }
  BusStatus Advance(int step, double t_step_s, const ServoCommands& commands) override;
  void Finish(double /*t_end_s*/) override {}

 private:
  ServoBus& bus_;
  const ServoCalibration& calibration_;
  MujocoWorld& world_;
  int steps_per_frame_;
  std::function<void(double)> wait_until_;
  ServoStates states_;
};

}  // namespace mexi
