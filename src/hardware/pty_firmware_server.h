#pragma once
// The firmware as its own serial device: a pseudo terminal whose slave side (/dev/pts/N)
// speaks the Maestro protocol, as a real board on /dev/ttyACM0 would. Runs in real time
// (the steady clock is this emulated board's own clock) and emulates the wire's byte
// timing at the given baud rate. Used by `mexi firmware --pty` and the serial tests.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

#include "firmware_sim/emulated_board.h"
#include "firmware_sim/firmware_config.h"

namespace mexi {

struct PtyServerOptions {
  std::uint32_t baud{115200};
  int poll_period_ms{1};  // ramps, frames and watchdog run at least this often
};

class PtyFirmwareServer {
 public:
  /// Opens the pseudo terminal. @throws std::runtime_error when it cannot, or when the
  /// firmware config is invalid.
  explicit PtyFirmwareServer(const fw::FirmwareConfig& config, const PtyServerOptions& options = {});
  ~PtyFirmwareServer();
  PtyFirmwareServer(const PtyFirmwareServer&) = delete;
  PtyFirmwareServer& operator=(const PtyFirmwareServer&) = delete;

  /// Where clients connect (e.g. /dev/pts/3).
  const std::string& slave_path() const { return slave_path_; }
  /// Prints "pty: <path>" and a newline, then flushes.
  void PrintPath(std::FILE* out) const;

  /// Serves the protocol until stop becomes true (checked every poll period).
  void Run(const std::atomic<bool>& stop);

  /// Called with every 50 Hz PWM frame, in order, none skipped however late the server
  /// thread runs (it advances the firmware frame by frame); on the server thread, under
  /// its lock, so keep it short. Thread-safe.
  void SetFrameObserver(std::function<void(const fw::PwmFrame&)> observer);

  /// Thread-safe snapshots of the firmware, for tests and status output.
  std::uint16_t position_qus(std::size_t channel) const;
  std::uint16_t target_qus(std::size_t channel) const;
  std::uint32_t command_count() const;
  /// Error bits without clearing them (a host's Get Errors clears them).
  std::uint16_t errors() const;
  bool watchdog_tripped() const;
  /// The longest the server thread went without serving beyond its poll period (a loaded
  /// machine's scheduling); bytes and replies waited that much longer.
  double max_stall_s() const;

 private:
  PtyServerOptions options_;
  mutable std::mutex mutex_;
  fw::EmulatedBoard board_;
  std::function<void(const fw::PwmFrame&)> observer_;
  std::uint64_t max_stall_us_{0};
  int master_fd_{-1};
  int slave_fd_{-1};  // kept open so the master never sees a hang-up between clients
  std::string slave_path_;
};

}  // namespace mexi
