#include "hardware/pty_firmware_server.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "hardware/serial_port.h"

namespace mexi {

PtyFirmwareServer::PtyFirmwareServer(const fw::FirmwareConfig& config, const PtyServerOptions& options)
    : options_(options), board_(config, options.baud) {
  if (!board_.firmware().ok()) {
    throw std::runtime_error(
        fmt::format("firmware config rejected: {}", fw::ToString(board_.firmware().config_status())));
  }
  master_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master_fd_ < 0 || ::grantpt(master_fd_) != 0 || ::unlockpt(master_fd_) != 0) {
    const std::string why = std::strerror(errno);
    if (master_fd_ >= 0) ::close(master_fd_);
    throw std::runtime_error(fmt::format("cannot create a pseudo terminal: {}", why));
  }
  const char* name = ::ptsname(master_fd_);
  if (name == nullptr) {
    ::close(master_fd_);
    throw std::runtime_error("ptsname failed");
  }
  slave_path_ = name;
  slave_fd_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  // raw at once, so nothing a client sends before its own setup is echoed or translated
  const std::string error = slave_fd_ >= 0 ? SerialPort::MakeRaw(slave_fd_, 0) : "open failed";
  if (!error.empty()) {
    ::close(master_fd_);
    if (slave_fd_ >= 0) ::close(slave_fd_);
    throw std::runtime_error(fmt::format("{}: {}", slave_path_, error));
  }
  ::fcntl(master_fd_, F_SETFL, ::fcntl(master_fd_, F_GETFL) | O_NONBLOCK);
}

PtyFirmwareServer::~PtyFirmwareServer() {
  if (slave_fd_ >= 0) ::close(slave_fd_);
  if (master_fd_ >= 0) ::close(master_fd_);
}

void PtyFirmwareServer::PrintPath(std::FILE* out) const {
  std::fprintf(out, "pty: %s\n", slave_path_.c_str());
  std::fflush(out);
}

std::uint16_t PtyFirmwareServer::position_qus(std::size_t channel) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return board_.firmware().position_qus(channel);
}

std::uint16_t PtyFirmwareServer::target_qus(std::size_t channel) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return board_.firmware().target_qus(channel);
}

std::uint32_t PtyFirmwareServer::command_count() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return board_.firmware().command_count();
}

std::uint16_t PtyFirmwareServer::errors() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return board_.firmware().errors();
}

bool PtyFirmwareServer::watchdog_tripped() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return board_.firmware().watchdog_tripped();
}

double PtyFirmwareServer::max_stall_s() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return max_stall_us_ * 1e-6;
}

void PtyFirmwareServer::SetFrameObserver(std::function<void(const fw::PwmFrame&)> observer) {
  const std::lock_guard<std::mutex> lock(mutex_);
  observer_ = std::move(observer);
}

void PtyFirmwareServer::Run(const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto now_us = [&] {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start).count());
  };
  std::uint32_t observed_frame = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    board_.Reset(0);
    if (observer_) observer_(board_.firmware().pwm_frame());
    observed_frame = board_.firmware().pwm_frame().index;
  }
  std::uint8_t in[256];
  std::uint8_t out[256];
  std::uint64_t last_pass_us = now_us();
  while (!stop.load()) {
    pollfd p{master_fd_, POLLIN, 0};
    ::poll(&p, 1, options_.poll_period_ms);
    const std::lock_guard<std::mutex> lock(mutex_);
    std::uint64_t t = now_us();
    const std::uint64_t period_us = static_cast<std::uint64_t>(options_.poll_period_ms) * 1000;
    if (t > last_pass_us + period_us) max_stall_us_ = std::max(max_stall_us_, t - last_pass_us - period_us);
    last_pass_us = t;
    for (;;) {
      const ssize_t n = ::read(master_fd_, in, sizeof(in));
      if (n > 0) {
        board_.HostWrite(t, in, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      break;  // EAGAIN: nothing more; EIO: no client right now
    }
    // frame by frame, so that an observer sees every frame even when this thread ran late
    for (std::uint64_t frame_us = (board_.firmware().now_us() / fw::kPwmPeriodUs + 1) * fw::kPwmPeriodUs; frame_us <= t;
         frame_us += fw::kPwmPeriodUs) {
      board_.AdvanceTo(frame_us);
      if (observer_ && board_.firmware().pwm_frame().index != observed_frame) {
        observer_(board_.firmware().pwm_frame());
      }
      observed_frame = board_.firmware().pwm_frame().index;
    }
    board_.AdvanceTo(t);
    for (std::size_t n; (n = board_.HostRead(t, out, sizeof(out))) > 0;) {
      std::size_t done = 0;
      while (done < n) {
        const ssize_t w = ::write(master_fd_, out + done, n - done);
        if (w > 0) {
          done += static_cast<std::size_t>(w);
        } else if (w < 0 && errno == EINTR) {
          continue;
        } else {
          break;  // the client does not read: drop the reply, as a real UART would
        }
      }
    }
  }
}

}  // namespace mexi
