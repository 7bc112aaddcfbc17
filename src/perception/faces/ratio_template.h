#pragma once
// Sinha's ratio template (reconstruction, docs/perception.md): 14 x 16 cells, 16 regions,
// 23 relations "mean(bright) > threshold * mean(dark)" in four weighted groups, matched on a
// grey integral image at several scales and positions.

#include <array>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/growing_image.h"
#include "perception/perception_config.h"

namespace mexi {

inline constexpr int kTemplateCols = 14;
inline constexpr int kTemplateRows = 16;
inline constexpr int kTemplateRegionCount = 16;

/// A template region in cells (x, y = top-left; image left = L).
struct TemplateRegion {
  std::string_view name;
  int x, y, w, h;
};

/// The 16 regions; index = region id.
const std::array<TemplateRegion, kTemplateRegionCount>& TemplateRegions();
/// Region id by name, -1 when unknown.
int TemplateRegionId(std::string_view name);

/// A window of the template on an image.
struct TemplateMatch {
  bool valid = false;         // a window was evaluated
  bool accepted = false;      // score >= accept_score
  double x_px = 0, y_px = 0;  // top-left, in the coordinates of the searched image
  double cell_px = 0;         // scale: pixels per template cell
  double score = 0;           // weighted fraction of satisfied relations, [0, 1]
  double margin = 0;          // tie-break: weighted mean of the clipped log ratios
  double width_px() const { return cell_px * kTemplateCols; }
  double height_px() const { return cell_px * kTemplateRows; }
};

/// Evaluates and searches the template. Holds its buffers; not thread-safe.
class RatioTemplate {
 public:
  explicit RatioTemplate(const RatioTemplateConfig& config);

  /// Integral image of a grey (8UC1) image; the image itself is not kept.
  void SetImage(const cv::Mat& grey);

  /// Score of one window on the image last set; the top-left is rounded to whole pixels and
  /// regions outside the image are clipped to it.
  TemplateMatch Evaluate(double x_px, double y_px, double cell_px) const;

  /// Best window inside `roi` (in image pixels) with widths from min_width_px up to what
  /// fits; scales grow by scale_step, positions step width / position_steps. With `within`
  /// set, only windows that have at least `min_inside` of their area inside it count.
  TemplateMatch Search(const cv::Rect& roi, double min_width_px, const cv::Rect* within = nullptr,
                       double min_inside = 0.0, double max_width_px = 1e9) const;

  const RatioTemplateConfig& config() const { return config_; }
  double total_weight() const { return total_weight_; }

 private:
  struct Relation {
    int bright, dark;
    double weight;
  };
  // region corners relative to the window's top-left at one scale, in pixels; with the
  // integral image's row step, the four corners of each region as offsets from the window's
  // top-left entry, and the extent a window needs to lie inside the image unclipped
  struct Offsets {
    std::array<int, kTemplateRegionCount> x0, y0, x1, y1;
    std::array<std::ptrdiff_t, kTemplateRegionCount> c00, c01, c10, c11;
    std::array<double, kTemplateRegionCount> area;
    int max_x1 = 0, max_y1 = 0;
  };
  Offsets MakeOffsets(double cell_px) const;
  // the window at (x, y); a window whose score cannot reach `must_reach` is dropped as soon as
  // that is certain (valid stays false), which spares most of the search's windows the rest
  TemplateMatch EvaluateAt(int x, int y, const Offsets& o, double cell_px, double must_reach = -1.0) const;
  // where Search looks: the scales (cell sizes), the grid and the `within` rule
  struct SearchSpace {
    cv::Rect roi;
    double min_cell = 0, max_cell = 0, step = 1.1;
    int steps = 1;  // grid positions per window width
    const cv::Rect* within = nullptr;
    double min_inside = 0;
    bool Fits(int x, int y, int w, int h) const;    // inside the roi and `within`
    bool Inside(int x, int y, int w, int h) const;  // `within` only
  };
  void SearchCoarse(const SearchSpace& space) const;
  TemplateMatch Refine(const SearchSpace& space) const;

  RatioTemplateConfig config_;
  std::vector<Relation> relations_;
  std::vector<double> weight_after_;  // weight of the relations after each one
  double total_weight_ = 0;
  GrowingImage integral_buffer_;
  cv::Mat integral_;                        // CV_32S, (rows + 1) x (cols + 1): a view into integral_buffer_
  mutable std::vector<TemplateMatch> top_;  // Search's best coarse windows
};

}  // namespace mexi
