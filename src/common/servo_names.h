#pragma once
// The 15 servos of MEXI (SPEC §2). Their order is the channel order on the wire
// (Maestro channel = index) and the column order of the trace.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace mexi {

inline constexpr std::size_t kServoCount = 15;

enum class Servo : std::size_t {
  kNeckPan = 0,
  kNeckTilt,
  kNeckDraw,
  kEyeLeftPan,
  kEyeLeftTilt,
  kEyeRightPan,
  kEyeRightTilt,
  kEarLeftTurn,
  kEarLeftTilt,
  kEarRightTurn,
  kEarRightTilt,
  kMouthUpperLeft,
  kMouthUpperRight,
  kMouthLowerLeft,
  kMouthLowerRight,
};

inline constexpr std::array<std::string_view, kServoCount> kServoNames = {
    "neck_pan",       "neck_tilt",        "neck_draw",         "eye_left_pan",     "eye_left_tilt",
    "eye_right_pan",  "eye_right_tilt",   "ear_left_turn",     "ear_left_tilt",    "ear_right_turn",
    "ear_right_tilt", "mouth_upper_left", "mouth_upper_right", "mouth_lower_left", "mouth_lower_right",
};

constexpr std::size_t Index(Servo s) { return static_cast<std::size_t>(s); }
constexpr std::string_view Name(Servo s) { return kServoNames[Index(s)]; }

// the servo index for a SPEC name, or nullopt
constexpr std::optional<std::size_t> ServoIndex(std::string_view name) {
  for (std::size_t i = 0; i < kServoCount; ++i) {
    if (kServoNames[i] == name) return i;
  }
  return std::nullopt;
}

// eyebrow LED matrix: blocks per brow, left brow first (SPEC §2: at least 4)
inline constexpr std::size_t kBrowBlocks = 4;
inline constexpr std::size_t kLedBlockCount = 2 * kBrowBlocks;

}  // namespace mexi
