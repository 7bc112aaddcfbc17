#pragma once
// What the sim and serial backends say on the wire: ServoCommands become Set Speed
// (when changed), Set (Multiple) Targets (every Write: it also feeds the watchdog) and
// LED levels (when changed); Get Position queries bring the positions back.

#include <array>
#include <cstdint>
#include <span>

#include "common/servo_types.h"
#include "hardware/maestro_protocol.h"
#include "hardware/servo_calibration.h"

namespace mexi {

class MaestroSession {
 public:
  MaestroSession(const ServoCalibration& calibration, bool send_leds, bool use_multiple_targets);

  /// Appends the bytes for one Write.
  void EncodeCommands(const ServoCommands& commands, MaestroEncoder* out);
  /// Appends one Get Position per servo (SPEC order); expected_reply_bytes() come back.
  void EncodeQueries(MaestroEncoder* out) const;
  static constexpr std::size_t expected_reply_bytes() { return 2 * kServoCount; }
  /// Whether replies are exactly expected_reply_bytes() and every position is 0 (off) or
  /// inside its servo's calibrated range, as the firmware (which clamps) always reports:
  /// lost, extra or shifted bytes almost always fail this.
  bool RepliesPlausible(std::span<const std::uint8_t> replies) const;
  /// Decodes expected_reply_bytes() reply bytes into positions and pulse widths.
  void DecodeReplies(std::span<const std::uint8_t> replies, ServoStates* states) const;
  /// Forget what the device has: the next Write sends every speed and LED level.
  void Invalidate() { valid_ = false; }

  const ServoCalibration& calibration() const { return calibration_; }

 private:
  const ServoCalibration& calibration_;
  bool send_leds_;
  bool use_multiple_targets_;
  bool valid_{false};
  std::array<std::uint16_t, kServoCount> sent_speed_{};
  LedLevels sent_leds_{};
  // servos sorted by channel, for Set Multiple Targets over consecutive channels
  std::array<std::size_t, kServoCount> by_channel_{};
  std::array<std::uint16_t, kServoCount> targets_{};
};

}  // namespace mexi
