#pragma once
// Shared helpers of the perception tests: colours of the default classes, paths.

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "common/percept.h"

namespace mexi::test {

// BGR colours that fall well inside the default classes
inline const cv::Scalar kToyA(50, 190, 25);    // green, the scene's first toy ball
inline const cv::Scalar kToyB(205, 25, 205);   // magenta, the second
inline const cv::Scalar kSkin(120, 160, 220);  // a light skin tone
inline const cv::Scalar kBlack(20, 20, 20);
inline const cv::Scalar kWhite(245, 245, 245);
inline const cv::Scalar kYellow(0, 220, 240);
inline const cv::Scalar kBackground(128, 128, 128);  // grey: no class

/// How many percepts of a type a frame holds.
inline int CountPercepts(const PerceptFrame& f, PerceptType t) {
  int n = 0;
  for (const auto& p : f.percepts) n += p.type == t;
  return n;
}

inline std::string SourcePath(const std::string& rel) { return std::string(MEXI_SOURCE_DIR) + "/" + rel; }

inline const char* kLfwPath = "/usr/lib/python3/dist-packages/skimage/data/lfw_subset.npy";
inline const char* kAstronautPath = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";

}  // namespace mexi::test
