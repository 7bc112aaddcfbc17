#pragma once
// The "serial" backend: the same Maestro bytes as "sim", over a real serial device
// (a Pololu Mini Maestro on /dev/ttyACM0, or `mexi firmware --pty`). Non-blocking: Write
// waits at most io_timeout_s for room, Read only takes what has arrived. When the
// device goes away the bus reports kDisconnected, logs once, and retries every
// reconnect_period_s (measured in the t_s it is given); after a reconnect it resends
// every speed and LED level.

#include <cstdint>
#include <string>
#include <vector>

#include "hardware/maestro_session.h"
#include "hardware/serial_port.h"
#include "hardware/servo_bus.h"

namespace mexi {

class SerialServoBus final : public ServoBus {
 public:
  SerialServoBus(const ServoCalibration& calibration, const ServoBusOptions& options);
  std::string_view backend() const override { return "serial"; }

  bool connected() const { return port_.is_open(); }
  int reconnect_count() const { return reconnect_count_; }

 protected:
  BusStatus OnConfigure() override;
  BusStatus OnWrite(double t_s, const ServoCommands& commands) override;
  BusStatus OnRead(double t_s, ServoStates* states) override;

 private:
  // false while disconnected (after a retry that failed, or before the retry is due)
  bool EnsureConnected(double t_s);
  void Lost(const char* what);

  ServoCalibration calibration_;
  ServoBusOptions options_;
  MaestroSession session_;
  SerialPort port_;
  MaestroEncoder encoder_;
  std::vector<std::uint8_t> rx_;
  bool queries_pending_{false};
  double queries_sent_t_s_{0.0};
  double last_attempt_t_s_{-1e9};
  int reconnect_count_{0};
  ServoStates reported_{};
};

}  // namespace mexi
