#include "hardware/serial_servo_bus.h"

#include <spdlog/spdlog.h>

namespace mexi {

SerialServoBus::SerialServoBus(const ServoCalibration& calibration, const ServoBusOptions& options)
    : calibration_(calibration),
      options_(options),
      session_(calibration_, options.send_leds, options.use_multiple_targets) {
  rx_.reserve(256);
  for (std::size_t s = 0; s < kServoCount; ++s) reported_.pulse_us[s] = calibration_.servo(s).home_us;
}

BusStatus SerialServoBus::OnConfigure() {
  const std::string error = port_.Open(options_.port, options_.baud);
  if (!error.empty()) {
    spdlog::error("serial servo bus: {}", error);
    return BusStatus::kIoError;
  }
  spdlog::info("serial servo bus: {} at {} baud", options_.port, options_.baud);
  session_.Invalidate();
  return BusStatus::kOk;
}

void SerialServoBus::Lost(const char* what) {
  spdlog::warn("serial servo bus: {} lost ({}); retrying every {} s", options_.port, what,
               options_.reconnect_period_s);
  port_.Close();
  rx_.clear();
  queries_pending_ = false;
}

bool SerialServoBus::EnsureConnected(double t_s) {
  if (port_.is_open()) return true;
  if (t_s - last_attempt_t_s_ < options_.reconnect_period_s) return false;
  last_attempt_t_s_ = t_s;
  if (!port_.Open(options_.port, options_.baud).empty()) return false;
  ++reconnect_count_;
  spdlog::info("serial servo bus: {} is back", options_.port);
  session_.Invalidate();
  return true;
}

BusStatus SerialServoBus::OnWrite(double t_s, const ServoCommands& commands) {
  reported_.led_level = commands.led_level;  // no read-back for LEDs
  if (!EnsureConnected(t_s)) return BusStatus::kDisconnected;
  encoder_.Clear();
  session_.EncodeCommands(commands, &encoder_);
  switch (port_.Write(encoder_.bytes(), options_.io_timeout_s)) {
    case SerialPort::Result::kOk: return BusStatus::kOk;
    case SerialPort::Result::kTimeout: session_.Invalidate(); return BusStatus::kTimeout;
    case SerialPort::Result::kGone: Lost("write"); return BusStatus::kDisconnected;
    case SerialPort::Result::kError: session_.Invalidate(); return BusStatus::kIoError;
  }
  return BusStatus::kIoError;
}

BusStatus SerialServoBus::OnRead(double t_s, ServoStates* states) {
  *states = reported_;
  if (!EnsureConnected(t_s)) return BusStatus::kDisconnected;
  if (port_.ReadAvailable(&rx_, 0.0) == SerialPort::Result::kGone) {
    Lost("read");
    return BusStatus::kDisconnected;
  }
  BusStatus status = BusStatus::kOk;
  if (queries_pending_) {
    if (rx_.size() >= MaestroSession::expected_reply_bytes()) {
      session_.DecodeReplies(rx_, &reported_);
      rx_.clear();
      queries_pending_ = false;
    } else if (t_s - queries_sent_t_s_ > options_.io_timeout_s) {
      // lost or partial replies: drop them and ask again
      status = BusStatus::kTimeout;
      rx_.clear();
      queries_pending_ = false;
    }
  } else {
    rx_.clear();  // bytes nobody asked for
  }
  if (!queries_pending_) {
    encoder_.Clear();
    session_.EncodeQueries(&encoder_);
    const SerialPort::Result r = port_.Write(encoder_.bytes(), options_.io_timeout_s);
    if (r == SerialPort::Result::kGone) {
      Lost("write");
      return BusStatus::kDisconnected;
    }
    if (r == SerialPort::Result::kOk) {
      queries_pending_ = true;
      queries_sent_t_s_ = t_s;
    }
  }
  *states = reported_;
  return status;
}

}  // namespace mexi
