#pragma once
// Per-servo calibration from config/servos.yaml: the one source of truth for angle <->
// pulse conversion on the host, the firmware's limits and home, and the model's ranges.
//
//   angle_rad = direction * (pulse_us - home_us) * rad_per_us

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/servo_names.h"
#include "firmware_sim/firmware_config.h"

namespace mexi {

/// One servo's calibration (indexed by SPEC §2 order, not by channel).
struct ServoChannelCalibration {
  std::string name;
  int channel{0};  // Maestro channel
  double min_us{1000.0};
  double max_us{2000.0};
  double home_us{1500.0};
  int direction{1};  // +1 or -1
};

/// lower_angle - upper_angle <= max_lower_minus_upper_rad (lips must not press together).
struct CoupledLimitCalibration {
  std::size_t upper{0};  // servo indices
  std::size_t lower{0};
  double max_lower_minus_upper_rad{0.0};
};

/// What the firmware does besides what servos.yaml says.
struct FirmwareOptions {
  double watchdog_timeout_s{0.5};  // 0 = off
  double home_speed_rad_s{0.5};    // how fast the watchdog sends servos home
  bool start_at_home{true};
};

class ServoCalibration {
 public:
  /// Loads a servos.yaml file. @throws InputError naming the file and line.
  static ServoCalibration LoadFile(const std::string& path);
  /// Parses YAML text; file names it in errors. @throws InputError.
  static ServoCalibration LoadString(const std::string& yaml, const std::string& file);

  double rad_per_us() const { return rad_per_us_; }
  const ServoChannelCalibration& servo(std::size_t index) const { return servos_[index]; }
  const std::vector<CoupledLimitCalibration>& coupled_limits() const { return coupled_; }

  /// Pulse width for a joint angle, not clamped.
  double PulseUsFromAngle(std::size_t servo, double angle_rad) const;
  double AngleFromPulseUs(std::size_t servo, double pulse_us) const;
  /// Set Target value for an angle: rounded to qus, clamped to [min_us, max_us].
  std::uint16_t TargetQusFromAngle(std::size_t servo, double angle_rad) const;
  /// Joint angle for a reported position in qus (0, "off", gives the home angle 0).
  double AngleFromQus(std::size_t servo, std::uint16_t qus) const;
  /// Maestro speed limit (qus per 10 ms) for a joint velocity; 0 = unlimited stays 0,
  /// any other velocity gives at least 1.
  std::uint16_t SpeedFromVelocity(double velocity_rad_s) const;
  /// Joint velocity for a Maestro speed limit (0 -> 0, meaning unlimited).
  double VelocityFromSpeed(std::uint16_t speed) const;

  /// The firmware's config: channel limits and home in qus, coupled limits in pulse space.
  fw::FirmwareConfig ToFirmwareConfig(const FirmwareOptions& options = {}) const;

 private:
  double rad_per_us_{0.002};
  std::array<ServoChannelCalibration, kServoCount> servos_{};
  std::vector<CoupledLimitCalibration> coupled_;
};

}  // namespace mexi
