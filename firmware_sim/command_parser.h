#pragma once
// Byte-by-byte parser of the Maestro compact (and Pololu) protocol plus the LED extension.
// A fixed-size state machine: every byte is consumed in O(1), nothing allocates, and any
// byte sequence leads back to a state that accepts the next command byte.

#include <array>
#include <cstdint>

#include "firmware_sim/protocol.h"

namespace mexi::fw {

enum class CommandType : std::uint8_t {
  kNone,
  kSetTarget,
  kSetMultipleTargets,
  kSetSpeed,
  kSetAcceleration,
  kGetPosition,
  kGetMovingState,
  kGetErrors,
  kGoHome,
  kSetLedLevels,
};

/// One complete, validated command. values[i] belongs to channel (or LED block) first + i.
struct Command {
  CommandType type{CommandType::kNone};
  std::uint8_t first{0};  // channel or LED block
  std::uint8_t count{0};  // number of values
  std::array<std::uint16_t, kMaxChannels> values{};
};

/// What one byte did.
struct ParseResult {
  bool command_ready{false};    // command() holds a complete command
  std::uint16_t error_bits{0};  // Maestro error bits this byte raised (kErrSerialProtocol)
};

class CommandParser {
 public:
  /// channel_count: channels that exist; device_number: for the Pololu protocol form.
  explicit CommandParser(std::uint8_t channel_count = kMaxChannels, std::uint8_t device_number = kDefaultDeviceNumber);

  /// Consumes one byte.
  ParseResult Feed(std::uint8_t byte);

  /// The last completed command (valid right after Feed returned command_ready).
  const Command& command() const { return command_; }

  /// Forgets a partial packet.
  void Reset();

  enum class State : std::uint8_t {
    kIdle,           // waiting for a command byte
    kPololuDevice,   // after 0xAA: device number (or a command byte: 0xAA was baud detection)
    kPololuCommand,  // after 0xAA, device: command byte with MSB cleared
    kData,           // collecting the data bytes of cmd_
    kSkip,           // after an error or a packet for another device: drop data bytes
  };
  State state() const { return state_; }

 private:
  ParseResult StartCommand(std::uint8_t cmd);
  ParseResult DataByte(std::uint8_t byte);
  ParseResult Fail();
  ParseResult Complete();

  std::uint8_t channel_count_;
  std::uint8_t device_number_;
  State state_{State::kIdle};
  std::uint8_t cmd_{0};
  std::uint8_t received_{0};  // data bytes of the current packet so far
  std::uint8_t expected_{0};  // data bytes the packet needs (known after its header)
  std::uint8_t lo_{0};        // pending low 7 bits of a 14-bit value
  Command command_{};
};

}  // namespace mexi::fw
