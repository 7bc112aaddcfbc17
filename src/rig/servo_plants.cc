#include "rig/servo_plants.h"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace mexi {

FirmwarePlant::FirmwarePlant(SimServoBus& bus, const ServoCalibration& calibration, MujocoWorld& world)
    : bus_(bus), calibration_(calibration), world_(world) {
  bus_.Read(0.0, &states_);
}

BusStatus FirmwarePlant::Advance(int /*step*/, double t_step_s, const ServoCommands& /*commands*/) {
  bus_.Advance(t_step_s);
  ApplyPwmFrame();
  return BusStatus::kOk;
}

void FirmwarePlant::ApplyPwmFrame() {
  // each new 20 ms PWM frame sets the servos' set points; pulse 0 = no pulse, the servo holds
  if (bus_.frame_index() == last_frame_) return;
  last_frame_ = bus_.frame_index();
  ++limit_check_.frames_checked;
  for (std::size_t s = 0; s < kServoCount; ++s) {
    const double pulse = bus_.pulse_us(s);
    if (pulse <= 0) continue;
    const ServoChannelCalibration& c = calibration_.servo(s);
    if ((pulse < c.min_us || pulse > c.max_us) && limit_check_.violations++ == 0) {
      spdlog::error("PWM frame {}: {} pulse {:.2f} us outside [{}, {}] us", last_frame_, c.name, pulse, c.min_us,
                    c.max_us);
    }
    world_.SetServoTarget(s, calibration_.AngleFromPulseUs(s, pulse));
  }
  world_.SetLedLevels(bus_.led_levels());
}

ReadBackPlant::ReadBackPlant(ServoBus& bus, const ServoCalibration& calibration, MujocoWorld& world,
                             int steps_per_frame, std::function<void(double)> wait_until)
    : bus_(bus),
      calibration_(calibration),
      world_(world),
      steps_per_frame_(std::max(1, steps_per_frame)),
      wait_until_(std::move(wait_until)) {
  bus_.Read(0.0, &states_);
}

BusStatus ReadBackPlant::Advance(int step, double t_step_s, const ServoCommands& commands) {
  if (step % steps_per_frame_ != 0) return BusStatus::kOk;
  if (wait_until_) wait_until_(t_step_s);
  const BusStatus read = bus_.Read(t_step_s, &states_);
  for (std::size_t s = 0; s < kServoCount; ++s) world_.SetServoTarget(s, states_.position_rad[s]);
  world_.SetLedLevels(commands.led_level);
  return read;
}

}  // namespace mexi
