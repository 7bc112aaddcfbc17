#include "perception/ratio_template.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace mexi {

namespace {

// cells as x, y, w, h on the 14 x 16 grid (forehead top to chin, cheek edge to cheek edge)
constexpr std::array<TemplateRegion, kTemplateRegionCount> kRegions{{
    {"L_forehead", 2, 0, 4, 3},
    {"M_forehead", 6, 0, 2, 3},
    {"R_forehead", 8, 0, 4, 3},
    {"L_temple", 0, 4, 2, 3},
    {"L_eye", 2, 4, 4, 2},
    {"nose_bridge", 6, 4, 2, 3},
    {"R_eye", 8, 4, 4, 2},
    {"R_temple", 12, 4, 2, 3},
    {"L_cheek", 1, 7, 4, 3},
    {"nose_tip", 6, 7, 2, 3},
    {"R_cheek", 9, 7, 4, 3},
    {"upper_lip", 5, 10, 4, 1},
    {"L_jaw", 1, 10, 3, 3},
    {"mouth", 4, 11, 6, 2},
    {"R_jaw", 10, 10, 3, 3},
    {"chin", 5, 13, 4, 2},
}};

}  // namespace

const std::array<TemplateRegion, kTemplateRegionCount>& TemplateRegions() { return kRegions; }

int TemplateRegionId(std::string_view name) {
  for (int i = 0; i < kTemplateRegionCount; ++i) {
    if (kRegions[i].name == name) return i;
  }
  return -1;
}

RatioTemplate::RatioTemplate(const RatioTemplateConfig& config) : config_(config) {
  if (config_.relations.empty()) config_.relations = DefaultTemplateRelations();
  for (const auto& r : config_.relations) {
    const int group = std::clamp(r.group, 1, 4);
    const double w = config_.group_weights[group - 1];
    relations_.push_back({TemplateRegionId(r.bright), TemplateRegionId(r.dark), w});
    total_weight_ += w;
  }
  log_threshold_ = std::log(config_.ratio_threshold);
}

void RatioTemplate::SetImage(const cv::Mat& grey) {
  CV_Assert(grey.type() == CV_8UC1);
  cv::integral(grey, integral_, CV_32S);
}

TemplateMatch RatioTemplate::Evaluate(double x_px, double y_px, double cell_px) const {
  TemplateMatch m;
  if (integral_.empty()) return m;
  const int max_x = integral_.cols - 1, max_y = integral_.rows - 1;

  // region means from four integral reads each; +1 keeps ratios finite on black
  std::array<double, kTemplateRegionCount> mean{};
  for (int i = 0; i < kTemplateRegionCount; ++i) {
    const auto& r = kRegions[i];
    const int x0 = std::clamp(static_cast<int>(std::lround(x_px + r.x * cell_px)), 0, max_x);
    const int y0 = std::clamp(static_cast<int>(std::lround(y_px + r.y * cell_px)), 0, max_y);
    const int x1 = std::clamp(static_cast<int>(std::lround(x_px + (r.x + r.w) * cell_px)),
                              x0 + 1, max_x);
    const int y1 = std::clamp(static_cast<int>(std::lround(y_px + (r.y + r.h) * cell_px)),
                              y0 + 1, max_y);
    const int* row0 = integral_.ptr<int>(y0);
    const int* row1 = integral_.ptr<int>(y1);
    const double sum = static_cast<double>(row1[x1]) - row1[x0] - row0[x1] + row0[x0];
    const double area = static_cast<double>(std::max(1, (x1 - x0) * (y1 - y0)));
    mean[i] = sum / area + 1.0;
  }

  double satisfied = 0, margin = 0;
  for (const auto& rel : relations_) {
    const double log_ratio = std::log(mean[rel.bright] / mean[rel.dark]);
    if (log_ratio > log_threshold_) satisfied += rel.weight;
    margin += rel.weight * std::clamp(log_ratio, -0.5, 0.5);
  }
  m.valid = true;
  m.x_px = x_px;
  m.y_px = y_px;
  m.cell_px = cell_px;
  m.score = total_weight_ > 0 ? satisfied / total_weight_ : 0.0;
  m.margin = total_weight_ > 0 ? margin / total_weight_ : 0.0;
  m.accepted = m.score >= config_.accept_score;
  return m;
}

TemplateMatch RatioTemplate::Search(const cv::Rect& roi_in, double min_width_px) const {
  TemplateMatch best;
  if (integral_.empty()) return best;
  const cv::Rect roi = roi_in & cv::Rect(0, 0, integral_.cols - 1, integral_.rows - 1);
  if (roi.width <= 0 || roi.height <= 0) return best;

  const double max_cell = std::min(static_cast<double>(roi.width) / kTemplateCols,
                                   static_cast<double>(roi.height) / kTemplateRows);
  double cell = std::max(config_.min_cell_px, min_width_px / kTemplateCols);
  if (cell > max_cell) cell = max_cell;  // at least the largest window that fits
  const double step = std::max(1.01, config_.scale_step);
  const int steps = std::max(1, config_.position_steps);

  for (; cell <= max_cell + 1e-9; cell *= step) {
    const double w = cell * kTemplateCols, h = cell * kTemplateRows;
    const double dp = std::max(1.0, w / steps);
    for (double y = roi.y; y + h <= roi.y + roi.height + 1e-9; y += dp) {
      for (double x = roi.x; x + w <= roi.x + roi.width + 1e-9; x += dp) {
        const TemplateMatch m = Evaluate(x, y, cell);
        // higher score wins; at equal score the stronger contrast
        if (!best.valid || m.score > best.score + 1e-12 ||
            (m.score > best.score - 1e-12 && m.margin > best.margin)) {
          best = m;
        }
      }
    }
  }
  return best;
}

}  // namespace mexi
