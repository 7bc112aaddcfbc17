#include "perception/faces/ratio_template.h"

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
  weight_after_.assign(relations_.size(), 0.0);
  for (std::size_t k = relations_.size(); k-- > 1;) weight_after_[k - 1] = weight_after_[k] + relations_[k].weight;
}

void RatioTemplate::SetImage(const cv::Mat& grey) {
  CV_Assert(grey.type() == CV_8UC1);
  integral_ = integral_buffer_.Resize(cv::Size(grey.cols + 1, grey.rows + 1), CV_32S);
  cv::integral(grey, integral_, CV_32S);
}

RatioTemplate::Offsets RatioTemplate::MakeOffsets(double cell_px) const {
  Offsets o;
  const auto step = static_cast<std::ptrdiff_t>(integral_.step1());
  for (int i = 0; i < kTemplateRegionCount; ++i) {
    const auto& r = kRegions[i];
    o.x0[i] = static_cast<int>(std::lround(r.x * cell_px));
    o.y0[i] = static_cast<int>(std::lround(r.y * cell_px));
    // every region keeps at least one pixel
    o.x1[i] = std::max(o.x0[i] + 1, static_cast<int>(std::lround((r.x + r.w) * cell_px)));
    o.y1[i] = std::max(o.y0[i] + 1, static_cast<int>(std::lround((r.y + r.h) * cell_px)));
    o.c00[i] = o.y0[i] * step + o.x0[i];
    o.c01[i] = o.y0[i] * step + o.x1[i];
    o.c10[i] = o.y1[i] * step + o.x0[i];
    o.c11[i] = o.y1[i] * step + o.x1[i];
    o.area[i] = static_cast<double>((o.x1[i] - o.x0[i]) * (o.y1[i] - o.y0[i]));
    o.max_x1 = std::max(o.max_x1, o.x1[i]);
    o.max_y1 = std::max(o.max_y1, o.y1[i]);
  }
  return o;
}

TemplateMatch RatioTemplate::EvaluateAt(int x, int y, const Offsets& o, double cell_px, double must_reach) const {
  const int max_x = integral_.cols - 1, max_y = integral_.rows - 1;
  const auto step = static_cast<std::ptrdiff_t>(integral_.step1());
  const int* base = integral_.ptr<int>(0);

  // region means from four integral reads each, +1 keeping ratios finite on black; computed
  // when a relation first needs them (a window dropped early reads only a few regions)
  const bool inside = x >= 0 && y >= 0 && x + o.max_x1 <= max_x && y + o.max_y1 <= max_y;
  const int* window = inside ? base + y * step + x : base;
  std::array<double, kTemplateRegionCount> means;
  unsigned known = 0;
  const auto mean = [&](int i) {
    if ((known >> i & 1u) != 0) return means[i];
    known |= 1u << i;
    if (inside) {
      // the whole window lies in the image (every search window does): no corner is clipped
      const int sum = window[o.c11[i]] - window[o.c10[i]] - window[o.c01[i]] + window[o.c00[i]];
      return means[i] = static_cast<double>(sum) / o.area[i] + 1.0;
    }
    const int x0 = std::clamp(x + o.x0[i], 0, max_x - 1);
    const int y0 = std::clamp(y + o.y0[i], 0, max_y - 1);
    const int x1 = std::clamp(x + o.x1[i], x0 + 1, max_x);
    const int y1 = std::clamp(y + o.y1[i], y0 + 1, max_y);
    const int* row0 = base + y0 * step;
    const int* row1 = base + y1 * step;
    const int sum = row1[x1] - row1[x0] - row0[x1] + row0[x0];
    return means[i] = static_cast<double>(sum) / ((x1 - x0) * (y1 - y0)) + 1.0;
  };

  // the score first: once even every remaining relation could not lift it to `must_reach`,
  // the window is out (the bound has a margin far above the sums' rounding)
  const double thr = config_.ratio_threshold;
  const double reach = must_reach * total_weight_ - 1e-9;
  double satisfied = 0;
  for (std::size_t k = 0; k < relations_.size(); ++k) {
    const Relation& rel = relations_[k];
    if (mean(rel.bright) > thr * mean(rel.dark)) satisfied += rel.weight;
    if (satisfied + weight_after_[k] < reach) return TemplateMatch{};
  }
  // margin: a cheap monotone stand-in for the log ratio, clipped
  double margin = 0;
  for (const auto& rel : relations_) {
    const double a = mean(rel.bright), b = mean(rel.dark);
    margin += rel.weight * std::clamp((a - b) / (a + b), -0.25, 0.25);
  }
  TemplateMatch m;
  m.valid = true;
  m.x_px = x;
  m.y_px = y;
  m.cell_px = cell_px;
  m.score = total_weight_ > 0 ? satisfied / total_weight_ : 0.0;
  m.margin = total_weight_ > 0 ? margin / total_weight_ : 0.0;
  m.accepted = m.score >= config_.accept_score;
  return m;
}

TemplateMatch RatioTemplate::Evaluate(double x_px, double y_px, double cell_px) const {
  if (integral_.empty() || integral_.cols < 2 || integral_.rows < 2) return TemplateMatch{};
  return EvaluateAt(static_cast<int>(std::lround(x_px)), static_cast<int>(std::lround(y_px)), MakeOffsets(cell_px),
                    cell_px);
}

