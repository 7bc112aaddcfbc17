#pragma once
// The toy (two touching near-round balls of the two toy colours) and Tux (a black body around
// or beside a white belly, plus yellow beak/feet), from the segmenter's regions.

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/perception_config.h"

namespace mexi {

/// A detected object in one eye image.
struct ObjectDetection {
  cv::Rect box;                 // union of its regions' boxes
  double cx_px = 0, cy_px = 0;  // image position
  double size_px = 0;           // ball radius (toy) or body height (tux)
  double distance_m = 0;
  double strength = 0;
  double confidence = 0;  // [0, 1], how well the parts fit the model
  // indices of the parts in the region list (a fixed array: a detection allocates nothing);
  // Tux's yellow parts beyond the array are counted in `confidence` but not listed
  static constexpr int kMaxParts = 8;
  std::array<int, kMaxParts> regions{};
  int region_count = 0;
  void AddRegion(int index) {
    if (region_count < kMaxParts) regions[region_count++] = index;
  }
};

/// The detectors' working lists, kept from frame to frame so that a frame allocates nothing.
struct ObjectDetectorScratch {
  struct Pair {
    int a, b;
    double confidence;
  };
  std::vector<Pair> pairs;
  std::vector<std::uint8_t> used;  // per region
  std::vector<int> yellow;
};

/// Toys: pairs (toy_a, toy_b) that are both round, of similar size and touching. Each region
/// is used once, best pairs first. `out` is refilled.
void DetectToys(const std::vector<Region>& regions, int toy_a_id, int toy_b_id, const ToyConfig& config,
                double focal_px, ObjectDetectorScratch* scratch, std::vector<ObjectDetection>* out);

/// Tux: a black region with a white region inside or beside it (its centre within the black
/// box, horizontally near the black centre) and at least one yellow region near it.
void DetectTux(const std::vector<Region>& regions, int black_id, int white_id, int yellow_id, const TuxConfig& config,
               double focal_px, ObjectDetectorScratch* scratch, std::vector<ObjectDetection>* out);

/// The same, returning the detections (for one-off use: these allocate).
std::vector<ObjectDetection> DetectToys(const std::vector<Region>& regions, int toy_a_id, int toy_b_id,
                                        const ToyConfig& config, double focal_px);
std::vector<ObjectDetection> DetectTux(const std::vector<Region>& regions, int black_id, int white_id, int yellow_id,
                                       const TuxConfig& config, double focal_px);

}  // namespace mexi
