#pragma once
// No physics, no wire: every command is mirrored into the states at once (targets
// clamped to the calibrated range, as the firmware would). For fast tests.

#include "hardware/servo_bus.h"

namespace mexi {

class MockServoBus final : public ServoBus {
 public:
  explicit MockServoBus(const ServoCalibration& calibration);
  std::string_view backend() const override { return "mock"; }
  /// Writes accepted so far.
  int write_count() const { return write_count_; }

 protected:
  BusStatus OnConfigure() override { return BusStatus::kOk; }
  BusStatus OnWrite(double t_s, const ServoCommands& commands) override;
  BusStatus OnRead(double t_s, ServoStates* states) override;

 private:
  ServoCalibration calibration_;
  ServoStates states_{};
  int write_count_{0};
};

}  // namespace mexi
