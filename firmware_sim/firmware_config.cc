#include "firmware_sim/firmware_config.h"

namespace mexi::fw {

ConfigStatus ValidateConfig(const FirmwareConfig& config) {
  if (config.channel_count == 0 || config.channel_count > kMaxChannels) {
    return ConfigStatus::kBadChannelCount;
  }
  for (std::size_t ch = 0; ch < config.channel_count; ++ch) {
    const ChannelConfig& c = config.channels[ch];
    if (c.min_qus == 0 || c.min_qus > c.home_qus || c.home_qus > c.max_qus || c.max_qus > kMaxTargetQus) {
      return ConfigStatus::kBadChannelRange;
    }
  }
  if (config.coupled_limit_count > kMaxCoupledLimits) return ConfigStatus::kBadCoupledLimit;
  for (std::size_t i = 0; i < config.coupled_limit_count; ++i) {
    const CoupledLimit& l = config.coupled_limits[i];
    const bool signs_ok = (l.sign_a == 1 || l.sign_a == -1) && (l.sign_b == 1 || l.sign_b == -1);
    if (l.ch_a >= config.channel_count || l.ch_b >= config.channel_count || l.ch_a == l.ch_b || !signs_ok) {
      return ConfigStatus::kBadCoupledLimit;
    }
  }
  if (config.device_number > 0x7F) return ConfigStatus::kBadDeviceNumber;
  return ConfigStatus::kOk;
}

const char* ToString(ConfigStatus status) {
  switch (status) {
    case ConfigStatus::kOk: return "ok";
    case ConfigStatus::kBadChannelCount: return "channel_count must be 1..24";
    case ConfigStatus::kBadChannelRange: return "a channel needs 0 < min <= home <= max <= 16383 qus";
    case ConfigStatus::kBadCoupledLimit:
      return "a coupled limit names a bad channel, the same channel twice, or a sign not +-1";
    case ConfigStatus::kBadDeviceNumber: return "device_number must be 0..127";
  }
  return "unknown";
}

}  // namespace mexi::fw
