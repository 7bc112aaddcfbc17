#pragma once
// A tap on the serial line between `mexi run --backend serial` and `mexi firmware --pty`: a
// new pseudo terminal for the host (`--port <path()>`), every byte passed on to the firmware's
// pty and back, and the host's bytes kept, so that a test can read the Maestro commands as they
// went over the wire. Used by the lip-sync test over the pty backend (tests/integration).

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace mexi::testing {

class MaestroTap {
 public:
  explicit MaestroTap(const std::string& firmware_path) {
    host_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (host_ < 0 || grantpt(host_) != 0 || unlockpt(host_) != 0) return;
    path_ = ptsname(host_);
    // held open: a master whose slave is closed reports a hang-up on every poll
    host_slave_ = open(path_.c_str(), O_RDWR | O_NOCTTY);
    firmware_ = open(firmware_path.c_str(), O_RDWR | O_NOCTTY);
    if (host_slave_ < 0 || firmware_ < 0) return;
    for (int fd : {host_, host_slave_, firmware_}) MakeRaw(fd);
    thread_ = std::thread([this] { Pump(); });
  }
  ~MaestroTap() {
    Stop();
    for (int fd : {host_, host_slave_, firmware_}) {
      if (fd >= 0) close(fd);
    }
  }
  MaestroTap(const MaestroTap&) = delete;
  MaestroTap& operator=(const MaestroTap&) = delete;

  bool ok() const { return thread_.joinable(); }
  /// The pty the host opens.
  const std::string& path() const { return path_; }
  /// Stops passing bytes on; then host_bytes() is complete.
  void Stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  const std::vector<std::uint8_t>& host_bytes() const { return from_host_; }

  /// The targets (qus, by channel from 0) of each Set Multiple Targets the host sent that
  /// starts at channel 0 and covers `channels`, in order: one per Write of the loop.
  std::vector<std::vector<int>> TargetBatches(int channels) const {
    std::vector<std::vector<int>> batches;
    const auto& b = from_host_;
    for (std::size_t i = 0; i + 2 < b.size(); ++i) {
      if (b[i] != 0x9F || b[i + 2] != 0 || b[i + 1] < channels || i + 3 + 2 * b[i + 1] > b.size()) continue;
      std::vector<int> targets(b[i + 1]);
      for (std::size_t c = 0; c < targets.size(); ++c) targets[c] = b[i + 3 + 2 * c] | (b[i + 4 + 2 * c] << 7);
      batches.push_back(std::move(targets));
    }
    return batches;
  }

 private:
  static void MakeRaw(int fd) {
    termios tio{};
    if (tcgetattr(fd, &tio) != 0) return;
    cfmakeraw(&tio);
    tcsetattr(fd, TCSANOW, &tio);
  }
  // passes bytes on both ways until stopped
  void Pump() {
    std::array<std::uint8_t, 512> buf{};
    while (running_) {
      pollfd p[2] = {{host_, POLLIN, 0}, {firmware_, POLLIN, 0}};
      if (poll(p, 2, 10) <= 0) continue;
      if (p[0].revents & POLLIN) {
        const ssize_t n = read(host_, buf.data(), buf.size());
        if (n > 0) {
          from_host_.insert(from_host_.end(), buf.begin(), buf.begin() + n);
          WriteAll(firmware_, buf.data(), static_cast<std::size_t>(n));
        }
      }
      if (p[1].revents & POLLIN) {
        const ssize_t n = read(firmware_, buf.data(), buf.size());
        if (n > 0) WriteAll(host_, buf.data(), static_cast<std::size_t>(n));
      }
    }
  }
  static void WriteAll(int fd, const std::uint8_t* data, std::size_t n) {
    while (n > 0) {
      const ssize_t w = write(fd, data, n);
      if (w <= 0) return;
      data += w;
      n -= static_cast<std::size_t>(w);
    }
  }

  int host_ = -1, host_slave_ = -1, firmware_ = -1;
  std::string path_;
  std::atomic<bool> running_{true};
  std::vector<std::uint8_t> from_host_;
  std::thread thread_;
};

}  // namespace mexi::testing
