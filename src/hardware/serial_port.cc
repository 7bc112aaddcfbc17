#include "hardware/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace mexi {

namespace {

bool BaudToSpeed(int baud, speed_t* speed) {
  switch (baud) {
    case 9600: *speed = B9600; return true;
    case 19200: *speed = B19200; return true;
    case 38400: *speed = B38400; return true;
    case 57600: *speed = B57600; return true;
    case 115200: *speed = B115200; return true;
    case 230400: *speed = B230400; return true;
    case 460800: *speed = B460800; return true;
    default: return false;
  }
}

int ToPollMs(double s) { return s <= 0.0 ? 0 : static_cast<int>(std::ceil(s * 1000.0)); }

// a device that was unplugged (or a pty whose other side closed) reports these
bool IsGone(int err) { return err == EIO || err == ENXIO || err == ENODEV || err == EBADF; }

}  // namespace

std::string SerialPort::MakeRaw(int fd, int baud) {
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) return fmt::format("tcgetattr: {}", std::strerror(errno));
  tio.c_iflag &=
      ~static_cast<tcflag_t>(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL | IXON | IXOFF | IXANY);
  tio.c_oflag &= ~static_cast<tcflag_t>(OPOST);
  tio.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  tio.c_cflag |= CS8 | CREAD | CLOCAL;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (baud != 0) {
    speed_t speed{};
    if (!BaudToSpeed(baud, &speed)) return fmt::format("unsupported baud rate {}", baud);
    cfsetispeed(&tio, speed);
    cfsetospeed(&tio, speed);
  }
  if (tcsetattr(fd, TCSANOW, &tio) != 0) return fmt::format("tcsetattr: {}", std::strerror(errno));
  return {};
}

std::string SerialPort::Open(const std::string& path, int baud) {
  Close();
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fmt::format("cannot open {}: {}", path, std::strerror(errno));
  std::string error = MakeRaw(fd, baud);
  if (!error.empty()) {
    ::close(fd);
    return fmt::format("{}: {}", path, error);
  }
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  return {};
}

void SerialPort::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

SerialPort::Result SerialPort::Write(std::span<const std::uint8_t> bytes, double timeout_s) {
  if (fd_ < 0) return Result::kGone;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      return IsGone(errno) ? Result::kGone : Result::kError;
    }
    ++write_waits_;
    pollfd p{fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, ToPollMs(timeout_s));
    if (r == 0) return Result::kTimeout;
    if (r < 0 && errno != EINTR) return Result::kError;
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return Result::kGone;
  }
  return Result::kOk;
}

SerialPort::Result SerialPort::ReadAvailable(std::vector<std::uint8_t>* out, double wait_s) {
  if (fd_ < 0) return Result::kGone;
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, ToPollMs(wait_s));
  if (r < 0) return errno == EINTR ? Result::kOk : Result::kError;
  if (r == 0) return Result::kTimeout;
  if (p.revents & POLLNVAL) return Result::kGone;
  std::uint8_t buf[256];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof(buf));
    if (n > 0) {
      out->insert(out->end(), buf, buf + n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    // raw mode with VMIN = VTIME = 0 returns 0 when the queue is empty
    if (n == 0 || errno == EAGAIN || errno == EWOULDBLOCK) break;
    // EIO: the device was unplugged, or the pty's other side closed
    return IsGone(errno) ? Result::kGone : Result::kError;
  }
  if (p.revents & (POLLHUP | POLLERR)) return Result::kGone;
  return Result::kOk;
}

}  // namespace mexi
