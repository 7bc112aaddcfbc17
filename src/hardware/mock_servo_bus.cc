#include "hardware/mock_servo_bus.h"

namespace mexi {

MockServoBus::MockServoBus(const ServoCalibration& calibration) : calibration_(calibration) {
  for (std::size_t s = 0; s < kServoCount; ++s) states_.pulse_us[s] = calibration_.servo(s).home_us;
}

BusStatus MockServoBus::OnWrite(double /*t_s*/, const ServoCommands& commands) {
  for (std::size_t s = 0; s < kServoCount; ++s) {
    const std::uint16_t qus = calibration_.TargetQusFromAngle(s, commands.target_rad[s]);
    states_.pulse_us[s] = qus / 4.0;
    states_.position_rad[s] = calibration_.AngleFromQus(s, qus);
  }
  states_.led_level = commands.led_level;
  ++write_count_;
  return BusStatus::kOk;
}

BusStatus MockServoBus::OnRead(double /*t_s*/, ServoStates* states) {
  *states = states_;
  return BusStatus::kOk;
}

}  // namespace mexi
