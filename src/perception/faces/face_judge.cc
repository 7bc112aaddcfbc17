#include "perception/faces/face_judge.h"

#include <algorithm>
#include <cmath>

namespace mexi {

FaceJudge::FaceJudge(const FaceConfig& config) : config_(config) {}

CandidateVerdict FaceJudge::Screen(const Region& r, const cv::Size& image) const {
  if (TooSmall(r, 0)) return CandidateVerdict::kTooSmall;
  if (!ShapeOk(r)) return CandidateVerdict::kBadShape;
  if (AtBorder(r, image)) return CandidateVerdict::kAtBorder;
  return CandidateVerdict::kFace;  // so far
}

bool FaceJudge::TooSmall(const Region& r, int min_width_px) const {
  const auto& cc = config_.candidate;
  return r.area_px < cc.min_area_px || r.width_px() < std::max(cc.min_width_px, min_width_px);
}

bool FaceJudge::ShapeOk(const Region& r) const {
  const auto& c = config_.candidate;
  if (r.semi_minor_px <= 0) return false;
  const double aspect = static_cast<double>(r.height_px()) / r.width_px();
  return r.semi_major_px / r.semi_minor_px <= c.max_axis_ratio && r.fill() >= c.min_fill && aspect >= c.min_aspect &&
         aspect <= c.max_aspect;
}

bool FaceJudge::TouchesEdge(const Region& r, const cv::Size& image) const {
  const int m = config_.candidate.border_margin_px;
  return m > 0 && (r.x_min < m || r.y_min < m || r.x_max > image.width - 1 - m || r.y_max > image.height - 1 - m);
}

// a region cut by the image edge is part of a face at best: its shape, template match and width
// say little, and the face's centre may lie outside the image; but a close-up's face fills the
// view, and its skin (hair, neck) meets the edges
bool FaceJudge::AtBorder(const Region& r, const cv::Size& image) const {
  return TouchesEdge(r, image) && !CloseUp(r, image);
}

// a close-up is framed on its face: the region is tall and its centre lies in the middle third
bool FaceJudge::CloseUp(const Region& r, const cv::Size& image) const {
  const double share = config_.candidate.border_exempt_height;
  return share > 0 && r.height_px() >= share * image.height &&
         std::abs(r.cx_px - 0.5 * image.width) <= image.width / 6.0;
}

cv::Rect FaceJudge::GrownBox(const Region& r, double slack, const cv::Size& image) {
  const int gx = static_cast<int>(slack * r.width_px() + 0.5);
  const int gy = static_cast<int>(slack * r.height_px() + 0.5);
  return cv::Rect(r.x_min - gx, r.y_min - gy, r.width_px() + 2 * gx, r.height_px() + 2 * gy) &
         cv::Rect(0, 0, image.width, image.height);
}

double FaceJudge::DepthM(double skin_width_px, double window_px, double focal_px) const {
  switch (config_.distance_from) {
    case DistanceSource::kWindow: return DistanceM(window_px, focal_px);
    case DistanceSource::kSkin: return DistanceFromSkinM(skin_width_px, focal_px);
    case DistanceSource::kSkinWithinWindow:
      // the skin region spans a face board but not a face joined to a neighbour or cut by a
      // hairline: the window bounds it by the shares it spans of faces of any proportions
      return std::clamp(DistanceFromSkinM(skin_width_px, focal_px),
                        DistanceM(window_px, focal_px, config_.window_fraction_min),
                        DistanceM(window_px, focal_px, config_.window_fraction_max));
  }
  return 0.0;
}

double FaceJudge::OffAxisRange(double depth_m, double u_px, double v_px, const cv::Size& size, double focal_px) {
  const double tx = (u_px - 0.5 * (size.width - 1)) / focal_px;
  const double ty = (v_px - 0.5 * (size.height - 1)) / focal_px;
  return depth_m * (1 + tx * tx) * std::sqrt(1 + ty * ty);
}

double FaceJudge::FarthestWindowPx(const Region& r, const cv::Size& image, double focal_px) const {
  // skin_within_window searches the windows `window` does: only the distance differs
  if (config_.distance_from == DistanceSource::kSkin) return 0.0;
  const double on_axis_px = WindowPx(config_.max_distance_m, focal_px);
  return config_.off_axis_correction ? on_axis_px * OffAxisRange(1.0, r.cx_px, r.cy_px, image, focal_px) : on_axis_px;
}

void FaceJudge::Judge(const Region& r, const cv::Size& image, double focal_px, FaceCandidate* c) const {
  if (c->match.valid) {
    c->distance_m = DepthM(r.width_px(), c->match.width_px(), focal_px);
    if (config_.off_axis_correction) {
      c->distance_m = OffAxisRange(c->distance_m, c->match.x_px + 0.5 * c->match.width_px(),
                                   c->match.y_px + 0.5 * c->match.height_px(), image, focal_px);
    }
  }
  const bool face = c->match.accepted && c->distance_m <= config_.max_distance_m;
  const bool unverified = c->verifier_score && !c->match.accepted;  // the template took it
  c->verdict = face         ? CandidateVerdict::kFace
               : unverified ? CandidateVerdict::kUnverified
                            : CandidateVerdict::kRejected;
  c->strength = face ? config_.strength.Strength(c->distance_m) : 0.0;
}

void FaceJudge::DropDuplicates(std::vector<FaceCandidate>* candidates) {
  DropOverlappingFaces(candidates);
  DropPartsOfBiggerFaces(candidates);
}

// overlapping faces are one face: keep the better score; then at most max_faces
void FaceJudge::DropOverlappingFaces(std::vector<FaceCandidate>* candidates) {
  std::vector<int>& faces = faces_;
  faces.clear();
  for (int i = 0; i < static_cast<int>(candidates->size()); ++i) {
    if ((*candidates)[i].verdict == CandidateVerdict::kFace) faces.push_back(i);
  }
  std::sort(faces.begin(), faces.end(), [&](int a, int b) {
    const auto& ma = (*candidates)[a].match;
    const auto& mb = (*candidates)[b].match;
    if (ma.score != mb.score) return ma.score > mb.score;
    return a < b;
  });
  int kept = 0;
  for (size_t k = 0; k < faces.size(); ++k) {
    FaceCandidate& c = (*candidates)[faces[k]];
    const cv::Rect2d box(c.match.x_px, c.match.y_px, c.match.width_px(), c.match.height_px());
    bool duplicate = false;
    for (size_t j = 0; j < k && !duplicate; ++j) {
      const FaceCandidate& o = (*candidates)[faces[j]];
      if (o.verdict != CandidateVerdict::kFace) continue;
      const cv::Rect2d ob(o.match.x_px, o.match.y_px, o.match.width_px(), o.match.height_px());
      const double overlap = (box & ob).area();
      duplicate = overlap > 0.5 * std::min(box.area(), ob.area());
    }
    if (duplicate || kept >= config_.max_faces) {
      c.verdict = duplicate ? CandidateVerdict::kDuplicate : CandidateVerdict::kOverMaxFaces;
      c.strength = 0;
    } else {
      ++kept;
    }
  }
}

// two eyes are not two faces: a face whose centre lies inside or beside (within half a width
// of) a face at least part_width_ratio as wide is a part of it
void FaceJudge::DropPartsOfBiggerFaces(std::vector<FaceCandidate>* candidates) const {
  const double ratio = config_.candidate.part_width_ratio;
  if (ratio <= 0) return;
  for (FaceCandidate& c : *candidates) {
    if (c.verdict != CandidateVerdict::kFace) continue;
    const double cx = c.match.x_px + 0.5 * c.match.width_px(), cy = c.match.y_px + 0.5 * c.match.height_px();
    for (const FaceCandidate& big : *candidates) {
      if (&big == &c || big.verdict != CandidateVerdict::kFace) continue;
      const double w = big.match.width_px(), h = big.match.height_px();
      if (w < ratio * c.match.width_px()) continue;
      const bool near = cx >= big.match.x_px - 0.5 * w && cx <= big.match.x_px + 1.5 * w &&
                        cy >= big.match.y_px - 0.5 * h && cy <= big.match.y_px + 1.5 * h;
      if (!near) continue;
      c.verdict = CandidateVerdict::kDuplicate;
      c.strength = 0;
      break;
    }
  }
}

}  // namespace mexi
