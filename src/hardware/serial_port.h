#pragma once
// A POSIX serial port in raw mode (8N1, no flow control), non-blocking, with explicit
// timeouts. Also used for the master side of a pseudo terminal.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mexi {

class SerialPort {
 public:
  enum class Result : std::uint8_t { kOk, kTimeout, kGone, kError };

  SerialPort() = default;
  ~SerialPort() { Close(); }
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Opens path in raw mode at baud; returns an empty string or what went wrong.
  std::string Open(const std::string& path, int baud);
  void Close();
  bool is_open() const { return fd_ >= 0; }

  /// Writes all bytes, waiting at most timeout_s for room.
  Result Write(std::span<const std::uint8_t> bytes, double timeout_s);
  /// How often Write found no room and had to wait (since construction, across reopens).
  int write_waits() const { return write_waits_; }
  /// Appends what arrives within wait_s (0: only what is there now).
  Result ReadAvailable(std::vector<std::uint8_t>* out, double wait_s);

  /// Puts an open descriptor in raw 8N1 mode at baud (0: keep the speed).
  static std::string MakeRaw(int fd, int baud);

 private:
  int fd_{-1};
  int write_waits_{0};
};

}  // namespace mexi
