#pragma once
// Plain configuration of the Action Control firmware. The host derives it from
// config/servos.yaml (hardware/servo_calibration.h); the firmware only checks it.

#include <array>
#include <cstdint>

#include "firmware_sim/protocol.h"

namespace mexi::fw {

/// Limits and home of one channel, in quarter-microseconds (6000 = 1500 us).
struct ChannelConfig {
  std::uint16_t min_qus{3968};  // Maestro default range 992..2000 us
  std::uint16_t max_qus{8000};
  std::uint16_t home_qus{6000};
};

/// sign_a * (p_a - home_a) + sign_b * (p_b - home_b) <= max_sum_qus, positions in qus.
struct CoupledLimit {
  std::uint8_t ch_a{0};
  std::int8_t sign_a{1};  // +1 or -1
  std::uint8_t ch_b{0};
  std::int8_t sign_b{1};
  std::int32_t max_sum_qus{0};
};

struct FirmwareConfig {
  std::uint8_t channel_count{0};  // channels 0..channel_count-1 answer; others are bad channels
  std::array<ChannelConfig, kMaxChannels> channels{};
  std::uint8_t coupled_limit_count{0};
  std::array<CoupledLimit, kMaxCoupledLimits> coupled_limits{};
  std::uint32_t watchdog_timeout_us{500000};  // no valid command this long -> go home; 0 = off
  std::uint16_t home_speed{10};               // qus per 10 ms while the watchdog sends servos home
  bool start_at_home{true};                   // false: channels start off (no pulses), as a Maestro
  std::uint8_t device_number{kDefaultDeviceNumber};
};

enum class ConfigStatus : std::uint8_t {
  kOk,
  kBadChannelCount,
  kBadChannelRange,  // not min <= home <= max, or max above 14 bits, or min == 0
  kBadCoupledLimit,  // channel out of range, sign not +-1, or same channel twice
  kBadDeviceNumber,
};

/// Checks a config; the firmware refuses (stays inert) when this is not kOk.
ConfigStatus ValidateConfig(const FirmwareConfig& config);

/// Short text for a status, for logs on the host.
const char* ToString(ConfigStatus status);

}  // namespace mexi::fw
