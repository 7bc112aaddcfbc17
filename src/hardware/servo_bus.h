#pragma once
// One interface to the servos, whatever is behind it: the firmware emulated in-process
// ("sim"), a real serial device ("serial"), or nothing at all ("mock").
//
// Lifecycle (as ros2_control's hardware components):
//   kUnconfigured --Configure()--> kInactive --Activate()--> kActive
//   kActive --Deactivate()--> kInactive
// kInactive: communication is up, Read works, Write is refused (kNotActive).
// kActive: Write and Read work. Deactivate sends nothing: without commands the firmware's
// watchdog takes the servos home slowly.
//
// Write and Read never throw and never block longer than the backend's I/O timeout.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "common/servo_types.h"
#include "hardware/servo_calibration.h"

namespace mexi {

enum class BusStatus : std::uint8_t {
  kOk,
  kNotConfigured,  // call Configure first
  kNotActive,      // Write outside kActive
  kIoError,        // the device refused bytes
  kTimeout,        // replies did not come in time; the states are the last good ones
  kDisconnected,   // the device went away; the bus retries on later calls
  kBusy,           // the line is still busy with earlier bytes: this call's bytes were not sent
                   // (a Write's targets are stale by the next Write, which sends them all anew)
  kBadReply,       // replies came garbled (a wrong count, or a position outside its servo's
                   // range); the states are the last good ones
};
const char* ToString(BusStatus status);

enum class BusState : std::uint8_t { kUnconfigured, kInactive, kActive };

/// What is behind the bus: the firmware emulated in-process, a real serial device, or nothing.
enum class ServoBackend : std::uint8_t { kSim, kSerial, kMock };
/// "sim", "serial" or "mock": the name on the command line and in summary.json.
std::string_view ToString(ServoBackend backend);
/// The backend of that name; nullopt for another.
std::optional<ServoBackend> ParseServoBackend(std::string_view name);

/// Everything a backend may need; each uses what applies to it.
struct ServoBusOptions {
  ServoBackend backend{ServoBackend::kSim};
  std::string port{"/dev/ttyACM0"};  // serial
  int baud{115200};                  // serial, and the emulated wire of sim
  double io_timeout_s{0.05};         // serial: how long replies may take
  double reconnect_period_s{1.0};    // serial: how often to retry a lost device
  double max_backlog_s{0.04};        // serial: bytes not yet on the wire (at baud) beyond this
                                     // make Write and the queries wait for a later call
  bool send_leds{true};              // false for a stock Maestro (it does not know 0xC0)
  bool use_multiple_targets{true};   // false for a Micro Maestro 6 (no 0x9F)
  double max_outage_s{1.0};          // a run fails on a longer outage (ticks with the bus down)
  FirmwareOptions firmware{};        // sim: the emulated firmware's watchdog and home speed
};

class ServoBus {
 public:
  virtual ~ServoBus() = default;
  ServoBus(const ServoBus&) = delete;
  ServoBus& operator=(const ServoBus&) = delete;

  /// kUnconfigured -> kInactive: opens the link.
  BusStatus Configure();
  /// kInactive -> kActive at time t_s.
  BusStatus Activate(double t_s);
  /// kActive -> kInactive at time t_s.
  BusStatus Deactivate(double t_s);
  /// Sends the nominal angles, velocities and LED levels (SPEC §5 order).
  BusStatus Write(double t_s, const ServoCommands& commands);
  /// Fills states with what the servos report. Read-back is pipelined: positions come
  /// from Get Position queries sent by the previous Read, so the loop never waits on
  /// the wire; they are one Read period old.
  BusStatus Read(double t_s, ServoStates* states);

  BusState state() const { return state_; }
  virtual std::string_view backend() const = 0;
  /// How often the device came back after it went away (serial; 0 for the others).
  virtual int reconnects() const { return 0; }

 protected:
  ServoBus() = default;
  virtual BusStatus OnConfigure() = 0;
  virtual BusStatus OnActivate(double /*t_s*/) { return BusStatus::kOk; }
  virtual BusStatus OnDeactivate(double /*t_s*/) { return BusStatus::kOk; }
  virtual BusStatus OnWrite(double t_s, const ServoCommands& commands) = 0;
  virtual BusStatus OnRead(double t_s, ServoStates* states) = 0;

 private:
  BusState state_{BusState::kUnconfigured};
};

/// The backend of options.backend.
std::unique_ptr<ServoBus> MakeServoBus(const ServoCalibration& calibration, const ServoBusOptions& options);

}  // namespace mexi
