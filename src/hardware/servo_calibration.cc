#include "hardware/servo_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "common/yaml_fields.h"

namespace mexi {

namespace {

namespace y = mexi::yaml;

// Maestro targets are 14-bit qus: 0.25 .. 4095.75 us; 0 means "off"
constexpr double kMaxPulseUs = 4095.0;

std::size_t ServoName(const std::string& file, const YAML::Node& map, const char* key, std::string_view where) {
  const YAML::Node n = y::Require(file, map, key, where);
  const std::string name = y::String(file, n, key);
  const std::optional<std::size_t> index = ServoIndex(name);
  if (!index) y::Fail(file, n, fmt::format("unknown servo '{}'", name));
  return *index;
}

}  // namespace

ServoCalibration ServoCalibration::LoadFile(const std::string& path) { return LoadString(y::ReadTextFile(path), path); }

ServoCalibration ServoCalibration::LoadString(const std::string& yaml, const std::string& file) {
  const YAML::Node root = y::LoadText(yaml, file);
  y::CheckKeys(file, root, "servo calibration", {"rad_per_us", "servos", "coupled_limits"});
  const auto number = [&](const YAML::Node& map, const char* key, std::string_view where, double lo, double hi) {
    return y::NumberIn(file, y::Require(file, map, key, where), key, lo, hi);
  };

  ServoCalibration cal;
  cal.rad_per_us_ = number(root, "rad_per_us", "servo calibration", 1e-6, 1.0);

  const YAML::Node servos = y::List(file, y::Require(file, root, "servos", "servo calibration"), "servos");
  std::array<bool, kServoCount> seen{};
  std::set<int> channels;
  for (const YAML::Node& s : servos) {
    y::CheckKeys(file, s, "servo", {"name", "channel", "min_us", "max_us", "home_us", "direction"});
    const std::size_t index = ServoName(file, s, "name", "servo");
    if (seen[index]) y::Fail(file, s, fmt::format("servo '{}' is listed twice", kServoNames[index]));
    seen[index] = true;
    ServoChannelCalibration c;
    c.name = std::string(kServoNames[index]);
    const std::string where = "servo " + c.name;
    c.channel =
        static_cast<int>(y::Integer(file, y::Require(file, s, "channel", where), "channel", 0, fw::kMaxChannels - 1));
    if (!channels.insert(c.channel).second) {
      y::Fail(file, s["channel"], fmt::format("channel {} is used twice", c.channel));
    }
    c.min_us = number(s, "min_us", where, 1.0, kMaxPulseUs);
    c.max_us = number(s, "max_us", where, 1.0, kMaxPulseUs);
    c.home_us = number(s, "home_us", where, 1.0, kMaxPulseUs);
    if (!(c.min_us <= c.home_us && c.home_us <= c.max_us)) {
      y::Fail(file, s, fmt::format("servo '{}' needs 1 <= min_us <= home_us <= max_us <= {}", c.name, kMaxPulseUs));
    }
    const long long direction =
        y::Integer(file, y::Require(file, s, "direction", where), "direction", std::numeric_limits<long long>::min(),
                   std::numeric_limits<long long>::max());
    if (direction != 1 && direction != -1) y::Fail(file, s["direction"], "'direction' must be 1 or -1");
    c.direction = static_cast<int>(direction);
    cal.servos_[index] = c;
  }
  for (std::size_t i = 0; i < kServoCount; ++i) {
    if (!seen[i]) y::Fail(file, servos, fmt::format("servo '{}' is missing", kServoNames[i]));
  }

  if (const YAML::Node limits = y::Field(root, "coupled_limits"); limits.IsDefined()) {
    for (const YAML::Node& l : y::List(file, limits, "coupled_limits")) {
      y::CheckKeys(file, l, "coupled limit", {"upper", "lower", "max_lower_minus_upper_rad"});
      CoupledLimitCalibration c;
      c.upper = ServoName(file, l, "upper", "coupled limit");
      c.lower = ServoName(file, l, "lower", "coupled limit");
      if (c.upper == c.lower) y::Fail(file, l, "a coupled limit needs two different servos");
      c.max_lower_minus_upper_rad = number(l, "max_lower_minus_upper_rad", "coupled limit", -3.2, 3.2);
      cal.coupled_.push_back(c);
    }
    if (cal.coupled_.size() > fw::kMaxCoupledLimits) {
      y::Fail(file, limits, fmt::format("at most {} coupled limits", fw::kMaxCoupledLimits));
    }
  }
  return cal;
}

double ServoCalibration::PulseUsFromAngle(std::size_t servo, double angle_rad) const {
  const ServoChannelCalibration& c = servos_[servo];
  return c.home_us + c.direction * angle_rad / rad_per_us_;
}

double ServoCalibration::AngleFromPulseUs(std::size_t servo, double pulse_us) const {
  const ServoChannelCalibration& c = servos_[servo];
  return c.direction * (pulse_us - c.home_us) * rad_per_us_;
}

std::uint16_t ServoCalibration::TargetQusFromAngle(std::size_t servo, double angle_rad) const {
  const ServoChannelCalibration& c = servos_[servo];
  double us = PulseUsFromAngle(servo, std::isfinite(angle_rad) ? angle_rad : 0.0);
  us = std::clamp(us, c.min_us, c.max_us);
  return static_cast<std::uint16_t>(std::lround(us * 4.0));
}

double ServoCalibration::AngleFromQus(std::size_t servo, std::uint16_t qus) const {
  if (qus == 0) return 0.0;
  return AngleFromPulseUs(servo, qus / 4.0);
}

std::uint16_t ServoCalibration::SpeedFromVelocity(double velocity_rad_s) const {
  const double v = std::abs(velocity_rad_s);
  if (!std::isfinite(v) || v == 0.0) return 0;
  // rad/s -> us/s -> qus per 10 ms
  const double speed = v / rad_per_us_ * 4.0 * 0.01;
  return static_cast<std::uint16_t>(std::clamp(std::lround(speed), 1L, 0x3FFFL));
}

double ServoCalibration::VelocityFromSpeed(std::uint16_t speed) const { return speed / (4.0 * 0.01) * rad_per_us_; }

fw::FirmwareConfig ServoCalibration::ToFirmwareConfig(const FirmwareOptions& options) const {
  fw::FirmwareConfig config;
  int max_channel = 0;
  for (const ServoChannelCalibration& c : servos_) {
    max_channel = std::max(max_channel, c.channel);
    fw::ChannelConfig& ch = config.channels[c.channel];
    ch.min_qus = static_cast<std::uint16_t>(std::lround(c.min_us * 4.0));
    ch.max_qus = static_cast<std::uint16_t>(std::lround(c.max_us * 4.0));
    ch.home_qus = static_cast<std::uint16_t>(std::lround(c.home_us * 4.0));
  }
  config.channel_count = static_cast<std::uint8_t>(max_channel + 1);

  // lower - upper <= L with angle = dir (p - home) rad_per_us and p in qus / 4:
  // dir_l (p_l - h_l) - dir_u (p_u - h_u) <= 4 L / rad_per_us  (rounded down: stricter)
  for (const CoupledLimitCalibration& l : coupled_) {
    fw::CoupledLimit& f = config.coupled_limits[config.coupled_limit_count++];
    f.ch_a = static_cast<std::uint8_t>(servos_[l.lower].channel);
    f.sign_a = static_cast<std::int8_t>(servos_[l.lower].direction);
    f.ch_b = static_cast<std::uint8_t>(servos_[l.upper].channel);
    f.sign_b = static_cast<std::int8_t>(-servos_[l.upper].direction);
    f.max_sum_qus = static_cast<std::int32_t>(std::floor(4.0 * l.max_lower_minus_upper_rad / rad_per_us_ + 1e-9));
  }
  config.watchdog_timeout_us = static_cast<std::uint32_t>(std::lround(std::max(0.0, options.watchdog_timeout_s) * 1e6));
  config.home_speed = SpeedFromVelocity(options.home_speed_rad_s);
  config.start_at_home = options.start_at_home;
  return config;
}

}  // namespace mexi
