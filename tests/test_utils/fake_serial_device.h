#pragma once
// A serial device that a test plays itself: a raw pty under a stable name (a symlink, as
// /dev/ttyACM0 would be); the test reads what the host sent and writes the answers. Gone
// (name and pty) when destroyed, as an unplugged device.

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/servo_names.h"
#include "firmware_sim/protocol.h"
#include "hardware/serial_port.h"

namespace mexi::test {

class FakeSerialDevice {
 public:
  explicit FakeSerialDevice(const std::filesystem::path& name) : name_(name) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) throw std::runtime_error("no pty");
    slave_path_ = ::ptsname(master_);
    slave_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY);
    if (slave_ < 0 || !SerialPort::MakeRaw(slave_, 0).empty()) throw std::runtime_error("no raw pty");
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    std::filesystem::remove(name_);
    std::filesystem::create_symlink(slave_path_, name_);
  }
  ~FakeSerialDevice() {
    std::filesystem::remove(name_);
    ::close(slave_);
    ::close(master_);
  }

  // what the host sent: at least min_bytes if they come within 100 ms, then whatever follows
  // until the line has been quiet for quiet_ms
  std::vector<std::uint8_t> Take(std::size_t min_bytes = 0, int quiet_ms = 0) {
    std::vector<std::uint8_t> out;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    std::uint8_t buf[512];
    for (;;) {
      for (ssize_t n; (n = ::read(master_, buf, sizeof(buf))) > 0;) out.insert(out.end(), buf, buf + n);
      const bool enough = out.size() >= min_bytes;
      if (enough && quiet_ms == 0) return out;
      if (!enough && std::chrono::steady_clock::now() > give_up) return out;
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, enough ? quiet_ms : 5) == 0 && enough) return out;
    }
  }
  // sends bytes; returns once they wait in the host's input queue (the slave side we hold
  // shares it), so that the host's next Read sees them
  void Send(const std::vector<std::uint8_t>& bytes) {
    ASSERT_EQ(::write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    int queued = 0;
    while (::ioctl(slave_, FIONREAD, &queued) == 0 && queued < static_cast<int>(bytes.size()) &&
           std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  // answers every Get Position the host sent with pulse_us for every channel; with
  // wait_for_queries, first waits (up to 100 ms) for a whole batch of them; returns what the
  // host sent
  std::vector<std::uint8_t> AnswerQueries(bool wait_for_queries, double pulse_us = 1500.0) {
    std::vector<std::uint8_t> got;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    for (;;) {
      const std::vector<std::uint8_t> more = Take();
      got.insert(got.end(), more.begin(), more.end());
      const auto queries = std::count(got.begin(), got.end(), fw::kCmdGetPosition);
      if (!wait_for_queries || queries >= static_cast<long>(kServoCount) ||
          std::chrono::steady_clock::now() > give_up) {
        break;
      }
      pollfd p{master_, POLLIN, 0};
      ::poll(&p, 1, 5);
    }
    std::vector<std::uint8_t> replies;
    for (std::size_t i = 0; i + 1 < got.size(); ++i) {
      if (got[i] != fw::kCmdGetPosition) continue;
      const auto qus = static_cast<std::uint16_t>(pulse_us * 4);
      replies.push_back(static_cast<std::uint8_t>(qus & 0xFF));
      replies.push_back(static_cast<std::uint8_t>(qus >> 8));
    }
    if (!replies.empty()) Send(replies);
    return got;
  }

  /// The pty itself (/dev/pts/N), for a client that does not go through the name.
  const std::string& slave_path() const { return slave_path_; }

 private:
  std::filesystem::path name_;
  std::string slave_path_;
  int master_{-1};
  int slave_{-1};
};

}  // namespace mexi::test
