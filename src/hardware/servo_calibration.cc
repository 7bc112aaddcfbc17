#include "hardware/servo_calibration.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "common/input_error.h"

namespace mexi {

namespace {

// Maestro targets are 14-bit qus: 0.25 .. 4095.75 us; 0 means "off"
constexpr double kMaxPulseUs = 4095.0;

int Line(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    throw InputError(file_, Line(node), what);
  }

  YAML::Node Required(const YAML::Node& map, const char* key) const {
    const YAML::Node v = map[key];
    if (!v) Fail(map, fmt::format("missing '{}'", key));
    return v;
  }

  double Number(const YAML::Node& map, const char* key) const {
    const YAML::Node v = Required(map, key);
    double out = 0.0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, out) || !std::isfinite(out)) {
      Fail(v, fmt::format("'{}' must be a number", key));
    }
    return out;
  }

  int Integer(const YAML::Node& map, const char* key) const {
    const YAML::Node v = Required(map, key);
    int out = 0;
    if (!v.IsScalar() || !YAML::convert<int>::decode(v, out)) {
      Fail(v, fmt::format("'{}' must be an integer", key));
    }
    return out;
  }

  std::string String(const YAML::Node& map, const char* key) const {
    const YAML::Node v = Required(map, key);
    if (!v.IsScalar()) Fail(v, fmt::format("'{}' must be a string", key));
    return v.Scalar();
  }

  std::size_t ServoName(const YAML::Node& map, const char* key) const {
    const std::string name = String(map, key);
    const std::optional<std::size_t> index = ServoIndex(name);
    if (!index) Fail(map[key], fmt::format("unknown servo '{}'", name));
    return *index;
  }

 private:
  std::string file_;
};

}  // namespace

ServoCalibration ServoCalibration::LoadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the servo calibration file");
  std::stringstream text;
  text << in.rdbuf();
  return LoadString(text.str(), path);
}

ServoCalibration ServoCalibration::LoadString(const std::string& yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  const Reader r(file);
  if (!root.IsMap()) r.Fail(root, "expected a map with 'rad_per_us' and 'servos'");

  ServoCalibration cal;
  cal.rad_per_us_ = r.Number(root, "rad_per_us");
  if (cal.rad_per_us_ <= 0.0) r.Fail(root["rad_per_us"], "'rad_per_us' must be positive");

  const YAML::Node servos = r.Required(root, "servos");
  if (!servos.IsSequence()) r.Fail(servos, "'servos' must be a list");
  std::array<bool, kServoCount> seen{};
  std::set<int> channels;
  for (const YAML::Node& s : servos) {
    if (!s.IsMap()) r.Fail(s, "each servo must be a map");
    const std::size_t index = r.ServoName(s, "name");
    if (seen[index]) r.Fail(s, fmt::format("servo '{}' is listed twice", kServoNames[index]));
    seen[index] = true;
    ServoChannelCalibration c;
    c.name = std::string(kServoNames[index]);
    c.channel = r.Integer(s, "channel");
    if (c.channel < 0 || c.channel >= static_cast<int>(fw::kMaxChannels)) {
      r.Fail(s["channel"], fmt::format("channel {} is not 0..{}", c.channel, fw::kMaxChannels - 1));
    }
    if (!channels.insert(c.channel).second) {
      r.Fail(s["channel"], fmt::format("channel {} is used twice", c.channel));
    }
    c.min_us = r.Number(s, "min_us");
    c.max_us = r.Number(s, "max_us");
    c.home_us = r.Number(s, "home_us");
    if (!(c.min_us >= 1.0 && c.min_us <= c.home_us && c.home_us <= c.max_us &&
          c.max_us <= kMaxPulseUs)) {
      r.Fail(s, fmt::format("servo '{}' needs 1 <= min_us <= home_us <= max_us <= {}", c.name,
                            kMaxPulseUs));
    }
    c.direction = r.Integer(s, "direction");
    if (c.direction != 1 && c.direction != -1) r.Fail(s["direction"], "'direction' must be 1 or -1");
    cal.servos_[index] = c;
  }
  for (std::size_t i = 0; i < kServoCount; ++i) {
    if (!seen[i]) r.Fail(servos, fmt::format("servo '{}' is missing", kServoNames[i]));
  }

  if (const YAML::Node limits = root["coupled_limits"]) {
    if (!limits.IsSequence()) r.Fail(limits, "'coupled_limits' must be a list");
    for (const YAML::Node& l : limits) {
      if (!l.IsMap()) r.Fail(l, "each coupled limit must be a map");
      CoupledLimitCalibration c;
      c.upper = r.ServoName(l, "upper");
      c.lower = r.ServoName(l, "lower");
      if (c.upper == c.lower) r.Fail(l, "a coupled limit needs two different servos");
      c.max_lower_minus_upper_rad = r.Number(l, "max_lower_minus_upper_rad");
      cal.coupled_.push_back(c);
    }
    if (cal.coupled_.size() > fw::kMaxCoupledLimits) {
      r.Fail(limits, fmt::format("at most {} coupled limits", fw::kMaxCoupledLimits));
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

double ServoCalibration::VelocityFromSpeed(std::uint16_t speed) const {
  return speed / (4.0 * 0.01) * rad_per_us_;
}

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
    f.max_sum_qus =
        static_cast<std::int32_t>(std::floor(4.0 * l.max_lower_minus_upper_rad / rad_per_us_ + 1e-9));
  }
  config.watchdog_timeout_us =
      static_cast<std::uint32_t>(std::lround(std::max(0.0, options.watchdog_timeout_s) * 1e6));
  config.home_speed = SpeedFromVelocity(options.home_speed_rad_s);
  config.start_at_home = options.start_at_home;
  return config;
}

}  // namespace mexi
