#pragma once
// The toy (two touching near-round balls of the two toy colours) and Tux (a black body around
// or beside a white belly, plus yellow beak/feet), from the segmenter's regions.

#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/perception_config.h"

namespace mexi {

/// A detected object in one eye image.
struct ObjectDetection {
  cv::Rect box;               // union of its regions' boxes
  double cx_px = 0, cy_px = 0;  // image position
  double size_px = 0;         // ball radius (toy) or body height (tux)
  double distance_m = 0;
  double strength = 0;
  double confidence = 0;      // [0, 1], how well the parts fit the model
  std::vector<int> regions;   // indices of the parts in the region list
};

/// Toys: pairs (toy_a, toy_b) that are both round, of similar size and touching. Each region
/// is used once, best pairs first.
std::vector<ObjectDetection> DetectToys(const std::vector<Region>& regions, int toy_a_id,
                                        int toy_b_id, const ToyConfig& config, double focal_px);

/// Tux: a black region with a white region inside or beside it (its centre within the black
/// box, horizontally near the black centre) and at least one yellow region near it.
std::vector<ObjectDetection> DetectTux(const std::vector<Region>& regions, int black_id,
                                       int white_id, int yellow_id, const TuxConfig& config,
                                       double focal_px);

}  // namespace mexi
