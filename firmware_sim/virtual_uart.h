#pragma once
// The emulated wire between host and firmware: 8N1 framing, so every byte takes
// 10 bit times; bytes queue back to back and arrive in order. Fixed capacity, no heap.

#include <array>
#include <cstddef>
#include <cstdint>

namespace mexi::fw {

/// One direction of a serial line.
class SerialLine {
 public:
  static constexpr std::size_t kCapacity = 1024;     // bytes in flight
  static constexpr std::uint32_t kBitsPerByte = 10;  // start + 8 data + stop

  explicit SerialLine(std::uint32_t baud = 115200);

  /// Sends n bytes at now_us; returns how many fit (the rest are dropped by the caller's choice).
  std::size_t Write(std::uint64_t now_us, const std::uint8_t* data, std::size_t n);

  /// Takes the next byte if it has fully arrived by now_us.
  bool Pop(std::uint64_t now_us, std::uint8_t* byte, std::uint64_t* arrival_us);

  /// Arrival time of the next byte; false when none is in flight.
  bool NextArrival(std::uint64_t* arrival_us) const;

  std::size_t in_flight() const { return count_; }
  std::uint32_t baud() const { return baud_; }
  /// When the line is idle again (the last queued byte's arrival).
  std::uint64_t free_at_us() const { return last_arrival_us_; }
  void Clear();

 private:
  std::uint32_t baud_;
  // arrival of byte k of a back-to-back burst = burst start + ceil((k + 1) * 10 / baud) s,
  // computed from the burst start so rounding never accumulates
  std::uint64_t burst_start_us_{0};
  std::uint64_t burst_bytes_{0};
  std::uint64_t last_arrival_us_{0};
  std::array<std::uint8_t, kCapacity> bytes_{};
  std::array<std::uint64_t, kCapacity> arrival_us_{};
  std::size_t head_{0};
  std::size_t count_{0};
};

/// Both directions of the host <-> firmware link at one baud rate.
struct VirtualUart {
  explicit VirtualUart(std::uint32_t baud = 115200) : to_device(baud), to_host(baud) {}
  SerialLine to_device;
  SerialLine to_host;
};

}  // namespace mexi::fw
