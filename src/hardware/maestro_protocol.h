#pragma once
// Host-side encoder for the Maestro compact protocol and MEXI's LED extension
// (docs/protocol.md). Appends to one reusable buffer: no heap once it has grown.

#include <cstdint>
#include <span>
#include <vector>

#include "firmware_sim/protocol.h"

namespace mexi {

class MaestroEncoder {
 public:
  MaestroEncoder() { buffer_.reserve(256); }

  void Clear() { buffer_.clear(); }
  std::span<const std::uint8_t> bytes() const { return buffer_; }
  std::size_t size() const { return buffer_.size(); }

  /// 0x84 ch lo hi; target_qus 0 = off, else clamped by the firmware.
  void SetTarget(std::uint8_t channel, std::uint16_t target_qus);
  /// 0x9F n first (lo hi) x n.
  void SetMultipleTargets(std::uint8_t first_channel, std::span<const std::uint16_t> targets_qus);
  /// 0x87 ch lo hi; qus per 10 ms, 0 = unlimited.
  void SetSpeed(std::uint8_t channel, std::uint16_t speed);
  /// 0x89 ch lo hi; speed units per 80 ms, 0 = unlimited.
  void SetAcceleration(std::uint8_t channel, std::uint16_t acceleration);
  /// 0x90 ch; the reply is 2 bytes, low first.
  void GetPosition(std::uint8_t channel);
  void GetMovingState();
  void GetErrors();
  void GoHome();
  /// 0xC0 n first level7 x n (MEXI extension); levels 0..255.
  void SetLedLevels(std::uint8_t first_block, std::span<const std::uint8_t> levels);

 private:
  void Put14(std::uint16_t value);
  std::vector<std::uint8_t> buffer_;
};

/// Decodes a 2-byte reply (Get Position, Get Errors): low 8 bits first.
constexpr std::uint16_t DecodeReply16(std::uint8_t lo, std::uint8_t hi) {
  return static_cast<std::uint16_t>(lo | (hi << 8));
}

}  // namespace mexi
