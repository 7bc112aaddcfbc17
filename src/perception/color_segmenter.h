#pragma once
// Colour segmentation in the paper's two phases (docs/perception.md):
//   1. region growing: each row's pixels of one colour class become runs (regions of height 1);
//   2. region merging: runs of the same class that touch across rows are joined by union-find
//      (the lower index becomes the parent, paths compressed in one final pass).
// Moments up to second order are summed per run in O(1); each region becomes an ellipse.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/perception_config.h"

namespace mexi {

/// Colour class table: BGR quantised to 6 bits a channel -> class id (0 = none).
class ColorLut {
 public:
  static constexpr int kBits = 6;
  static constexpr int kLevels = 1 << kBits;

  ColorLut() = default;
  /// Builds the table from the classes (class id = index + 1, first match wins).
  explicit ColorLut(const std::vector<ColorClassConfig>& classes);

  std::uint8_t Classify(std::uint8_t b, std::uint8_t g, std::uint8_t r) const {
    constexpr int kShift = 8 - kBits;
    return table_[((b >> kShift) << (2 * kBits)) | ((g >> kShift) << kBits) | (r >> kShift)];
  }
  const std::uint8_t* table() const { return table_.data(); }

  /// True if the exact colour (not its bin) passes every rule.
  static bool Matches(const ColorClassConfig& cls, double b, double g, double r);

 private:
  std::vector<std::uint8_t> table_ = std::vector<std::uint8_t>(kLevels * kLevels * kLevels, 0);
};

/// A run: pixels x0..x1 (inclusive) of one class on row y.
struct Run {
  std::int32_t x0, x1, y;
  std::int32_t parent;  // run index; parents have lower indices
  std::uint8_t color;
};

/// A segmented region with its moments and ellipse. Pixel centres at integer coordinates.
struct Region {
  int color = 0;  // class id (1-based)
  int area_px = 0;
  int x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // inclusive bounding box
  double cx_px = 0, cy_px = 0;                     // centroid
  double mu20 = 0, mu02 = 0, mu11 = 0;             // central second moments / area (px^2)
  double semi_major_px = 0, semi_minor_px = 0;     // ellipse half-axes (exact for filled ellipses)
  double angle_rad = 0;                            // major axis from +x towards +y (image y down), in (-pi/2, pi/2]

  int width_px() const { return x_max - x_min + 1; }
  int height_px() const { return y_max - y_min + 1; }
  double fill() const { return static_cast<double>(area_px) / (width_px() * height_px()); }
  /// semi-minor / semi-major, 1 for a disc.
  double roundness() const { return semi_major_px > 0 ? semi_minor_px / semi_major_px : 1.0; }
  /// radius of the disc of the same area.
  double equivalent_radius_px() const;
  cv::Rect box() const { return {x_min, y_min, width_px(), height_px()}; }
};

/// Segments BGR (8UC3) frames; buffers are kept and reused from frame to frame.
class ColorSegmenter {
 public:
  ColorSegmenter(const ColorLut* lut, const SegmentationConfig& config);

  /// Segments one frame; regions() then holds regions >= min_area_px, largest first.
  void Segment(const cv::Mat& bgr);

  const std::vector<Region>& regions() const { return regions_; }
  const std::vector<Run>& runs() const { return runs_; }

  /// Class image of the last call is not kept; this makes one (tests, overlays).
  cv::Mat ClassImage(const cv::Mat& bgr) const;

 private:
  void EncodeRuns(const cv::Mat& bgr);
  void ConnectRuns();
  void ExtractRegions();

  struct Sums {
    std::int64_t m00, m10, m01, m20, m02, m11;
    int x_min, y_min, x_max, y_max;
    int color;
  };

  const ColorLut* lut_;
  SegmentationConfig config_;
  int rows_ = 0;
  std::vector<Run> runs_;
  std::vector<std::int32_t> row_start_;  // first run of each row; row_start_[rows] = runs
  std::vector<std::int32_t> region_of_root_;
  std::vector<Sums> sums_;
  std::vector<Region> regions_;
};

/// Ellipse and centroid from raw moment sums (m00 > 0); used by the segmenter and tests.
void FillEllipse(double m00, double m10, double m01, double m20, double m02, double m11, Region* region);

}  // namespace mexi
