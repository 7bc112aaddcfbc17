#include "firmware_sim/virtual_uart.h"

namespace mexi::fw {

SerialLine::SerialLine(std::uint32_t baud) : baud_(baud == 0 ? 115200 : baud) {}

void SerialLine::Clear() {
  head_ = 0;
  count_ = 0;
  burst_start_us_ = 0;
  burst_bytes_ = 0;
  last_arrival_us_ = 0;
}

std::size_t SerialLine::Write(std::uint64_t now_us, const std::uint8_t* data, std::size_t n) {
  std::size_t written = 0;
  for (; written < n && count_ < kCapacity; ++written) {
    if (now_us >= last_arrival_us_) {
      // the line was idle: a new burst starts now
      burst_start_us_ = now_us;
      burst_bytes_ = 0;
    }
    ++burst_bytes_;
    const std::uint64_t bits = burst_bytes_ * kBitsPerByte * 1000000u;
    const std::uint64_t arrival = burst_start_us_ + (bits + baud_ - 1) / baud_;
    const std::size_t slot = (head_ + count_) % kCapacity;
    bytes_[slot] = data[written];
    arrival_us_[slot] = arrival;
    last_arrival_us_ = arrival;
    ++count_;
  }
  return written;
}

bool SerialLine::NextArrival(std::uint64_t* arrival_us) const {
  if (count_ == 0) return false;
  *arrival_us = arrival_us_[head_];
  return true;
}

bool SerialLine::Pop(std::uint64_t now_us, std::uint8_t* byte, std::uint64_t* arrival_us) {
  if (count_ == 0 || arrival_us_[head_] > now_us) return false;
  *byte = bytes_[head_];
  if (arrival_us != nullptr) *arrival_us = arrival_us_[head_];
  head_ = (head_ + 1) % kCapacity;
  --count_;
  return true;
}

}  // namespace mexi::fw
