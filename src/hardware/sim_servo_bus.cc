#include "hardware/sim_servo_bus.h"

#include <cmath>

#include <spdlog/spdlog.h>

namespace mexi {

SimServoBus::SimServoBus(const ServoCalibration& calibration, const ServoBusOptions& options)
    : calibration_(calibration),
      session_(calibration_, options.send_leds, options.use_multiple_targets),
      board_(calibration_.ToFirmwareConfig(options.firmware),
             static_cast<std::uint32_t>(options.baud > 0 ? options.baud : 115200)) {
  rx_.reserve(256);
  for (std::size_t s = 0; s < kServoCount; ++s) reported_.pulse_us[s] = calibration_.servo(s).home_us;
}

std::uint64_t SimServoBus::ToUs(double t_s) {
  if (!(t_s > 0.0)) return 0;
  return static_cast<std::uint64_t>(std::llround(t_s * 1e6));
}

BusStatus SimServoBus::OnConfigure() {
  if (!board_.firmware().ok()) {
    spdlog::error("sim servo bus: firmware config rejected: {}", fw::ToString(board_.firmware().config_status()));
    return BusStatus::kIoError;
  }
  board_.Reset(0);
  session_.Invalidate();
  return BusStatus::kOk;
}

BusStatus SimServoBus::OnActivate(double t_s) {
  Advance(t_s);
  return BusStatus::kOk;
}

void SimServoBus::Advance(double t_s) { board_.AdvanceTo(ToUs(t_s)); }

double SimServoBus::pulse_us(std::size_t servo) const {
  return pwm_frame().pulse_qus[calibration_.servo(servo).channel] / 4.0;
}

LedLevels SimServoBus::led_levels() const {
  LedLevels out{};
  for (std::size_t i = 0; i < kLedBlockCount; ++i) out[i] = board_.firmware().led_level(i);
  return out;
}

BusStatus SimServoBus::OnWrite(double t_s, const ServoCommands& commands) {
  const std::uint64_t now_us = ToUs(t_s);
  board_.AdvanceTo(now_us);
  encoder_.Clear();
  session_.EncodeCommands(commands, &encoder_);
  const auto bytes = encoder_.bytes();
  if (board_.HostWrite(now_us, bytes.data(), bytes.size()) != bytes.size()) {
    return BusStatus::kIoError;  // more than the wire buffer holds: the host writes too fast
  }
  return BusStatus::kOk;
}

BusStatus SimServoBus::OnRead(double t_s, ServoStates* states) {
  const std::uint64_t now_us = ToUs(t_s);
  board_.AdvanceTo(now_us);
  std::uint8_t buf[64];
  for (std::size_t n; (n = board_.HostRead(now_us, buf, sizeof(buf))) > 0;) {
    rx_.insert(rx_.end(), buf, buf + n);
  }
  if (queries_pending_ && rx_.size() >= MaestroSession::expected_reply_bytes()) {
    session_.DecodeReplies(rx_, &reported_);
    rx_.clear();
    queries_pending_ = false;
  }
  // the next answers travel while the loop works
  if (!queries_pending_) {
    encoder_.Clear();
    session_.EncodeQueries(&encoder_);
    const auto bytes = encoder_.bytes();
    if (board_.HostWrite(now_us, bytes.data(), bytes.size()) == bytes.size()) {
      queries_pending_ = true;
    }
  }
  *states = reported_;
  // what the servos get this frame, straight from the PWM output
  for (std::size_t s = 0; s < kServoCount; ++s) states->pulse_us[s] = pulse_us(s);
  states->led_level = led_levels();
  return BusStatus::kOk;
}

}  // namespace mexi
