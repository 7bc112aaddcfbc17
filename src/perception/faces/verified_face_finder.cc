#include "perception/faces/verified_face_finder.h"

#include <utility>

namespace mexi {

VerifiedFaceFinder::VerifiedFaceFinder(std::unique_ptr<RatioTemplateFinder> finder, const FaceConfig& config)
    : finder_(std::move(finder)),
      judge_(config),
      settings_(config.verifier),
      verifier_(LoadFaceVerifierModel(config.verifier.model), config.verifier.model) {}

void VerifiedFaceFinder::Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                              std::vector<FaceCandidate>* candidates) {
  finder_->Look(bgr, regions, skin_id, focal_px, candidates);
  for (FaceCandidate& c : *candidates) {
    const Region& r = regions[c.region_index];
    if (SearchRefused(r, c.verdict)) {
      SearchRefusedRegion(bgr, r, focal_px, &c);
    } else if (Verify(bgr, settings_.min_score, settings_.relocate_min_score, &c)) {
      judge_.Judge(r, bgr.size(), focal_px, &c);  // the window may have moved
    }
  }
  judge_.DropDuplicates(candidates);
}

bool VerifiedFaceFinder::SearchRefused(const Region& r, CandidateVerdict verdict) const {
  return settings_.search_refused_min_px > 0 && r.width_px() >= settings_.search_refused_min_px &&
         (verdict == CandidateVerdict::kBadShape || verdict == CandidateVerdict::kAtBorder);
}

// a face joined by skin to its neck or a neighbour, or cut by the edge: the verifier, not the
// region's shape, tells it from clutter; where it does not, the verdict stays
void VerifiedFaceFinder::SearchRefusedRegion(const cv::Mat& bgr, const Region& r, double focal_px, FaceCandidate* c) {
  finder_->Match(bgr, r, 0.0, focal_px, c);
  const double need = settings_.search_refused_min_score;
  Verify(bgr, need, need, c);
  if (c->match.accepted && c->verifier_score) judge_.Judge(r, bgr.size(), focal_px, c);
}

bool VerifiedFaceFinder::Verify(const cv::Mat& bgr, double min_score, double relocate_min_score, FaceCandidate* c) {
  if (!c->match.accepted || c->match.width_px() < settings_.min_window_px) return false;
  const cv::Rect2d window(c->match.x_px, c->match.y_px, c->match.width_px(), c->match.height_px());
  c->verifier_score = verifier_.Score(bgr, window);
  if (*c->verifier_score >= min_score) return true;
  cv::Rect2d moved;
  const double score = settings_.relocate ? verifier_.BestNearby(bgr, window, &moved) : -1e9;
  if (score >= relocate_min_score) {
    // the window moves; match.score stays the template's score of the window it found
    c->verifier_score = score;
    c->match.x_px = moved.x;
    c->match.y_px = moved.y;
    c->match.cell_px = moved.width / kTemplateCols;
    return true;
  }
  c->match.accepted = false;
  return true;
}

}  // namespace mexi
