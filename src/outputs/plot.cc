#include "outputs/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

#include "outputs/image_file.h"

namespace mexi {

namespace {
constexpr int kWidth = 1200, kPanelHeight = 150, kLeft = 70, kRight = 230, kTop = 60, kGap = 28;

void Text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, cv::Scalar c = {30, 30, 30}) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}
// the panel's y range: as given, or the data's (a flat line gets +-0.5, no data 0..1)
std::pair<double, double> PanelRange(const Trace& trace, const PlotPanel& panel) {
  if (panel.y_min != panel.y_max) return {panel.y_min, panel.y_max};
  double lo = 1e300, hi = -1e300;
  for (const auto& s : panel.series) {
    if (trace.ColumnIndex(s.column) < 0) continue;
    for (double v : trace.Column(s.column)) {
      if (!std::isnan(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (lo > hi) return {0.0, 1.0};
  if (hi - lo < 1e-9) return {lo - 0.5, hi + 0.5};
  return {lo, hi};
}

void DrawPanel(const Trace& trace, const PlotPanel& panel, int y0, double t_end, cv::Mat& img) {
  const auto& t = trace.Column("t");
  const int plot_w = kWidth - kLeft - kRight;
  const auto [lo, hi] = PanelRange(trace, panel);
  const auto to_px = [&](double tt, double v) {
    return cv::Point(kLeft + static_cast<int>(std::lround(tt / t_end * plot_w)),
                     y0 + kPanelHeight - static_cast<int>(std::lround((v - lo) / (hi - lo) * kPanelHeight)));
  };
  cv::rectangle(img, {kLeft, y0}, {kLeft + plot_w, y0 + kPanelHeight}, {200, 200, 200});
  if (lo < 0 && hi > 0) cv::line(img, to_px(0, 0), to_px(t_end, 0), {215, 215, 215});
  Text(img, panel.title, {kLeft, y0 - 6}, 0.5);
  Text(img, fmt::format("{:.3g}", hi), {8, y0 + 12});
  Text(img, fmt::format("{:.3g}", lo), {8, y0 + kPanelHeight});
  int legend_y = y0 + 14;
  for (const auto& s : panel.series) {
    if (trace.ColumnIndex(s.column) < 0) continue;
    const auto& v = trace.Column(s.column);
    // a NaN breaks the line
    std::vector<cv::Point> line;
    const auto flush = [&] {
      if (line.size() > 1) cv::polylines(img, line, false, s.color_bgr, 2, cv::LINE_AA);
      line.clear();
    };
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (std::isnan(v[i])) {
        flush();
        continue;
      }
      line.push_back(to_px(t[i], std::clamp(v[i], lo, hi)));
    }
    flush();
    cv::line(img, {kLeft + plot_w + 12, legend_y - 4}, {kLeft + plot_w + 32, legend_y - 4}, s.color_bgr, 2);
    Text(img, s.label.empty() ? s.column : s.label, {kLeft + plot_w + 38, legend_y});
    legend_y += 16;
  }
}

}  // namespace

bool WritePlot(const Trace& trace, const std::vector<PlotPanel>& panels, const std::string& title,
               const std::string& path) {
  const int height = kTop + static_cast<int>(panels.size()) * (kPanelHeight + kGap) + 30;
  cv::Mat img(height, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  Text(img, title, {kLeft, 25}, 0.6);
  const auto& t = trace.Column("t");
  const double t_end = t.empty() ? 1.0 : std::max(t.back(), 1e-3);
  const int plot_w = kWidth - kLeft - kRight;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    DrawPanel(trace, panels[p], kTop + static_cast<int>(p) * (kPanelHeight + kGap), t_end, img);
  }
  // time axis
  const int axis_y = kTop + static_cast<int>(panels.size()) * (kPanelHeight + kGap) - kGap + 18;
  for (int i = 0; i <= 10; ++i) {
    const double tt = t_end * i / 10.0;
    Text(img, fmt::format("{:.0f}", tt), {kLeft + static_cast<int>(i * plot_w / 10.0) - 6, axis_y});
  }
  Text(img, "simulated time (s)", {kLeft + plot_w / 2 - 60, axis_y + 18});
  WriteImageFile(path, img);
  return true;
}

}  // namespace mexi
