#include "firmware_sim/command_parser.h"

namespace mexi::fw {

namespace {

// data bytes after the command byte; 0xFF: depends on the count byte
constexpr std::uint8_t kVariable = 0xFF;

// returns false for bytes that are no command of ours
bool DataLength(std::uint8_t cmd, CommandType* type, std::uint8_t* length) {
  switch (cmd) {
    case kCmdSetTarget:
      *type = CommandType::kSetTarget;
      *length = 3;
      return true;
    case kCmdSetSpeed:
      *type = CommandType::kSetSpeed;
      *length = 3;
      return true;
    case kCmdSetAcceleration:
      *type = CommandType::kSetAcceleration;
      *length = 3;
      return true;
    case kCmdGetPosition:
      *type = CommandType::kGetPosition;
      *length = 1;
      return true;
    case kCmdGetMovingState:
      *type = CommandType::kGetMovingState;
      *length = 0;
      return true;
    case kCmdSetMultipleTargets:
      *type = CommandType::kSetMultipleTargets;
      *length = kVariable;
      return true;
    case kCmdGetErrors:
      *type = CommandType::kGetErrors;
      *length = 0;
      return true;
    case kCmdGoHome:
      *type = CommandType::kGoHome;
      *length = 0;
      return true;
    case kCmdSetLedLevels:
      *type = CommandType::kSetLedLevels;
      *length = kVariable;
      return true;
    default: return false;
  }
}

}  // namespace

CommandParser::CommandParser(std::uint8_t channel_count, std::uint8_t device_number)
    : channel_count_(channel_count > kMaxChannels ? static_cast<std::uint8_t>(kMaxChannels) : channel_count),
      device_number_(device_number) {}

void CommandParser::Reset() {
  state_ = State::kIdle;
  received_ = 0;
  expected_ = 0;
}

ParseResult CommandParser::Fail() {
  state_ = State::kSkip;
  return ParseResult{false, kErrSerialProtocol};
}

ParseResult CommandParser::Complete() {
  state_ = State::kIdle;
  return ParseResult{true, 0};
}

ParseResult CommandParser::StartCommand(std::uint8_t cmd) {
  CommandType type{};
  std::uint8_t length = 0;
  if (!DataLength(cmd, &type, &length)) return Fail();
  cmd_ = cmd;
  received_ = 0;
  expected_ = length;
  command_.type = type;
  command_.first = 0;
  command_.count = 0;
  if (length == 0) return Complete();
  state_ = State::kData;
  return ParseResult{};
}

ParseResult CommandParser::Feed(std::uint8_t byte) {
  const bool is_command = (byte & 0x80) != 0;
  switch (state_) {
    case State::kIdle:
    case State::kSkip:
      if (!is_command) {
        // a stray data byte is an error once; the rest of a broken packet is dropped quietly
        if (state_ == State::kSkip) return ParseResult{};
        return Fail();
      }
      if (byte == kPololuStart) {
        state_ = State::kPololuDevice;
        return ParseResult{};
      }
      return StartCommand(byte);

    case State::kPololuDevice:
      if (is_command) {
        // 0xAA alone was the baud-detection byte: take this as a compact command
        if (byte == kPololuStart) return ParseResult{};
        return StartCommand(byte);
      }
      if (byte != device_number_) {
        // a packet for another device on a chained line
        state_ = State::kSkip;
        return ParseResult{};
      }
      state_ = State::kPololuCommand;
      return ParseResult{};

    case State::kPololuCommand:
      if (is_command) {
        // the Pololu form needs the command with MSB cleared: this packet is broken
        ParseResult r = StartCommand(byte);
        r.error_bits |= kErrSerialProtocol;
        return r;
      }
      return StartCommand(static_cast<std::uint8_t>(byte | 0x80));

    case State::kData:
      if (is_command) {
        // a new command interrupted an unfinished packet: too few data bytes
        if (byte == kPololuStart) {
          state_ = State::kPololuDevice;
          return ParseResult{false, kErrSerialProtocol};
        }
        ParseResult r = StartCommand(byte);
        r.error_bits |= kErrSerialProtocol;
        return r;
      }
      return DataByte(byte);
  }
  // unreachable; keeps every path returning
  Reset();
  return ParseResult{};
}

ParseResult CommandParser::DataByte(std::uint8_t byte) {
  const std::uint8_t index = received_++;
  switch (cmd_) {
    case kCmdSetTarget:
    case kCmdSetSpeed:
    case kCmdSetAcceleration:
      if (index == 0) {
        if (byte >= channel_count_) return Fail();
        command_.first = byte;
        command_.count = 1;
      } else if (index == 1) {
        lo_ = byte;
      } else {
        command_.values[0] = Join7(lo_, byte);
        return Complete();
      }
      return ParseResult{};

    case kCmdGetPosition:
      if (byte >= channel_count_) return Fail();
      command_.first = byte;
      command_.count = 1;
      return Complete();

    case kCmdSetMultipleTargets:
      if (index == 0) {
        if (byte == 0 || byte > channel_count_) return Fail();
        command_.count = byte;
        expected_ = static_cast<std::uint8_t>(2 + 2 * byte);
      } else if (index == 1) {
        if (byte >= channel_count_ || byte + command_.count > channel_count_) return Fail();
        command_.first = byte;
      } else if ((index & 1) == 0) {
        lo_ = byte;
      } else {
        command_.values[(index - 2) / 2] = Join7(lo_, byte);
        if (received_ == expected_) return Complete();
      }
      return ParseResult{};

    case kCmdSetLedLevels:
      if (index == 0) {
        if (byte == 0 || byte > kLedBlocks) return Fail();
        command_.count = byte;
        expected_ = static_cast<std::uint8_t>(2 + byte);
      } else if (index == 1) {
        if (byte >= kLedBlocks || byte + command_.count > kLedBlocks) return Fail();
        command_.first = byte;
      } else {
        command_.values[index - 2] = LedLevelFromWire(byte);
        if (received_ == expected_) return Complete();
      }
      return ParseResult{};

    default: return Fail();
  }
}

}  // namespace mexi::fw
