#pragma once
// Hearing: two head microphones, left at +y and right at -y (head frame: +x forward, +z up).
// Per source and mic: level = loudness * (1 m / max(r, min_distance_m))^2 * shadow, where
// shadow = 1 - head_shadow * (1 - cos(angle between the mic's outward axis and the source)) / 2;
// levels of several sources add (powers). The noise percept's strength is the louder mic's
// level / full_scale (clipped to 1); its azimuth comes from the level difference in dB.

#include <array>
#include <vector>

#include "common/percept.h"
#include "perception/perception_config.h"

namespace mexi {

/// A sound source as the simulator knows it.
struct SoundSource {
  std::array<double, 3> position_m{1.0, 0.0, 0.0};  // head frame
  double loudness = 0.0;                            // level at 1 m, 0..1 nominal
  bool active = false;
};

struct SoundInput {
  std::vector<SoundSource> sources;
};

struct MicLevels {
  double left = 0.0;
  double right = 0.0;
};

/// Levels of both mics.
MicLevels ComputeMicLevels(const SoundInput& input, const MicPositions& mics, const SoundConfig& config);

/// Level difference in dB that a source straight to the left (1 m away) gives; the azimuth
/// scale. Positive.
double IldAt90DegDb(const MicPositions& mics, const SoundConfig& config);

/// The noise percept from mic levels; false (and `out` untouched) when too quiet.
/// Azimuth = asin(clamp(ILD_dB / IldAt90DegDb)), > 0 when the left mic is louder.
bool MakeNoisePercept(const MicLevels& levels, const MicPositions& mics, const SoundConfig& config, Percept* out);

}  // namespace mexi
