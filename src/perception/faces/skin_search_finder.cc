#include "perception/faces/skin_search_finder.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace mexi {

SkinSearchFinder::SkinSearchFinder(const FaceConfig& config, const SkinSearchConfig& search, Style style)
    : judge_(config), search_(search), style_(style) {}

void SkinSearchFinder::Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                            std::vector<FaceCandidate>* candidates) {
  candidates->clear();
  SetImage(bgr);
  LookAtRegions(regions, skin_id, bgr.size());
  GroupSearchBoxes();
  found_in_.assign(looked_.size(), 0);
  for (const SearchGroup& g : groups_) FindInGroup(g, regions, bgr.size(), focal_px, candidates);
  // and the regions without a face; all in the regions' order, as the template's
  for (std::size_t k = 0; k < looked_.size(); ++k) {
    if (found_in_[k] == 0) candidates->push_back(looked_[k]);
  }
  std::stable_sort(candidates->begin(), candidates->end(),
                   [](const FaceCandidate& a, const FaceCandidate& b) { return a.region_index < b.region_index; });
  judge_.DropDuplicates(candidates);
}

void SkinSearchFinder::LookAtRegions(const std::vector<Region>& regions, int skin_id, const cv::Size& image) {
  looked_.clear();
  for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
    const Region& r = regions[i];
    if (r.color != skin_id) continue;
    FaceCandidate c;
    c.region_index = i;
    c.region_box = r.box();
    const bool small = judge_.TooSmall(r, search_.min_region_px);
    c.verdict = small ? CandidateVerdict::kTooSmall : CandidateVerdict::kRejected;
    if (!small) c.search_roi = FaceJudge::GrownBox(r, search_.slack, image);
    looked_.push_back(c);
  }
}

void SkinSearchFinder::GroupSearchBoxes() {
  groups_.clear();
  for (int k = 0; k < static_cast<int>(looked_.size()); ++k) {
    if (looked_[k].verdict == CandidateVerdict::kTooSmall) continue;
    groups_.push_back({looked_[k].search_roi, {k}});
  }
  for (bool merged = style_.merge_overlapping_boxes; merged;) {
    merged = false;
    for (std::size_t a = 0; a < groups_.size() && !merged; ++a) {
      for (std::size_t b = a + 1; b < groups_.size() && !merged; ++b) {
        if ((groups_[a].box & groups_[b].box).empty()) continue;
        groups_[a].box |= groups_[b].box;
        groups_[a].members.insert(groups_[a].members.end(), groups_[b].members.begin(), groups_[b].members.end());
        groups_.erase(groups_.begin() + static_cast<std::ptrdiff_t>(b));
        merged = true;
      }
    }
  }
}

void SkinSearchFinder::FindInGroup(const SearchGroup& g, const std::vector<Region>& regions, const cv::Size& image,
                                   double focal_px, std::vector<FaceCandidate>* candidates) {
  int min_face_px = std::numeric_limits<int>::max();
  for (int k : g.members) min_face_px = std::min(min_face_px, SmallestFacePx(regions[looked_[k].region_index]));
  DetectIn(g.box, min_face_px, &found_faces_, &found_scores_);
  for (std::size_t f = 0; f < found_faces_.size(); ++f) {
    for (int k : g.members) {
      const Region& r = regions[looked_[k].region_index];
      // a region that asks for bigger faces than its group was searched for takes only those
      const int smallest = SmallestFacePx(r);
      if (!Holds(r, found_faces_[f]) || (smallest > min_face_px && found_faces_[f].width < smallest)) continue;
      candidates->push_back(FaceOf(looked_[k], found_faces_[f], found_scores_[f], r, image, focal_px));
      ++found_in_[k];
    }
  }
}

int SkinSearchFinder::SmallestFacePx(const Region& r) const {
  return std::max(search_.min_face_px,
                  static_cast<int>(search_.min_face_fraction * std::min(r.width_px(), r.height_px())));
}

// a face is a region's when the region's box holds the face's centre
bool SkinSearchFinder::Holds(const Region& r, const cv::Rect& face) {
  const double cx = face.x + 0.5 * face.width, cy = face.y + 0.5 * face.height;
  return cx >= r.x_min && cx <= r.x_max + 1 && cy >= r.y_min && cy <= r.y_max + 1;
}

FaceCandidate SkinSearchFinder::FaceOf(const FaceCandidate& region, const cv::Rect& box, double score, const Region& r,
                                       const cv::Size& image, double focal_px) const {
  // the template's window on a found face's box: window_fraction of its width (the box spans a
  // face's width), centred, from the style's share of the width below the box's top
  FaceCandidate f = region;
  const double w = judge_.config().window_fraction * box.width;
  f.match.valid = f.match.accepted = true;
  f.match.score = score;
  f.match.x_px = box.x + 0.5 * (box.width - w);
  f.match.y_px = box.y + style_.window_top * box.width;
  f.match.cell_px = w / kTemplateCols;
  judge_.Judge(r, image, focal_px, &f);
  return f;
}

}  // namespace mexi
