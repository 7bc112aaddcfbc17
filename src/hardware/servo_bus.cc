#include "hardware/servo_bus.h"

#include <fmt/format.h>

#include "common/input_error.h"
#include "hardware/mock_servo_bus.h"
#include "hardware/serial_servo_bus.h"
#include "hardware/sim_servo_bus.h"

namespace mexi {

const char* ToString(BusStatus status) {
  switch (status) {
    case BusStatus::kOk: return "ok";
    case BusStatus::kNotConfigured: return "not configured";
    case BusStatus::kNotActive: return "not active";
    case BusStatus::kIoError: return "i/o error";
    case BusStatus::kTimeout: return "timeout";
    case BusStatus::kDisconnected: return "disconnected";
    case BusStatus::kBusy: return "line busy";
    case BusStatus::kBadReply: return "bad reply";
  }
  return "unknown";
}

BusStatus ServoBus::Configure() {
  if (state_ != BusState::kUnconfigured) return BusStatus::kOk;
  const BusStatus s = OnConfigure();
  if (s == BusStatus::kOk) state_ = BusState::kInactive;
  return s;
}

BusStatus ServoBus::Activate(double t_s) {
  if (state_ == BusState::kUnconfigured) return BusStatus::kNotConfigured;
  if (state_ == BusState::kActive) return BusStatus::kOk;
  const BusStatus s = OnActivate(t_s);
  if (s == BusStatus::kOk) state_ = BusState::kActive;
  return s;
}

BusStatus ServoBus::Deactivate(double t_s) {
  if (state_ != BusState::kActive) return BusStatus::kOk;
  state_ = BusState::kInactive;
  return OnDeactivate(t_s);
}

BusStatus ServoBus::Write(double t_s, const ServoCommands& commands) {
  if (state_ == BusState::kUnconfigured) return BusStatus::kNotConfigured;
  if (state_ != BusState::kActive) return BusStatus::kNotActive;
  return OnWrite(t_s, commands);
}

BusStatus ServoBus::Read(double t_s, ServoStates* states) {
  if (state_ == BusState::kUnconfigured) return BusStatus::kNotConfigured;
  return OnRead(t_s, states);
}

std::string_view ToString(ServoBackend backend) {
  switch (backend) {
    case ServoBackend::kSim: return "sim";
    case ServoBackend::kSerial: return "serial";
    case ServoBackend::kMock: return "mock";
  }
  return "?";
}

std::optional<ServoBackend> ParseServoBackend(std::string_view name) {
  for (ServoBackend b : {ServoBackend::kSim, ServoBackend::kSerial, ServoBackend::kMock}) {
    if (ToString(b) == name) return b;
  }
  return std::nullopt;
}

std::unique_ptr<ServoBus> MakeServoBus(const ServoCalibration& calibration, const ServoBusOptions& options) {
  switch (options.backend) {
    case ServoBackend::kSim: return std::make_unique<SimServoBus>(calibration, options);
    case ServoBackend::kSerial: return std::make_unique<SerialServoBus>(calibration, options);
    case ServoBackend::kMock: return std::make_unique<MockServoBus>(calibration);
  }
  return nullptr;
}

}  // namespace mexi
