#include "hardware/serial_servo_bus.h"

#include <algorithm>
#include <span>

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

double SerialServoBus::WireSeconds(std::size_t n) const {
  return static_cast<double>(n) * 10.0 / std::max(options_.baud, 1);
}

double SerialServoBus::backlog_s(double t_s) const { return std::max(0.0, line_free_t_s_ - t_s); }

void SerialServoBus::Sent(double t_s, std::size_t n) {
  line_free_t_s_ = std::max(line_free_t_s_, t_s) + WireSeconds(n);
}

BusStatus SerialServoBus::Note(double t_s, BusStatus status) {
  if (status != BusStatus::kOk) {
    last_bad_t_s_ = t_s;
    if (!in_outage_) {
      in_outage_ = true;
      outage_start_t_s_ = t_s;
      ++counters_.outages;
      counters_at_outage_ = counters_before_call_;
      // a lost device has its own line (Lost); every other outage begins here
      if (status == BusStatus::kBusy) {
        spdlog::warn(
            "serial servo bus: {}: line busy at t = {:.3f} s: more bytes than {} baud carries; "
            "sending only the newest targets",
            options_.port, t_s, options_.baud);
      } else if (status != BusStatus::kDisconnected) {
        spdlog::warn("serial servo bus: {}: {} at t = {:.3f} s", options_.port, ToString(status), t_s);
      }
    }
  } else if (in_outage_ && t_s - last_bad_t_s_ >= kRecoveredAfterS) {
    in_outage_ = false;
    const SerialLinkCounters c = counters();
    const SerialLinkCounters& a = counters_at_outage_;
    spdlog::info(
        "serial servo bus: {}: ok again; trouble from t = {:.3f} s to {:.3f} s: {} reconnects, "
        "{} writes and {} query batches skipped (line busy), {} reply timeouts, {} write timeouts, {} bad replies",
        options_.port, outage_start_t_s_, last_bad_t_s_, c.reconnects - a.reconnects,
        c.writes_skipped - a.writes_skipped, c.queries_skipped - a.queries_skipped, c.reply_timeouts - a.reply_timeouts,
        c.write_timeouts - a.write_timeouts, c.bad_replies - a.bad_replies);
  }
  return status;
}

void SerialServoBus::Lost(double t_s, const char* what) {
  spdlog::warn("serial servo bus: {} lost ({}) at t = {:.3f} s; retrying every {} s", options_.port, what, t_s,
               options_.reconnect_period_s);
  port_.Close();
  rx_.clear();
  queries_pending_ = false;
  line_free_t_s_ = t_s;
  last_attempt_t_s_ = t_s;
}

bool SerialServoBus::EnsureConnected(double t_s) {
  if (port_.is_open()) return true;
  if (t_s - last_attempt_t_s_ < options_.reconnect_period_s) return false;
  last_attempt_t_s_ = t_s;
  if (!port_.Open(options_.port, options_.baud).empty()) return false;
  ++counters_.reconnects;
  spdlog::info("serial servo bus: {} is back at t = {:.3f} s", options_.port, t_s);
  session_.Invalidate();
  line_free_t_s_ = t_s;
  return true;
}

BusStatus SerialServoBus::OnWrite(double t_s, const ServoCommands& commands) {
  counters_before_call_ = counters();
  reported_.led_level = commands.led_level;  // no read-back for LEDs
  if (!EnsureConnected(t_s)) return Note(t_s, BusStatus::kDisconnected);
  if (backlog_s(t_s) > options_.max_backlog_s) {
    // the next Write carries newer targets; queueing these would only delay those
    ++counters_.writes_skipped;
    return Note(t_s, BusStatus::kBusy);
  }
  encoder_.Clear();
  session_.EncodeCommands(commands, &encoder_);
  const SerialPort::Result r = port_.Write(encoder_.bytes(), options_.io_timeout_s);
  Sent(t_s, encoder_.size());  // a partial write still took its wire time
  switch (r) {
    case SerialPort::Result::kOk: return Note(t_s, BusStatus::kOk);
    case SerialPort::Result::kTimeout:
      ++counters_.write_timeouts;
      session_.Invalidate();
      return Note(t_s, BusStatus::kTimeout);
    case SerialPort::Result::kGone: Lost(t_s, "write"); return Note(t_s, BusStatus::kDisconnected);
    case SerialPort::Result::kError: session_.Invalidate(); return Note(t_s, BusStatus::kIoError);
  }
  return Note(t_s, BusStatus::kIoError);
}

BusStatus SerialServoBus::OnRead(double t_s, ServoStates* states) {
  counters_before_call_ = counters();
  *states = reported_;
  if (!EnsureConnected(t_s)) return Note(t_s, BusStatus::kDisconnected);
  const SerialPort::Result got = port_.ReadAvailable(&rx_, 0.0);
  if (got == SerialPort::Result::kGone) {
    Lost(t_s, "read");
    return Note(t_s, BusStatus::kDisconnected);
  }
  BusStatus status = got == SerialPort::Result::kError ? BusStatus::kIoError : BusStatus::kOk;
  if (queries_pending_) {
    if (rx_.size() >= MaestroSession::expected_reply_bytes()) {
      // a batch given up on may still come, before this one: the newest answers are last
      const auto newest = std::span<const std::uint8_t>(rx_).last(MaestroSession::expected_reply_bytes());
      if (session_.RepliesPlausible(newest)) {
        session_.DecodeReplies(newest, &reported_);
      } else {
        // lost, extra or late bytes: better the last good positions than shifted ones
        ++counters_.bad_replies;
        status = BusStatus::kBadReply;
      }
      rx_.clear();
      queries_pending_ = false;
    } else if (t_s > replies_due_t_s_) {
      // lost or partial replies: drop them and ask again
      ++counters_.reply_timeouts;
      status = BusStatus::kTimeout;
      rx_.clear();
      queries_pending_ = false;
    }
  } else {
    rx_.clear();  // bytes nobody asked for
  }
  if (!queries_pending_) status = AskPositions(t_s, status);
  *states = reported_;
  return Note(t_s, status);
}

// the next batch of position queries, when the line has room; `status` so far, or what went wrong
BusStatus SerialServoBus::AskPositions(double t_s, BusStatus status) {
  if (backlog_s(t_s) > options_.max_backlog_s) {
    // the positions are asked for on a later call, when the line has room
    ++counters_.queries_skipped;
    return status == BusStatus::kOk ? BusStatus::kBusy : status;
  }
  encoder_.Clear();
  session_.EncodeQueries(&encoder_);
  const SerialPort::Result r = port_.Write(encoder_.bytes(), options_.io_timeout_s);
  Sent(t_s, encoder_.size());
  switch (r) {
    case SerialPort::Result::kOk:
      ++counters_.queries_sent;
      queries_pending_ = true;
      // the answers need the wire both ways; io_timeout_s is what the link may add
      replies_due_t_s_ = line_free_t_s_ + WireSeconds(MaestroSession::expected_reply_bytes()) + options_.io_timeout_s;
      return status;
    case SerialPort::Result::kGone: Lost(t_s, "write"); return BusStatus::kDisconnected;
    case SerialPort::Result::kTimeout:
      ++counters_.write_timeouts;
      return status == BusStatus::kOk ? BusStatus::kTimeout : status;
    case SerialPort::Result::kError: break;
  }
  return status == BusStatus::kOk ? BusStatus::kIoError : status;
}

}  // namespace mexi
