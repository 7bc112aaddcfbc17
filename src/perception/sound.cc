#include "perception/sound.h"

#include <algorithm>
#include <cmath>

namespace mexi {

namespace {

double MicLevel(const SoundSource& s, const std::array<double, 3>& mic, double outward_y, const SoundConfig& c) {
  const double dx = s.position_m[0] - mic[0];
  const double dy = s.position_m[1] - mic[1];
  const double dz = s.position_m[2] - mic[2];
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double rr = std::max(r, c.min_distance_m);
  // cosine between the mic's outward axis (+-y) and the direction to the source
  const double cos_angle = r > 0 ? outward_y * dy / r : 1.0;
  const double shadow = 1.0 - c.head_shadow * 0.5 * (1.0 - cos_angle);
  return s.loudness * shadow / (rr * rr);
}

}  // namespace

MicLevels ComputeMicLevels(const SoundInput& input, const MicPositions& mics, const SoundConfig& config) {
  MicLevels m;
  for (const auto& s : input.sources) {
    if (!s.active || s.loudness <= 0) continue;
    m.left += MicLevel(s, mics.left_m, 1.0, config);
    m.right += MicLevel(s, mics.right_m, -1.0, config);
  }
  return m;
}

double IldAt90DegDb(const MicPositions& mics, const SoundConfig& config) {
  // one source straight to the left (no SoundInput: this runs every tick and allocates nothing)
  const SoundSource side{{0.0, 1.0, 0.0}, 1.0, true};
  const double left = MicLevel(side, mics.left_m, 1.0, config);
  const double right = MicLevel(side, mics.right_m, -1.0, config);
  const double ild = 10.0 * std::log10(left / std::max(right, 1e-12));
  return std::max(ild, 1e-3);
}

bool MakeNoisePercept(const MicLevels& levels, const MicPositions& mics, const SoundConfig& config, Percept* out) {
  const double loudest = std::max(levels.left, levels.right);
  const double strength = std::clamp(loudest / config.full_scale, 0.0, 1.0);
  if (strength < config.min_strength || loudest <= 0) return false;
  const double ild_db = 10.0 * std::log10(std::max(levels.left, 1e-12) / std::max(levels.right, 1e-12));
  Percept p;
  p.type = PerceptType::kNoise;
  p.strength = strength;
  p.azimuth_rad = std::asin(std::clamp(ild_db / IldAt90DegDb(mics, config), -1.0, 1.0));
  p.elevation_rad = 0.0;
  p.eye = Eye::kNone;
  *out = p;
  return true;
}

}  // namespace mexi