namespace {

// higher score wins; at equal score the stronger contrast
bool Better(const TemplateMatch& m, const TemplateMatch& b) {
  return !b.valid || m.score > b.score + 1e-12 || (m.score > b.score - 1e-12 && m.margin > b.margin + 1e-9);
}

}  // namespace

bool RatioTemplate::SearchSpace::Fits(int x, int y, int w, int h) const {
  return x >= roi.x && y >= roi.y && x + w <= roi.x + roi.width && y + h <= roi.y + roi.height && Inside(x, y, w, h);
}

bool RatioTemplate::SearchSpace::Inside(int x, int y, int w, int h) const {
  return within == nullptr || (cv::Rect(x, y, w, h) & *within).area() >= min_inside * w * h;
}

TemplateMatch RatioTemplate::Search(const cv::Rect& roi_in, double min_width_px, const cv::Rect* within,
                                    double min_inside, double max_width_px) const {
  if (integral_.empty()) return {};
  SearchSpace space;
  space.roi = roi_in & cv::Rect(0, 0, integral_.cols - 1, integral_.rows - 1);
  if (space.roi.width <= 0 || space.roi.height <= 0) return {};
  space.max_cell = std::min({static_cast<double>(space.roi.width) / kTemplateCols,
                             static_cast<double>(space.roi.height) / kTemplateRows, max_width_px / kTemplateCols});
  // at least the largest window that fits
  space.min_cell = std::min(std::max(config_.min_cell_px, min_width_px / kTemplateCols), space.max_cell);
  space.step = std::max(1.01, config_.scale_step);
  space.steps = std::max(1, config_.position_steps);
  space.within = within;
  space.min_inside = min_inside;

  SearchCoarse(space);
  if (top_.empty()) return {};
  return config_.refine_top <= 0 ? top_.front() : Refine(space);
}

// every scale from min_cell up by `step` (the largest window that fits is always among them),
// positions a grid step apart; keeps the refine_top best windows in top_, best first
void RatioTemplate::SearchCoarse(const SearchSpace& space) const {
  const int top_n = std::max(1, config_.refine_top);
  std::vector<TemplateMatch>& top = top_;
  top.clear();
  top.reserve(top_n + 1);
  const cv::Rect& roi = space.roi;
  double cell = space.min_cell;
  for (bool last = false; !last; cell = std::min(cell * space.step, space.max_cell)) {
    last = cell >= space.max_cell - 1e-9;
    const Offsets o = MakeOffsets(cell);
    const int w = static_cast<int>(std::lround(cell * kTemplateCols));
    const int h = static_cast<int>(std::lround(cell * kTemplateRows));
    const double dp = std::max(1.0, cell * kTemplateCols / space.steps);
    const int x_end = roi.x + roi.width - w;
    const int y_end = roi.y + roi.height - h;
    for (double yf = roi.y; yf <= y_end + 1e-9; yf += dp) {
      for (double xf = roi.x; xf <= x_end + 1e-9; xf += dp) {
        const int x = static_cast<int>(xf), y = static_cast<int>(yf);
        if (!space.Inside(x, y, w, h)) continue;
        // a full list takes only windows that beat its last: its score less 1e-12 at least
        const bool full = static_cast<int>(top.size()) == top_n;
        const TemplateMatch m = EvaluateAt(x, y, o, cell, full ? top.back().score - 1e-12 : -1.0);
        if (!m.valid || (full && !Better(m, top.back()))) continue;
        top.insert(std::find_if(top.begin(), top.end(), [&](const TemplateMatch& t) { return Better(m, t); }), m);
        if (static_cast<int>(top.size()) > top_n) top.pop_back();
      }
    }
  }
}

// around each coarse window: every 1 px within half a grid step, at half scale steps
TemplateMatch RatioTemplate::Refine(const SearchSpace& space) const {
  TemplateMatch best = top_.front();
  const double half = std::sqrt(space.step);
  for (const TemplateMatch& c : top_) {
    const int r = static_cast<int>(std::ceil(0.5 * std::max(1.0, c.cell_px * kTemplateCols / space.steps)));
    for (double s : {1.0 / half, 1.0, half}) {
      const double rc = c.cell_px * s;
      if (rc < space.min_cell - 1e-9 || rc > space.max_cell + 1e-9) continue;
      const Offsets o = MakeOffsets(rc);
      const int w = static_cast<int>(std::lround(rc * kTemplateCols));
      const int h = static_cast<int>(std::lround(rc * kTemplateRows));
      // keep the window's centre where the coarse one had it
      const int cx = static_cast<int>(std::lround(c.x_px + 0.5 * (c.width_px() - rc * kTemplateCols)));
      const int cy = static_cast<int>(std::lround(c.y_px + 0.5 * (c.height_px() - rc * kTemplateRows)));
      for (int y = cy - r; y <= cy + r; ++y) {
        for (int x = cx - r; x <= cx + r; ++x) {
          if (!space.Fits(x, y, w, h)) continue;
          const TemplateMatch m = EvaluateAt(x, y, o, rc, best.score - 1e-12);
          if (m.valid && Better(m, best)) best = m;
        }
      }
    }
  }
  return best;
}

}  // namespace mexi
