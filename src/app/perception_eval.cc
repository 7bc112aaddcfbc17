#include "app/perception_eval.h"

#include <algorithm>
#include <cmath>

namespace mexi {

double DetectionCounts::median_distance_rel_error() const {
  if (distance_rel_errors.empty()) return 0.0;
  std::vector<double> v = distance_rel_errors;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

namespace {
bool Contains(const EyeTruth& t, const cv::Point2d& p) {
  return p.x >= t.box_x0_px && p.x <= t.box_x1_px && p.y >= t.box_y0_px && p.y <= t.box_y1_px;
}
cv::Point2d Centre(const cv::Rect& r) { return {r.x + 0.5 * r.width, r.y + 0.5 * r.height}; }
}  // namespace

void ScoreFaces(const std::vector<BuiltActor>& actors, const std::vector<ActorTruth>& truth, int eye,
                cv::Size image_size, const std::vector<ImageDetection>& detections, const FaceScoreConfig& config,
                DetectionCounts* counts) {
  for (std::size_t a = 0; a < actors.size(); ++a) {
    if (actors[a].type != ActorType::kFace) continue;
    const EyeTruth& t = truth[a].eye[eye];
    const bool in_view = t.visible && t.box_x0_px >= 0 && t.box_y0_px >= 0 && t.box_x1_px < image_size.width &&
                         t.box_y1_px < image_size.height;
    const double d = truth[a].distance_m;
    if (!in_view || d < config.min_distance_m || d > config.max_distance_m) continue;
    ++counts->expected;
    const bool haar_sized = t.box_x1_px - t.box_x0_px >= config.haar_min_size_px;
    counts->expected_visible_to_haar += haar_sized ? 1 : 0;
    const auto hit = std::find_if(detections.begin(), detections.end(),
                                  [&](const ImageDetection& det) { return Contains(t, Centre(det.box)); });
    if (hit == detections.end()) continue;
    ++counts->hits;
    counts->hits_visible_to_haar += haar_sized ? 1 : 0;
    if (hit->distance_m > 0) counts->distance_rel_errors.push_back(std::abs(hit->distance_m - d) / d);
  }
  for (const auto& det : detections) {
    ++counts->detections;
    for (std::size_t a = 0; a < actors.size(); ++a) {
      if (actors[a].type == ActorType::kFace && truth[a].eye[eye].visible && Contains(truth[a].eye[eye], Centre(det.box))) {
        ++counts->correct;
        break;
      }
    }
  }
}

std::vector<ImageDetection> FaceDetections(const std::vector<Percept>& percepts) {
  std::vector<ImageDetection> out;
  for (const auto& p : percepts) {
    if (p.type != PerceptType::kFace) continue;
    out.push_back({cv::Rect(p.box_x, p.box_y, p.box_w, p.box_h), std::isnan(p.distance_m) ? -1.0 : p.distance_m});
  }
  return out;
}

}  // namespace mexi
