#include "hardware/faulty_link.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace mexi {

FaultyLink::FaultyLink(const FaultyLinkOptions& options)
    : options_(options),
      to_device_(options.to_device, options.seed),
      to_host_(options.to_host, options.seed + 1),
      start_(std::chrono::steady_clock::now()) {
  const std::string error = device_.Open(options_.device_path, 115200);
  if (!error.empty()) throw std::runtime_error(fmt::format("faulty link: {}", error));
  std::string plug_error;
  if (!Plug(&plug_error)) throw std::runtime_error(fmt::format("faulty link: {}", plug_error));
  thread_ = std::thread([this] { Run(); });
}

FaultyLink::~FaultyLink() {
  stop_ = true;
  thread_.join();
  Cut();
}

double FaultyLink::Now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool FaultyLink::Plug(std::string* error) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    *error = fmt::format("cannot create a pseudo terminal: {}", std::strerror(errno));
    if (master >= 0) ::close(master);
    return false;
  }
  const char* name = ::ptsname(master);
  const std::string slave_path = name != nullptr ? name : "";
  const int slave = slave_path.empty() ? -1 : ::open(slave_path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  // raw before the host can open it, so nothing it sends is echoed or translated
  std::string raw_error = slave >= 0 ? SerialPort::MakeRaw(slave, 0) : "cannot open the slave side";
  if (raw_error.empty()) {
    std::error_code ec;
    std::filesystem::remove(options_.link_path, ec);
    std::filesystem::create_symlink(slave_path, options_.link_path, ec);
    if (ec) raw_error = fmt::format("cannot link {} to {}: {}", options_.link_path, slave_path, ec.message());
  }
  if (!raw_error.empty()) {
    *error = fmt::format("{}: {}", slave_path, raw_error);
    if (slave >= 0) ::close(slave);
    ::close(master);
    return false;
  }
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  master_fd_ = master;
  slave_fd_ = slave;
  plugged_ = true;
  return true;
}

void FaultyLink::Cut() {
  if (!plugged_) return;
  // the name goes first, so the host cannot reopen the dying pty
  std::error_code ec;
  std::filesystem::remove(options_.link_path, ec);
  ::close(slave_fd_);
  ::close(master_fd_);
  slave_fd_ = -1;
  master_fd_ = -1;
  plugged_ = false;
  to_device_.Clear();
  to_host_.Clear();
}

void FaultyLink::SetFaults(const LinkFaults& to_device, const LinkFaults& to_host) {
  const std::lock_guard<std::mutex> lock(mutex_);
  to_device_.set_faults(to_device);
  to_host_.set_faults(to_host);
}

void FaultyLink::Unplug() {
  std::unique_lock<std::mutex> lock(mutex_);
  want_plugged_ = false;
  changed_.wait(lock, [this] { return !plugged_; });
}

void FaultyLink::Replug() {
  std::unique_lock<std::mutex> lock(mutex_);
  want_plugged_ = true;
  error_.clear();
  changed_.wait(lock, [this] { return plugged_ || !error_.empty(); });
  if (!plugged_) throw std::runtime_error(fmt::format("faulty link: {}", error_));
}

bool FaultyLink::plugged() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return plugged_;
}

std::string FaultyLink::device_error() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return device_error_;
}

double FaultyLink::max_stall_s() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return max_stall_s_;
}

LinkStats FaultyLink::to_device_stats() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return to_device_.stats();
}

LinkStats FaultyLink::to_host_stats() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return to_host_.stats();
}

int FaultyLink::ServicePlugRequest() {
  // plugging happens on this thread only, so no poll ever sees a closed descriptor
  const std::lock_guard<std::mutex> lock(mutex_);
  if (want_plugged_ != plugged_) {
    if (want_plugged_) {
      if (!Plug(&error_)) want_plugged_ = false;
    } else {
      Cut();
    }
    changed_.notify_all();
  }
  return master_fd_;
}

void FaultyLink::MoveBytes(double t, std::vector<std::uint8_t>* bytes) {
  std::uint8_t buf[256];
  if (master_fd_ >= 0) {
    for (;;) {
      const ssize_t n = ::read(master_fd_, buf, sizeof(buf));
      if (n > 0) {
        to_device_.Push(t, std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      break;  // EAGAIN: nothing more
    }
  }
  bytes->clear();
  if (device_.ReadAvailable(bytes, 0.0) == SerialPort::Result::kGone) {
    if (device_error_.empty()) device_error_ = "the device went away";
  }
  to_host_.Push(t, *bytes);

  bytes->clear();
  to_device_.Pop(t, bytes);
  if (!bytes->empty() && device_.Write(*bytes, 0.01) != SerialPort::Result::kOk) {
    if (device_error_.empty()) device_error_ = "the device refused bytes";
  }
  bytes->clear();
  to_host_.Pop(t, bytes);
  std::size_t done = 0;
  while (master_fd_ >= 0 && done < bytes->size()) {
    const ssize_t w = ::write(master_fd_, bytes->data() + done, bytes->size() - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // the host does not read (20 KB unread): the rest is lost, as on a UART
    }
  }
}

void FaultyLink::Run() {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(1024);
  double last_pass_s = Now();
  while (!stop_.load()) {
    const int fd = ServicePlugRequest();
    if (fd >= 0) {
      pollfd p{fd, POLLIN, 0};
      ::poll(&p, 1, options_.poll_period_ms);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(options_.poll_period_ms));
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    const double t = Now();
    max_stall_s_ = std::max(max_stall_s_, t - last_pass_s - options_.poll_period_ms * 1e-3);
    last_pass_s = t;
    MoveBytes(t, &bytes);
  }
}

}  // namespace mexi
