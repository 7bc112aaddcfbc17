#include "perception/color_segmenter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mexi {

namespace {

// sum of k for k = 0..n and of k^2
inline std::int64_t S1(std::int64_t n) { return n * (n + 1) / 2; }
inline std::int64_t S2(std::int64_t n) { return n * (n + 1) * (2 * n + 1) / 6; }

bool InBox(const ColorRule& rule, double c0, double c1, double c2) {
  return c0 >= rule.min[0] && c0 <= rule.max[0] && c1 >= rule.min[1] && c1 <= rule.max[1] && c2 >= rule.min[2] &&
         c2 <= rule.max[2];
}

// h in degrees, s and v in 0..1; the hue box may wrap around 360
bool HsvHolds(const ColorRule& rule, double b, double g, double r) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const double v = mx / 255.0;
  const double s = mx > 0 ? (mx - mn) / mx : 0.0;
  double h = 0;
  if (mx > mn) {
    if (mx == r) {
      h = 60.0 * (g - b) / (mx - mn);
    } else if (mx == g) {
      h = 120.0 + 60.0 * (b - r) / (mx - mn);
    } else {
      h = 240.0 + 60.0 * (r - g) / (mx - mn);
    }
    if (h < 0) h += 360.0;
  }
  const bool hue_ok =
      rule.min[0] <= rule.max[0] ? (h >= rule.min[0] && h <= rule.max[0]) : (h >= rule.min[0] || h <= rule.max[0]);
  return hue_ok && s >= rule.min[1] && s <= rule.max[1] && v >= rule.min[2] && v <= rule.max[2];
}

bool RuleHolds(const ColorRule& rule, double b, double g, double r) {
  switch (rule.space) {
    case ColorSpace::kRgb: return InBox(rule, r, g, b);
    case ColorSpace::kYCrCb: {
      const double y = 0.299 * r + 0.587 * g + 0.114 * b;
      const double cr = (r - y) * 0.713 + 128.0;
      const double cb = (b - y) * 0.564 + 128.0;
      return InBox(rule, y, cr, cb);
    }
    case ColorSpace::kRg: {
      const double sum = r + g + b;
      if (sum <= 0) return false;
      return InBox(rule, r / sum, g / sum, sum);
    }
    case ColorSpace::kHsv: return HsvHolds(rule, b, g, r);
  }
  return false;
}

}  // namespace

bool ColorLut::Matches(const ColorClassConfig& cls, double b, double g, double r) {
  if (cls.rules.empty() && cls.any_of.empty()) return false;
  const auto all_hold = [&](const std::vector<ColorRule>& rules) {
    return std::all_of(rules.begin(), rules.end(), [&](const ColorRule& rule) { return RuleHolds(rule, b, g, r); });
  };
  if (!all_hold(cls.rules)) return false;
  return cls.any_of.empty() || std::any_of(cls.any_of.begin(), cls.any_of.end(), all_hold);
}

ColorLut::ColorLut(const std::vector<ColorClassConfig>& classes) {
  // each bin is classified by its centre colour
  constexpr double kBin = 256.0 / kLevels;
  for (int bi = 0; bi < kLevels; ++bi) {
    for (int gi = 0; gi < kLevels; ++gi) {
      for (int ri = 0; ri < kLevels; ++ri) {
        const double b = (bi + 0.5) * kBin - 0.5, g = (gi + 0.5) * kBin - 0.5, r = (ri + 0.5) * kBin - 0.5;
        std::uint8_t id = 0;
        for (size_t k = 0; k < classes.size(); ++k) {
          if (Matches(classes[k], b, g, r)) {
            id = static_cast<std::uint8_t>(k + 1);
            break;
          }
        }
        table_[(bi << (2 * kBits)) | (gi << kBits) | ri] = id;
      }
    }
  }
}

double Region::equivalent_radius_px() const { return std::sqrt(area_px / std::numbers::pi); }

void FillEllipse(double m00, double m10, double m01, double m20, double m02, double m11, Region* g) {
  g->cx_px = m10 / m00;
  g->cy_px = m01 / m00;
  g->mu20 = std::max(0.0, m20 / m00 - g->cx_px * g->cx_px);
  g->mu02 = std::max(0.0, m02 / m00 - g->cy_px * g->cy_px);
  g->mu11 = m11 / m00 - g->cx_px * g->cy_px;
  const double mean = 0.5 * (g->mu20 + g->mu02);
  const double diff = 0.5 * (g->mu20 - g->mu02);
  const double root = std::sqrt(diff * diff + g->mu11 * g->mu11);
  // a filled ellipse with half-axis a has variance a^2 / 4 along it
  g->semi_major_px = 2.0 * std::sqrt(std::max(0.0, mean + root));
  g->semi_minor_px = 2.0 * std::sqrt(std::max(0.0, mean - root));
  g->angle_rad = 0.5 * std::atan2(2.0 * g->mu11, g->mu20 - g->mu02);
}

ColorSegmenter::ColorSegmenter(const ColorLut* lut, const SegmentationConfig& config) : lut_(lut), config_(config) {}

void ColorSegmenter::Segment(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  EncodeRuns(bgr);
  ConnectRuns();
  ExtractRegions();
}

