#pragma once
// A faulty cable between a host and a serial device, in real time: its own pseudo terminal
// faces the host (under a stable name, a symlink, as /dev/ttyACM0 would be) and it relays
// to the device path (e.g. a PtyFirmwareServer's /dev/pts/N) through one FaultyChannel per
// direction (drops, bit flips, delay, throughput). Unplug() closes the host's pty and
// removes the name, so the host sees the device vanish (EIO) and cannot reopen it;
// Replug() makes a new pty under the same name. The device never notices either: it just
// hears no bytes, as a board whose USB cable was pulled would.
//
// The relay runs on its own thread from construction to destruction.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hardware/link_faults.h"
#include "hardware/serial_port.h"

namespace mexi {

struct FaultyLinkOptions {
  std::string device_path;  // where the device is (its pty's slave side)
  std::string link_path;    // the name the host opens; a symlink to this link's pty
  LinkFaults to_device{};
  LinkFaults to_host{};
  std::uint64_t seed{1};  // the two directions draw from seed and seed + 1
  int poll_period_ms{1};  // bytes are relayed at least this often
};

class FaultyLink {
 public:
  /// Opens the device, makes the host's pty and its name, starts relaying.
  /// @throws std::runtime_error when any of that fails.
  explicit FaultyLink(const FaultyLinkOptions& options);
  ~FaultyLink();
  FaultyLink(const FaultyLink&) = delete;
  FaultyLink& operator=(const FaultyLink&) = delete;

  const std::string& link_path() const { return options_.link_path; }

  /// Faults for the bytes from now on; thread-safe.
  void SetFaults(const LinkFaults& to_device, const LinkFaults& to_host);
  /// Pulls the cable: returns once the host's pty is closed and the name is gone. Bytes in
  /// flight are lost.
  void Unplug();
  /// Plugs it back: returns once a new pty answers under the name.
  void Replug();
  bool plugged() const;

  /// Empty, or the first thing that went wrong talking to the device (it went away, or
  /// refused bytes); the relay keeps running either way.
  std::string device_error() const;
  LinkStats to_device_stats() const;
  LinkStats to_host_stats() const;
  /// The longest the relay thread went without relaying beyond its poll period (a loaded
  /// machine's scheduling): every byte may have been that much later still.
  double max_stall_s() const;

 private:
  void Run();
  // Run's parts: plug or cut as asked (returns the pty's descriptor, -1 when cut); move the
  // bytes that came in both ways through the fault models (with mutex_ held)
  int ServicePlugRequest();
  void MoveBytes(double t_s, std::vector<std::uint8_t>* bytes);
  // the host side's pty and its name; false and a message when it fails
  bool Plug(std::string* error);
  void Cut();
  double Now() const;

  FaultyLinkOptions options_;
  SerialPort device_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  FaultyChannel to_device_;
  FaultyChannel to_host_;
  int master_fd_{-1};
  int slave_fd_{-1};  // held so the master never sees a hang-up between host sessions
  bool want_plugged_{true};
  bool plugged_{false};
  std::string error_;         // why the last plug on the relay thread failed, for Replug
  std::string device_error_;  // sticky: the first device failure
  double max_stall_s_{0.0};
  std::atomic<bool> stop_{false};
  std::chrono::steady_clock::time_point start_;
  std::thread thread_;
};

}  // namespace mexi
