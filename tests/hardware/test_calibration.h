#pragma once

#include <string>

#include "hardware/servo_calibration.h"

namespace mexi::test {

inline std::string ServosYamlPath() { return std::string(MEXI_SOURCE_DIR) + "/config/servos.yaml"; }

inline const ServoCalibration& MexiCalibration() {
  static const ServoCalibration calibration = ServoCalibration::LoadFile(ServosYamlPath());
  return calibration;
}

}  // namespace mexi::test
