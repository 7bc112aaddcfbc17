#include "outputs/state_panel.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "perception/perception.h"

namespace mexi {

namespace {

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }
bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// a bar for v in [lo, 1], zero marked
void Bar(cv::Mat& panel, int x, int y, double v, double lo, const cv::Scalar& color) {
  const int w = 110, h = 10;
  cv::rectangle(panel, {x, y - h}, {x + w, y}, {80, 80, 80}, cv::FILLED);
  const int zero = x + static_cast<int>(w * (0 - lo) / (1 - lo));
  const int end = x + static_cast<int>(w * (std::clamp(v, lo, 1.0) - lo) / (1 - lo));
  cv::rectangle(panel, {std::min(zero, end), y - h}, {std::max(zero, end), y}, color, cv::FILLED);
  if (lo < 0) cv::line(panel, {zero, y - h - 2}, {zero, y + 2}, {200, 200, 200});
}

void Text(cv::Mat& panel, const std::string& s, int x, int y) {
  cv::putText(panel, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {230, 230, 230}, 1, cv::LINE_AA);
}

}  // namespace

void ReadStatePanel(const TickSignals& signals, const TickRecord& record, StatePanel* panel) {
  panel->t_s = record.t_s;
  panel->emotions.clear();
  panel->drives.clear();
  panel->behaviours.clear();
  const std::size_t n = std::min(signals.model_count(), record.model_signals.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = signals.names()[signals.model_offset() + i];
    const double v = record.model_signals[i];
    if (StartsWith(name, "emotion.")) {
      panel->emotions.push_back({name.substr(8), v});
    } else if (StartsWith(name, "drive.")) {
      panel->drives.push_back({name.substr(6), v});
    } else if (StartsWith(name, "behavior.") && EndsWith(name, ".gain")) {
      panel->behaviours.push_back({name.substr(9, name.size() - 9 - 5), v, 0.0});
    } else if (StartsWith(name, "behavior.") && EndsWith(name, ".influence") && !panel->behaviours.empty()) {
      panel->behaviours.back().influence = v;  // a behaviour's influence follows its gain
    }
  }
}

void DrawStatePanel(const StatePanel& p, int width, cv::Mat* out) {
  out->create(150, width, CV_8UC3);
  out->setTo(cv::Scalar(35, 35, 35));
  cv::Mat& panel = *out;
  Text(panel, "emotions", 10, 18);
  for (std::size_t i = 0; i < p.emotions.size(); ++i) {
    const int y = 38 + 22 * static_cast<int>(i);
    Text(panel, p.emotions[i].name, 10, y);
    Bar(panel, 80, y, p.emotions[i].value, 0.0, {60, 200, 240});
  }
  Text(panel, "drives", 215, 18);
  for (std::size_t i = 0; i < p.drives.size(); ++i) {
    const int y = 38 + 22 * static_cast<int>(i);
    Text(panel, p.drives[i].name, 215, y);
    Bar(panel, 320, y, p.drives[i].value, -1.0, {240, 160, 60});
  }
  Text(panel, "behaviours: gain | influence", 455, 18);
  for (std::size_t i = 0; i < p.behaviours.size(); ++i) {
    const StatePanel::Behaviour& b = p.behaviours[i];
    const int col = static_cast<int>(i) / 5, row = static_cast<int>(i) % 5;
    const int x = 455 + 250 * col, y = 38 + 22 * row;
    Text(panel, b.name, x, y);
    Bar(panel, x + 105, y, b.gain, 0.0, {120, 200, 120});
    cv::rectangle(panel, {x + 105, y + 1}, {x + 105 + static_cast<int>(110 * b.influence), y + 4}, {230, 120, 230},
                  cv::FILLED);
  }
}

std::vector<std::string> StatePanelLines(const StatePanel& p) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("t {:.2f} s", p.t_s));
  for (const auto& e : p.emotions) lines.push_back(fmt::format("{:<14} {:5.2f}", e.name, e.value));
  for (const auto& d : p.drives) lines.push_back(fmt::format("drive {:<8} {:+5.2f}", d.name, d.value));
  for (const auto& b : p.behaviours) {
    if (b.influence > 0.05)
      lines.push_back(fmt::format("{:<14} gain {:4.2f} infl {:4.2f}", b.name, b.gain, b.influence));
  }
  return lines;
}

void CopyEyesWithOverlay(const TickRecord& record, bool overlays, cv::Mat* left, cv::Mat* right) {
  record.left_eye.copyTo(*left);
  record.right_eye.copyTo(*right);
  if (!overlays || left->empty() || record.left_seen == nullptr) return;
  DrawOverlay(*left, *record.left_seen);
  DrawOverlay(*right, *record.right_seen);
}

}  // namespace mexi
