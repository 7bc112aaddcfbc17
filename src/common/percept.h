#pragma once
// A percept: what Perception hands to the Behavior System and the Emotion Engine (SPEC §4).

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

namespace mexi {

enum class PerceptType : std::uint8_t { kFace, kToy, kTux, kNoise };
inline constexpr int kPerceptTypeCount = 4;

constexpr std::string_view Name(PerceptType t) {
  switch (t) {
    case PerceptType::kFace: return "face";
    case PerceptType::kToy: return "toy";
    case PerceptType::kTux: return "tux";
    case PerceptType::kNoise: return "noise";
  }
  return "?";
}

enum class Eye : std::int8_t { kNone = -1, kLeft = 0, kRight = 1, kBoth = 2 };

struct Percept {
  PerceptType type = PerceptType::kFace;
  double strength = 0.0;  // [0, 1], 1 = as important as it gets
  // image box in pixels of the eye image it was found in (x, y = top-left)
  int box_x = 0, box_y = 0, box_w = 0, box_h = 0;
  double image_x_px = 0.0, image_y_px = 0.0;  // centre in the image
  // head-relative direction: azimuth > 0 to the head's left, elevation > 0 up (rad)
  double azimuth_rad = 0.0, elevation_rad = 0.0;
  double distance_m = std::numeric_limits<double>::quiet_NaN();  // NaN where unknown
  Eye eye = Eye::kNone;
  int track_id = -1;     // the track this percept is (docs/perception.md#tracks); -1: untracked
  int missed_ticks = 0;  // ticks since the track's last detection (0: detected this tick)
};

// all percepts of one tick; reused from tick to tick (clear() keeps capacity)
struct PerceptFrame {
  double t_s = 0.0;
  std::vector<Percept> percepts;

  // the strongest percept of a type, or nullptr
  const Percept* Strongest(PerceptType type) const {
    const Percept* best = nullptr;
    for (const auto& p : percepts) {
      if (p.type == type && (best == nullptr || p.strength > best->strength)) best = &p;
    }
    return best;
  }
};

}  // namespace mexi