void ColorSegmenter::EncodeRuns(const cv::Mat& bgr) {
  rows_ = bgr.rows;
  const int cols = bgr.cols;
  runs_.clear();
  row_start_.resize(rows_ + 1);
  const std::uint8_t* lut = lut_->table();
  constexpr int kShift = 8 - ColorLut::kBits;
  constexpr int kB = ColorLut::kBits;
  for (int y = 0; y < rows_; ++y) {
    row_start_[y] = static_cast<std::int32_t>(runs_.size());
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    int x = 0;
    std::uint8_t cur = 0;
    int start = 0;
    for (; x < cols; ++x, p += 3) {
      const std::uint8_t c = lut[((p[0] >> kShift) << (2 * kB)) | ((p[1] >> kShift) << kB) | (p[2] >> kShift)];
      if (c != cur) {
        // a run ends where the class changes; background is not stored
        if (cur != 0) {
          const auto idx = static_cast<std::int32_t>(runs_.size());
          runs_.push_back({start, x - 1, y, idx, cur});
        }
        cur = c;
        start = x;
      }
    }
    if (cur != 0) {
      const auto idx = static_cast<std::int32_t>(runs_.size());
      runs_.push_back({start, cols - 1, y, idx, cur});
    }
  }
  row_start_[rows_] = static_cast<std::int32_t>(runs_.size());
}

void ColorSegmenter::ConnectRuns() {
  // 8-connectivity also joins runs that touch only at a corner
  const int reach = config_.connectivity == 8 ? 1 : 0;
  auto find = [this](std::int32_t i) {
    while (runs_[i].parent != i) {
      runs_[i].parent = runs_[runs_[i].parent].parent;  // path halving
      i = runs_[i].parent;
    }
    return i;
  };
  for (int y = 1; y < rows_; ++y) {
    std::int32_t j = row_start_[y - 1];
    const std::int32_t j_end = row_start_[y];
    for (std::int32_t i = row_start_[y]; i < row_start_[y + 1]; ++i) {
      Run& cur = runs_[i];
      // skip previous-row runs that end left of this run; they cannot touch later runs either
      while (j < j_end && runs_[j].x1 + reach < cur.x0) ++j;
      for (std::int32_t k = j; k < j_end && runs_[k].x0 <= cur.x1 + reach; ++k) {
        if (runs_[k].color != cur.color) continue;
        const std::int32_t a = find(k), b = find(i);
        // the larger root goes under the smaller, so parents always have lower indices
        if (a < b) {
          runs_[b].parent = a;
        } else if (b < a) {
          runs_[a].parent = b;
        }
      }
    }
  }
  // parents precede children: one forward pass compresses every path
  for (auto& r : runs_) r.parent = runs_[r.parent].parent;
}

void ColorSegmenter::ExtractRegions() {
  region_of_root_.assign(runs_.size(), -1);
  sums_.clear();
  for (size_t i = 0; i < runs_.size(); ++i) {
    const Run& r = runs_[i];
    std::int32_t& reg = region_of_root_[r.parent];
    if (reg < 0) {
      reg = static_cast<std::int32_t>(sums_.size());
      sums_.push_back({0, 0, 0, 0, 0, 0, r.x0, r.y, r.x1, r.y, r.color});
    }
    Sums& s = sums_[reg];
    const std::int64_t n = r.x1 - r.x0 + 1;
    const std::int64_t y = r.y;
    const std::int64_t sx = S1(r.x1) - (r.x0 > 0 ? S1(r.x0 - 1) : 0);
    const std::int64_t sxx = S2(r.x1) - (r.x0 > 0 ? S2(r.x0 - 1) : 0);
    s.m00 += n;
    s.m10 += sx;
    s.m01 += n * y;
    s.m20 += sxx;
    s.m02 += n * y * y;
    s.m11 += y * sx;
    s.x_min = std::min(s.x_min, r.x0);
    s.x_max = std::max(s.x_max, r.x1);
    s.y_max = std::max(s.y_max, r.y);  // rows arrive in order; y_min is the first run's
  }
  regions_.clear();
  for (const Sums& s : sums_) {
    if (s.m00 < config_.min_area_px) continue;
    Region g;
    g.color = s.color;
    g.area_px = static_cast<int>(s.m00);
    g.x_min = s.x_min;
    g.y_min = s.y_min;
    g.x_max = s.x_max;
    g.y_max = s.y_max;
    FillEllipse(static_cast<double>(s.m00), static_cast<double>(s.m10), static_cast<double>(s.m01),
                static_cast<double>(s.m20), static_cast<double>(s.m02), static_cast<double>(s.m11), &g);
    regions_.push_back(g);
  }
  // largest first; ties by position so the order never depends on the sort
  std::sort(regions_.begin(), regions_.end(), [](const Region& a, const Region& b) {
    if (a.area_px != b.area_px) return a.area_px > b.area_px;
    if (a.y_min != b.y_min) return a.y_min < b.y_min;
    return a.cx_px < b.cx_px;
  });
  if (static_cast<int>(regions_.size()) > config_.max_regions) {
    regions_.resize(config_.max_regions);
  }
}

cv::Mat ColorSegmenter::ClassImage(const cv::Mat& bgr) const {
  cv::Mat out(bgr.size(), CV_8UC1);
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, p += 3) o[x] = lut_->Classify(p[0], p[1], p[2]);
  }
  return out;
}

}  // namespace mexi
