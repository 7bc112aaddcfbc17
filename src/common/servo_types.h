#pragma once
// Plain data that crosses tower boundaries: what the Behavior System commands and what
// the servo bus reports back. Angles follow docs/model.md (joint angle in rad, 0 = home).

#include <array>
#include <cstdint>

#include "common/servo_names.h"

namespace mexi {

// brightness of one eyebrow LED block, 0 = off, 255 = full; index: left brow 0..3
// (inner to outer), right brow 4..7 (inner to outer)
using LedLevels = std::array<std::uint8_t, kLedBlockCount>;

struct ServoCommands {
  std::array<double, kServoCount> target_rad{};      // nominal value r[s]
  std::array<double, kServoCount> velocity_rad_s{};  // speed to reach it at; 0 = unlimited
  LedLevels led_level{};
};

struct ServoStates {
  std::array<double, kServoCount> position_rad{};  // as measured (sim) or reported (Get Position)
  std::array<double, kServoCount> pulse_us{};      // the firmware's current pulse width
  LedLevels led_level{};
};

}  // namespace mexi
