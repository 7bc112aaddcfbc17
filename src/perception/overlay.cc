#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <opencv2/imgproc.hpp>

#include "perception/perception.h"

namespace mexi {

namespace {

void DrawLabel(cv::Mat& bgr, const char* text, cv::Point at, double font, const cv::Scalar& color) {
  // a dark outline keeps the text readable on any background
  cv::putText(bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, font, color, 1, cv::LINE_AA);
}

cv::Scalar PerceptColor(PerceptType type) {
  switch (type) {
    case PerceptType::kFace: return {0, 255, 0};
    case PerceptType::kToy: return {255, 0, 255};
    case PerceptType::kTux: return {255, 255, 0};
    case PerceptType::kNoise: return {255, 255, 255};
  }
  return {255, 255, 255};
}

}  // namespace

std::vector<PerceptLabel> PlacePerceptLabels(const cv::Size& size, const std::vector<Percept>& percepts) {
  // the font of a label: the image's, smaller where the text would be much wider than its box
  // (a collage of small faces), but not below what stays legible
  constexpr double kLeastFont = 0.35, kWidthPerBox = 2.0;  // the twin's eye images keep 0.35-0.4
  const double image_font = std::max(kLeastFont, size.height / 600.0);
  std::vector<PerceptLabel> labels;
  char text[96];
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    const Percept& p = percepts[i];
    if (p.box_w <= 0 || p.box_h <= 0) continue;
    if (p.track_id >= 0) {
      std::snprintf(text, sizeof(text), "%s #%d %.2f %.2fm", std::string(Name(p.type)).c_str(), p.track_id, p.strength,
                    p.distance_m);
    } else {
      std::snprintf(text, sizeof(text), "%s %.2f %.2fm", std::string(Name(p.type)).c_str(), p.strength, p.distance_m);
    }
    int baseline = 0;
    const cv::Size at_one = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 1.0, 3, &baseline);
    const double font = std::clamp(kWidthPerBox * p.box_w / std::max(1, at_one.width), kLeastFont, image_font);
    const cv::Size text_px = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 3, &baseline);
    const int w = text_px.width, h = text_px.height + baseline;
    const int x = std::clamp(p.box_x, 0, std::max(0, size.width - w));
    const auto free = [&](const cv::Rect& r) {
      for (const PerceptLabel& l : labels) {
        if ((l.box & r).area() > 0) return false;
      }
      return true;
    };
    const cv::Rect above(x, p.box_y - 4 - h, w, h), below(x, p.box_y + p.box_h + 4, w, h);
    const bool above_fits = above.y >= 0;
    const bool below_fits = below.y + h <= size.height;
    cv::Rect box = above_fits ? above : below;
    if ((!above_fits || !free(above)) && below_fits && free(below)) box = below;
    labels.push_back({text, font, box, baseline, i});
  }
  return labels;
}

void DrawPercepts(cv::Mat& bgr, const std::vector<Percept>& percepts) {
  if (bgr.empty()) return;
  for (const PerceptLabel& l : PlacePerceptLabels(bgr.size(), percepts)) {
    const Percept& p = percepts[l.percept];
    const cv::Scalar color = PerceptColor(p.type);
    cv::rectangle(bgr, cv::Rect(p.box_x, p.box_y, p.box_w, p.box_h), color, p.missed_ticks > 0 ? 1 : 2, cv::LINE_8);
    DrawLabel(bgr, l.text.c_str(), cv::Point(l.box.x, l.box.y + l.box.height - l.baseline_px), l.font, color);
  }
}

void DrawOverlay(cv::Mat& bgr, const EyeResult& r, OverlayDetail detail) {
  if (bgr.empty()) return;
  if (detail == OverlayDetail::kPercepts) {
    DrawPercepts(bgr, r.percepts);
    return;
  }
  const double font = std::max(0.3, bgr.rows / 600.0);
  const int thin = 1;

  // regions as their ellipses
  for (const Region& g : r.regions) {
    const cv::Scalar color =
        g.color < static_cast<int>(r.class_colors.size()) ? r.class_colors[g.color] : cv::Scalar(128, 128, 128);
    const cv::Size axes(std::max(1, static_cast<int>(std::lround(g.semi_major_px))),
                        std::max(1, static_cast<int>(std::lround(g.semi_minor_px))));
    cv::ellipse(bgr, cv::Point(static_cast<int>(std::lround(g.cx_px)), static_cast<int>(std::lround(g.cy_px))), axes,
                g.angle_rad * 180.0 / std::numbers::pi, 0, 360, color, thin, cv::LINE_AA);
  }

  // face candidates and the template's best window
  char text[64];
  for (const FaceCandidate& c : r.face_candidates) {
    if (c.verdict == CandidateVerdict::kTooSmall) continue;
    const bool shape_rejected = c.verdict == CandidateVerdict::kBadShape || c.verdict == CandidateVerdict::kAtBorder;
    cv::rectangle(bgr, c.region_box, shape_rejected ? cv::Scalar(160, 160, 160) : cv::Scalar(0, 140, 255), thin);
    if (!c.match.valid) continue;
    const cv::Rect win(static_cast<int>(std::lround(c.match.x_px)), static_cast<int>(std::lround(c.match.y_px)),
                       static_cast<int>(std::lround(c.match.width_px())),
                       static_cast<int>(std::lround(c.match.height_px())));
    const bool face = c.verdict == CandidateVerdict::kFace;
    cv::rectangle(bgr, win, face ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255), face ? 2 : thin);
    std::snprintf(text, sizeof(text), "%.2f", c.match.score);
    cv::putText(bgr, text, cv::Point(win.x, win.y + win.height + static_cast<int>(12 * font)), cv::FONT_HERSHEY_SIMPLEX,
                font, face ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
  }
  for (const auto& t : r.toys) cv::rectangle(bgr, t.box, cv::Scalar(255, 0, 255), 2);
  for (const auto& t : r.tuxes) cv::rectangle(bgr, t.box, cv::Scalar(255, 255, 0), 2);

  // percept strengths, top-left
  int baseline = 0;
  const int line_px = cv::getTextSize("Ag", cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).height + baseline + 3;
  int y = line_px;
  for (const Percept& p : r.percepts) {
    std::snprintf(text, sizeof(text), "%s %.2f %.2fm", std::string(Name(p.type)).c_str(), p.strength, p.distance_m);
    // dark outline keeps the text readable on any background
    cv::putText(bgr, text, cv::Point(2, y), cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    cv::putText(bgr, text, cv::Point(2, y), cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    y += line_px;
  }
}

}  // namespace mexi
