#include <cmath>
#include <cstdio>
#include <numbers>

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

void DrawPercepts(cv::Mat& bgr, const std::vector<Percept>& percepts) {
  if (bgr.empty()) return;
  const double font = std::max(0.35, bgr.rows / 600.0);
  char text[96];
  for (const Percept& p : percepts) {
    if (p.box_w <= 0 || p.box_h <= 0) continue;
    const cv::Scalar color = PerceptColor(p.type);
    const cv::Rect box(p.box_x, p.box_y, p.box_w, p.box_h);
    cv::rectangle(bgr, box, color, p.missed_ticks > 0 ? 1 : 2, cv::LINE_8);
    if (p.track_id >= 0) {
      std::snprintf(text, sizeof(text), "%s #%d %.2f %.2fm", std::string(Name(p.type)).c_str(), p.track_id, p.strength,
                    p.distance_m);
    } else {
      std::snprintf(text, sizeof(text), "%s %.2f %.2fm", std::string(Name(p.type)).c_str(), p.strength, p.distance_m);
    }
    const int y = box.y > 20 ? box.y - 7 : box.y + box.height + static_cast<int>(18 * font);
    DrawLabel(bgr, text, cv::Point(box.x, y), font, color);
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
