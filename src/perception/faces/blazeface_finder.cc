#include "perception/faces/blazeface_finder.h"

#include <algorithm>

#include "common/input_error.h"

namespace mexi {

BlazeFaceFinder::BlazeFaceFinder(const FaceConfig& config)
    : judge_(config), detector_(config.blazeface_model, config.blazeface_min_score) {
  if (!detector_.loaded()) {
    throw InputError(config.blazeface_model, 0, "face.detector is blazeface: " + detector_.error());
  }
}

void BlazeFaceFinder::Find(const cv::Mat& bgr, const std::vector<Region>& /*regions*/, int /*skin_id*/, double focal_px,
                           std::vector<FaceCandidate>* candidates) {
  candidates->clear();
  for (const BlazeFaceDetection& d : detector_.Detect(bgr)) {
    candidates->push_back(FaceOf(d, bgr.size(), focal_px, static_cast<int>(candidates->size())));
  }
}

FaceCandidate BlazeFaceFinder::FaceOf(const BlazeFaceDetection& d, const cv::Size& image, double focal_px,
                                      int boxes_before) const {
  FaceCandidate c;
  c.region_box = cv::Rect(d.box) & cv::Rect(0, 0, image.width, image.height);
  c.search_roi = c.region_box;
  c.match.valid = c.match.accepted = true;
  c.match.score = d.score;
  c.match.x_px = d.box.x;
  c.match.y_px = d.box.y;
  c.match.cell_px = d.box.width / kTemplateCols;
  const FaceConfig& f = judge_.config();
  c.distance_m = judge_.DistanceM(std::max(1.0, d.box.width), focal_px, f.blazeface_box_fraction);
  const bool face = c.distance_m <= f.max_distance_m && boxes_before < f.max_faces;
  c.verdict = face ? CandidateVerdict::kFace : CandidateVerdict::kRejected;
  c.strength = face ? f.strength.Strength(c.distance_m) : 0.0;
  return c;
}

}  // namespace mexi
