#include "hardware/maestro_session.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mexi {

static_assert(fw::kLedBlocks == kLedBlockCount, "firmware and host disagree on LED blocks");

MaestroSession::MaestroSession(const ServoCalibration& calibration, bool send_leds, bool use_multiple_targets)
    : calibration_(calibration), send_leds_(send_leds), use_multiple_targets_(use_multiple_targets) {
  std::iota(by_channel_.begin(), by_channel_.end(), std::size_t{0});
  std::sort(by_channel_.begin(), by_channel_.end(), [&](std::size_t a, std::size_t b) {
    return calibration_.servo(a).channel < calibration_.servo(b).channel;
  });
}

void MaestroSession::EncodeCommands(const ServoCommands& commands, MaestroEncoder* out) {
  for (std::size_t s = 0; s < kServoCount; ++s) {
    const std::uint16_t speed = calibration_.SpeedFromVelocity(commands.velocity_rad_s[s]);
    if (!valid_ || speed != sent_speed_[s]) {
      out->SetSpeed(static_cast<std::uint8_t>(calibration_.servo(s).channel), speed);
      sent_speed_[s] = speed;
    }
  }

  // targets: one Set Multiple Targets per run of consecutive channels
  std::size_t i = 0;
  while (i < kServoCount) {
    std::size_t j = i + 1;
    while (use_multiple_targets_ && j < kServoCount &&
           calibration_.servo(by_channel_[j]).channel == calibration_.servo(by_channel_[j - 1]).channel + 1) {
      ++j;
    }
    for (std::size_t k = i; k < j; ++k) {
      targets_[k - i] = calibration_.TargetQusFromAngle(by_channel_[k], commands.target_rad[by_channel_[k]]);
    }
    const auto first = static_cast<std::uint8_t>(calibration_.servo(by_channel_[i]).channel);
    if (j - i == 1) {
      out->SetTarget(first, targets_[0]);
    } else {
      out->SetMultipleTargets(first, std::span<const std::uint16_t>(targets_.data(), j - i));
    }
    i = j;
  }

  if (send_leds_ && (!valid_ || commands.led_level != sent_leds_)) {
    out->SetLedLevels(0, commands.led_level);
    sent_leds_ = commands.led_level;
  }
  valid_ = true;
}

void MaestroSession::EncodeQueries(MaestroEncoder* out) const {
  for (std::size_t s = 0; s < kServoCount; ++s) {
    out->GetPosition(static_cast<std::uint8_t>(calibration_.servo(s).channel));
  }
}

bool MaestroSession::RepliesPlausible(std::span<const std::uint8_t> replies) const {
  if (replies.size() != expected_reply_bytes()) return false;
  for (std::size_t s = 0; s < kServoCount; ++s) {
    const std::uint16_t qus = DecodeReply16(replies[2 * s], replies[2 * s + 1]);
    const ServoChannelCalibration& c = calibration_.servo(s);
    // the firmware's limits in qus, rounded as ToFirmwareConfig rounds them
    if (qus != 0 && (qus < std::lround(c.min_us * 4.0) || qus > std::lround(c.max_us * 4.0))) return false;
  }
  return true;
}

void MaestroSession::DecodeReplies(std::span<const std::uint8_t> replies, ServoStates* states) const {
  for (std::size_t s = 0; s < kServoCount && 2 * s + 1 < replies.size(); ++s) {
    const std::uint16_t qus = DecodeReply16(replies[2 * s], replies[2 * s + 1]);
    states->position_rad[s] = calibration_.AngleFromQus(s, qus);
    states->pulse_us[s] = qus / 4.0;
  }
}

}  // namespace mexi
