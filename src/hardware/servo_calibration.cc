#include "hardware/servo_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "common/yaml_keys.h"

namespace mexi {

namespace {

namespace y = mexi::yaml;

using Channel = ServoChannelCalibration;
using Coupled = CoupledLimitCalibration;

// Maestro targets are 14-bit qus: 0.25 .. 4095.75 us; 0 means "off"
constexpr double kMaxPulseUs = 4095.0;

std::size_t ServoAt(const y::Slot& s) {
  const std::string name = y::String(s.file, s.value, s.what);
  const std::optional<std::size_t> index = ServoIndex(name);
  if (!index) y::Fail(s.file, s.value, fmt::format("unknown servo '{}'", name));
  return *index;
}

// a servo's other fields are required as "servo <name>"
YAML::Node RequireOf(const y::Slot& s, const Channel& c) { return s.Require("servo " + c.name); }

void ReadPulseUs(const y::Slot& s, const Channel& c, double* pulse_us) {
  *pulse_us = y::NumberIn(s.file, RequireOf(s, c), s.what, 1.0, kMaxPulseUs);
}

y::Key<Channel> PulseUs(std::string_view key, double Channel::*member) {
  return y::Always<Channel>(key, [member](const y::Slot& s, Channel* c) { ReadPulseUs(s, *c, &(c->*member)); });
}

void ReadHomeUs(const y::Slot& s, Channel* c) {
  ReadPulseUs(s, *c, &c->home_us);
  if (!(c->min_us <= c->home_us && c->home_us <= c->max_us)) {
    y::Fail(s.file, s.map,
            fmt::format("servo '{}' needs 1 <= min_us <= home_us <= max_us <= {}", c->name, kMaxPulseUs));
  }
}

void ReadDirection(const y::Slot& s, Channel* c) {
  const long long direction = y::Integer(s.file, RequireOf(s, *c), s.what, std::numeric_limits<long long>::min(),
                                         std::numeric_limits<long long>::max());
  if (direction != 1 && direction != -1) y::Fail(s.file, s.value, "'direction' must be 1 or -1");
  c->direction = static_cast<int>(direction);
}

// every servo once, each on a channel of its own
void ReadServos(const y::Slot& list, std::array<Channel, kServoCount>* servos) {
  std::array<bool, kServoCount> seen{};
  std::set<int> channels;
  std::size_t index = 0;
  const y::Key<Channel> keys[] = {
      y::Required<Channel>("name",
                           [&](const y::Slot& s, Channel* c) {
                             index = ServoAt(s);
                             if (seen[index]) {
                               y::Fail(s.file, s.map, fmt::format("servo '{}' is listed twice", kServoNames[index]));
                             }
                             seen[index] = true;
                             c->name = std::string(kServoNames[index]);
                           }),
      y::Always<Channel>("channel",
                         [&](const y::Slot& s, Channel* c) {
                           c->channel =
                               static_cast<int>(y::Integer(s.file, RequireOf(s, *c), s.what, 0, fw::kMaxChannels - 1));
                           if (!channels.insert(c->channel).second) {
                             y::Fail(s.file, s.value, fmt::format("channel {} is used twice", c->channel));
                           }
                         }),
      PulseUs("min_us", &Channel::min_us),
      PulseUs("max_us", &Channel::max_us),
      y::Always<Channel>("home_us", ReadHomeUs),
      y::Always<Channel>("direction", ReadDirection)};
  for (const YAML::Node& node : y::List(list.file, list.value, list.what)) {
    Channel c;
    y::Read({list.file, node, "servo"}, keys, &c);
    (*servos)[index] = c;
  }
  for (std::size_t i = 0; i < kServoCount; ++i) {
    if (!seen[i]) y::Fail(list.file, list.value, fmt::format("servo '{}' is missing", kServoNames[i]));
  }
}

void ReadCoupledLimits(const y::Slot& list, std::vector<Coupled>* coupled) {
  const y::Key<Coupled> keys[] = {
      y::Required<Coupled>("upper", [](const y::Slot& s, Coupled* l) { l->upper = ServoAt(s); }),
      y::Required<Coupled>("lower",
                           [](const y::Slot& s, Coupled* l) {
                             l->lower = ServoAt(s);
                             if (l->upper == l->lower)
                               y::Fail(s.file, s.map, "a coupled limit needs two different servos");
                           }),
      y::Required("max_lower_minus_upper_rad", &Coupled::max_lower_minus_upper_rad, -3.2, 3.2)};
  for (const YAML::Node& node : y::List(list.file, list.value, list.what)) {
    Coupled l;
    y::Read({list.file, node, "coupled limit"}, keys, &l);
    coupled->push_back(l);
  }
  if (coupled->size() > fw::kMaxCoupledLimits) {
    y::Fail(list.file, list.value, fmt::format("at most {} coupled limits", fw::kMaxCoupledLimits));
  }
}

}  // namespace

ServoCalibration ServoCalibration::LoadFile(const std::string& path) { return LoadString(y::ReadTextFile(path), path); }

ServoCalibration ServoCalibration::LoadString(const std::string& yaml, const std::string& file) {
  const YAML::Node root = y::LoadText(yaml, file);
  const y::Key<ServoCalibration> keys[] = {
      y::Required("rad_per_us", &ServoCalibration::rad_per_us_, 1e-6, 1.0),
      y::Required<ServoCalibration>("servos",
                                    [](const y::Slot& s, ServoCalibration* cal) { ReadServos(s, &cal->servos_); }),
      y::Optional<ServoCalibration>(
          "coupled_limits", [](const y::Slot& s, ServoCalibration* cal) { ReadCoupledLimits(s, &cal->coupled_); })};
  ServoCalibration cal;
  y::Read({file, root, "servo calibration"}, keys, &cal);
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
