#pragma once
// The "serial" backend: the same Maestro bytes as "sim", over a real serial device
// (a Pololu Mini Maestro on /dev/ttyACM0, or `mexi firmware --pty`). Non-blocking: Write
// waits at most io_timeout_s for room, Read only takes what has arrived.
//
// Faults (docs/protocol.md, "Faults on the serial link"):
// - The device goes away: kDisconnected; the bus retries opening the same path every
//   reconnect_period_s (in the t_s it is given) and after a reconnect resends every speed
//   and LED level.
// - A line slower than the command rate: the bus keeps an estimate of the bytes not yet on
//   the wire at the configured baud; while that backlog exceeds max_backlog_s, Write and the
//   position queries send nothing and return kBusy. Only the newest targets ever go out
//   (every Write sends all of them), so nothing queues up and no call waits on the line.
// - Replies late, lost or garbled: a query batch that is not answered by the time the wire
//   needs plus io_timeout_s is dropped (kTimeout) and asked again. When more than one batch
//   of answers has come (a late one, then the next), the newest 30 bytes count; answers with
//   a position outside its servo's range are dropped (kBadReply).
// Each outage (from the first call that is not kOk until calls have been kOk for
// kRecoveredAfterS) is logged once when it begins and once when it ends, with counts.

#include <cstdint>
#include <string>
#include <vector>

#include "hardware/maestro_session.h"
#include "hardware/serial_port.h"
#include "hardware/servo_bus.h"

namespace mexi {

/// What the serial bus has been through since Configure.
struct SerialLinkCounters {
  int outages{0};          // periods of calls that were not kOk
  int reconnects{0};       // the device came back after it went away
  int writes_skipped{0};   // Writes not sent because the line was busy (kBusy)
  int write_waits{0};      // writes that found no room in the port and had to wait
  int queries_sent{0};     // query batches sent (15 Get Position each)
  int queries_skipped{0};  // query batches not sent because the line was busy
  int reply_timeouts{0};   // query batches not answered in time (kTimeout)
  int write_timeouts{0};   // writes the port took no bytes of in io_timeout_s (kTimeout)
  int bad_replies{0};      // answers dropped as garbled (kBadReply)
};

class SerialServoBus final : public ServoBus {
 public:
  /// Calls have been kOk this long (in t_s) when an outage counts as over.
  static constexpr double kRecoveredAfterS = 0.5;

  SerialServoBus(const ServoCalibration& calibration, const ServoBusOptions& options);
  std::string_view backend() const override { return "serial"; }

  bool connected() const { return port_.is_open(); }
  int reconnect_count() const { return counters_.reconnects; }
  int reconnects() const override { return counters_.reconnects; }
  SerialLinkCounters counters() const {
    SerialLinkCounters c = counters_;
    c.write_waits = port_.write_waits();
    return c;
  }
  /// True from the first call that was not kOk until calls have been kOk for kRecoveredAfterS.
  bool in_outage() const { return in_outage_; }
  /// Seconds of bytes written but not yet on the wire at t_s, at the configured baud.
  double backlog_s(double t_s) const;

 protected:
  BusStatus OnConfigure() override;
  BusStatus OnWrite(double t_s, const ServoCommands& commands) override;
  BusStatus OnRead(double t_s, ServoStates* states) override;

 private:
  // false while disconnected (after a retry that failed, or before the retry is due)
  bool EnsureConnected(double t_s);
  BusStatus AskPositions(double t_s, BusStatus status);
  void Lost(double t_s, const char* what);
  // the wire time of n bytes at the configured baud (8N1: 10 bits a byte)
  double WireSeconds(std::size_t n) const;
  // bytes handed to the port at t_s: the line is busy that much longer
  void Sent(double t_s, std::size_t n);
  // every call's status goes through here: outages begin and end, each logged once
  BusStatus Note(double t_s, BusStatus status);

  ServoCalibration calibration_;
  ServoBusOptions options_;
  MaestroSession session_;
  SerialPort port_;
  MaestroEncoder encoder_;
  std::vector<std::uint8_t> rx_;
  bool queries_pending_{false};
  double replies_due_t_s_{0.0};
  double line_free_t_s_{0.0};
  double last_attempt_t_s_{-1e9};
  ServoStates reported_{};
  SerialLinkCounters counters_{};
  SerialLinkCounters counters_at_outage_{};
  SerialLinkCounters counters_before_call_{};  // an outage's counts include the call that began it
  bool in_outage_{false};
  double outage_start_t_s_{0.0};
  double last_bad_t_s_{0.0};
};

}  // namespace mexi
