// libFuzzer target: the servo calibration loader (config/servos.yaml). InputError is fine;
// a calibration it accepts must give a firmware config the firmware accepts and targets that
// stay inside each servo's limits.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "common/input_error.h"
#include "hardware/servo_calibration.h"

namespace {

void Check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "calibration_fuzz: accepted calibration breaks: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mexi::ServoCalibration c = mexi::ServoCalibration::LoadString(text, "fuzz.yaml");
    const mexi::fw::FirmwareConfig config = c.ToFirmwareConfig();
    Check(mexi::fw::ValidateConfig(config) == mexi::fw::ConfigStatus::kOk, "firmware accepts its config");
    for (std::size_t i = 0; i < mexi::kServoCount; ++i) {
      const auto& s = c.servo(i);
      const double lo_qus = s.min_us * 4 - 1, hi_qus = s.max_us * 4 + 1;  // rounding to qus
      for (const double angle : {-1e9, -3.0, -0.5, 0.0, 0.5, 3.0, 1e9, std::numeric_limits<double>::infinity()}) {
        const double q = c.TargetQusFromAngle(i, angle);
        Check(q >= lo_qus && q <= hi_qus, "TargetQusFromAngle within [min_us, max_us]");
      }
    }
  } catch (const mexi::InputError&) {
  }
  return 0;
}
