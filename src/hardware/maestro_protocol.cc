#include "hardware/maestro_protocol.h"

namespace mexi {

void MaestroEncoder::Put14(std::uint16_t value) {
  buffer_.push_back(fw::Lo7(value));
  buffer_.push_back(fw::Hi7(value));
}

void MaestroEncoder::SetTarget(std::uint8_t channel, std::uint16_t target_qus) {
  buffer_.push_back(fw::kCmdSetTarget);
  buffer_.push_back(channel & 0x7F);
  Put14(target_qus);
}

void MaestroEncoder::SetMultipleTargets(std::uint8_t first_channel, std::span<const std::uint16_t> targets_qus) {
  buffer_.push_back(fw::kCmdSetMultipleTargets);
  buffer_.push_back(static_cast<std::uint8_t>(targets_qus.size() & 0x7F));
  buffer_.push_back(first_channel & 0x7F);
  for (std::uint16_t t : targets_qus) Put14(t);
}

void MaestroEncoder::SetSpeed(std::uint8_t channel, std::uint16_t speed) {
  buffer_.push_back(fw::kCmdSetSpeed);
  buffer_.push_back(channel & 0x7F);
  Put14(speed);
}

void MaestroEncoder::SetAcceleration(std::uint8_t channel, std::uint16_t acceleration) {
  buffer_.push_back(fw::kCmdSetAcceleration);
  buffer_.push_back(channel & 0x7F);
  Put14(acceleration);
}

void MaestroEncoder::GetPosition(std::uint8_t channel) {
  buffer_.push_back(fw::kCmdGetPosition);
  buffer_.push_back(channel & 0x7F);
}

void MaestroEncoder::GetMovingState() { buffer_.push_back(fw::kCmdGetMovingState); }
void MaestroEncoder::GetErrors() { buffer_.push_back(fw::kCmdGetErrors); }
void MaestroEncoder::GoHome() { buffer_.push_back(fw::kCmdGoHome); }

void MaestroEncoder::SetLedLevels(std::uint8_t first_block, std::span<const std::uint8_t> levels) {
  buffer_.push_back(fw::kCmdSetLedLevels);
  buffer_.push_back(static_cast<std::uint8_t>(levels.size() & 0x7F));
  buffer_.push_back(first_block & 0x7F);
  for (std::uint8_t l : levels) buffer_.push_back(fw::LedLevelToWire(l));
}

}  // namespace mexi
