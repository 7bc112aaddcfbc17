#pragma once
// `mexi perceive`: the perception pipeline on a photograph, a video file or a camera device
// (what hardware mode sees), each frame as one eye's image; the annotated input and
// percepts.json (one entry per frame) are written into the output folder.

#include <cstddef>
#include <string>

#include "perception/perception_config.h"

namespace mexi {

struct PerceiveSpec {
  std::string input;     // an image file, a video file, a camera device path or index
  std::string out_dir;   // made if missing
  double fovy_deg = 60;  // the camera's vertical field of view (for distances)
  int max_frames = 0;    // 0: every frame
  bool debug = false;    // overlays and percepts.json show the regions and every face candidate
};

/// The perception config for real images: the config file's (empty: the shipped one) with its
/// camera detector, or `detector` when named; `verify` puts the face verifier on the ratio
/// template's windows. @throws InputError for a bad file.
PerceptionConfig RealImageConfig(const std::string& config_path, const std::string& detector, bool verify);

/// Perceives every frame of spec.input; returns how many there were.
/// @throws InputError for an input that cannot be read or decoded.
std::size_t PerceiveMedia(const PerceiveSpec& spec, const PerceptionConfig& config);

}  // namespace mexi
