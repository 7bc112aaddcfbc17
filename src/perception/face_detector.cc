#include "perception/face_detector.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <cstddef>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "common/input_error.h"

namespace mexi {

std::string_view Name(CandidateVerdict verdict) {
  switch (verdict) {
    case CandidateVerdict::kTooSmall: return "too_small";
    case CandidateVerdict::kBadShape: return "bad_shape";
    case CandidateVerdict::kRejected: return "rejected";
    case CandidateVerdict::kFace: return "face";
    case CandidateVerdict::kDuplicate: return "duplicate";
    case CandidateVerdict::kAtBorder: return "at_border";
    case CandidateVerdict::kOverMaxFaces: return "over_max_faces";
    case CandidateVerdict::kUnverified: return "unverified";
  }
  return "?";
}

FaceDetector::FaceDetector(const FaceConfig& config) : config_(config), template_(config.ratio_template) {
  if (config_.detector == FaceDetectorKind::kSkinHaar) {
    haar_.emplace(config_.skin_haar.cascade);
    if (!haar_->loaded())
      throw InputError(config_.skin_haar.cascade, 0, "face.skin_haar: cannot load the cascade (Debian's opencv-data)");
  } else if (config_.detector == FaceDetectorKind::kSkinHog) {
    hog_.emplace();
  } else if (!config_.verifier.model.empty()) {
    verifier_.emplace(LoadFaceVerifierModel(config_.verifier.model), config_.verifier.model);
  }
}

bool FaceDetector::ShapeOk(const Region& r) const {
  const auto& c = config_.candidate;
  if (r.semi_minor_px <= 0) return false;
  const double aspect = static_cast<double>(r.height_px()) / r.width_px();
  return r.semi_major_px / r.semi_minor_px <= c.max_axis_ratio && r.fill() >= c.min_fill && aspect >= c.min_aspect &&
         aspect <= c.max_aspect;
}

double FaceDetector::OffAxisRange(double depth_m, double u_px, double v_px, const cv::Size& size, double focal_px) {
  const double tx = (u_px - 0.5 * (size.width - 1)) / focal_px;
  const double ty = (v_px - 0.5 * (size.height - 1)) / focal_px;
  return depth_m * (1 + tx * tx) * std::sqrt(1 + ty * ty);
}

TemplateMatch FaceDetector::SearchGrey(const cv::Mat& grey, const cv::Rect& roi, double min_width_px) {
  if (config_.ratio_template.black_level_percentile <= 0) {
    template_.SetImage(grey);
  } else {
    cv::Mat& levelled = grey_.Resize(grey.size(), CV_8UC1);
    grey.copyTo(levelled);
    SubtractBlackLevel(config_.ratio_template.black_level_percentile, &levelled);
    template_.SetImage(levelled);
  }
  return template_.Search(roi, min_width_px);
}

void FaceDetector::Detect(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                          std::vector<FaceCandidate>* candidates) {
  candidates->clear();
  if (haar_ || hog_) {
    FindSkinFaces(bgr, regions, skin_id, focal_px, candidates);
  } else {
    for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
      if (regions[i].color == skin_id) candidates->push_back(LookWithTheTemplate(bgr, regions[i], i, focal_px));
    }
  }
  DropOverlappingFaces(candidates);
  DropPartsOfBiggerFaces(candidates);
}

FaceCandidate FaceDetector::LookWithTheTemplate(const cv::Mat& bgr, const Region& r, int index, double focal_px) {
  FaceCandidate c;
  c.region_index = index;
  c.region_box = r.box();
  c.verdict = Screen(r, bgr.size());
  if (c.verdict == CandidateVerdict::kFace) {
    const double min_score = TouchesEdge(r, bgr.size()) ? config_.candidate.close_up_accept_score : 0.0;
    MatchTemplate(bgr, r, min_score, focal_px, &c);
    Verify(bgr, config_.verifier.min_score, config_.verifier.relocate_min_score, &c);
    Judge(r, bgr.size(), focal_px, &c);
  } else if (SearchRefused(r, c.verdict)) {
    // a face joined by skin to its neck or a neighbour, or cut by the edge: the verifier,
    // not the region's shape, tells it from clutter; where it does not, the verdict stays
    MatchTemplate(bgr, r, 0.0, focal_px, &c);
    const double need = config_.verifier.search_refused_min_score;
    Verify(bgr, need, need, &c);
    if (c.match.accepted && c.verifier_score) Judge(r, bgr.size(), focal_px, &c);
  }
  return c;
}

CandidateVerdict FaceDetector::Screen(const Region& r, const cv::Size& image) const {
  const auto& cc = config_.candidate;
  if (r.area_px < cc.min_area_px || r.width_px() < cc.min_width_px) return CandidateVerdict::kTooSmall;
  if (!ShapeOk(r)) return CandidateVerdict::kBadShape;
  if (AtBorder(r, image)) return CandidateVerdict::kAtBorder;
  return CandidateVerdict::kFace;  // so far
}

bool FaceDetector::TouchesEdge(const Region& r, const cv::Size& image) const {
  const int m = config_.candidate.border_margin_px;
  return m > 0 && (r.x_min < m || r.y_min < m || r.x_max > image.width - 1 - m || r.y_max > image.height - 1 - m);
}

// a region cut by the image edge is part of a face at best: its shape, template match and width
// say little, and the face's centre may lie outside the image; but a close-up's face fills the
// view, and its skin (hair, neck) meets the edges
bool FaceDetector::AtBorder(const Region& r, const cv::Size& image) const {
  return TouchesEdge(r, image) && !CloseUp(r, image);
}

// a close-up is framed on its face: the region is tall and its centre lies in the middle third
bool FaceDetector::CloseUp(const Region& r, const cv::Size& image) const {
  const double share = config_.candidate.border_exempt_height;
  return share > 0 && r.height_px() >= share * image.height &&
         std::abs(r.cx_px - 0.5 * image.width) <= image.width / 6.0;
}

double FaceDetector::DepthM(double skin_width_px, double window_px, double focal_px) const {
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

double FaceDetector::FarthestWindowPx(const Region& r, const cv::Size& image, double focal_px) const {
  // skin_within_window searches the windows `window` does: only the distance differs
  if (config_.distance_from == DistanceSource::kSkin) return 0.0;
  const double on_axis_px = WindowPx(config_.max_distance_m, focal_px);
  return config_.off_axis_correction ? on_axis_px * OffAxisRange(1.0, r.cx_px, r.cy_px, image, focal_px) : on_axis_px;
}

cv::Rect FaceDetector::GrownBox(const Region& r, double slack, const cv::Size& image) {
  const int gx = static_cast<int>(slack * r.width_px() + 0.5);
  const int gy = static_cast<int>(slack * r.height_px() + 0.5);
  return cv::Rect(r.x_min - gx, r.y_min - gy, r.width_px() + 2 * gx, r.height_px() + 2 * gy) &
         cv::Rect(0, 0, image.width, image.height);
}

void FaceDetector::MatchTemplate(const cv::Mat& bgr, const Region& r, double min_score, double focal_px,
                                 FaceCandidate* c) {
  const auto& cc = config_.candidate;
  const auto& t = config_.ratio_template;
  // cut out the bbox grown by the slack; the integral image covers only that
  c->search_roi = GrownBox(r, cc.slack, bgr.size());
  // far faces are a few pixels wide: scale the cut-out up so template cells stay >= 1 px
  const double k = std::max(1.0, static_cast<double>(cc.upsample_to_px) / r.width_px());
  // a window too narrow for a face within max_distance_m is not searched: on a small face a
  // tiny window in a corner would outscore the face and then be refused as too far
  const double far_width = FarthestWindowPx(r, bgr.size(), focal_px) * k;
  const double min_width =
      std::max({t.min_window_fraction * r.width_px() * k, t.min_cell_px * kTemplateCols, far_width});
  // the region's bbox in cut-out (scaled) pixels, grown upwards by `above` of its height
  const auto inside_box = [&](double above) {
    const double up = above * r.height_px();
    return cv::Rect(static_cast<int>(std::lround((r.x_min - c->search_roi.x) * k)),
                    static_cast<int>(std::lround((r.y_min - up - c->search_roi.y) * k)),
                    static_cast<int>(std::lround(r.width_px() * k)),
                    static_cast<int>(std::lround((r.height_px() + up) * k)));
  };
  const double max_width = std::max(t.max_window_fraction * r.width_px() * k, min_width);
  // the cut-out in grey, its black level taken off, scaled: the template's image
  const auto prepare = [&](double percentile) {
    cv::Mat& grey = grey_.Resize(c->search_roi.size(), CV_8UC1);
    cv::cvtColor(bgr(c->search_roi), grey, cv::COLOR_BGR2GRAY);
    SubtractBlackLevel(percentile, &grey);
    const cv::Mat* image = &grey;
    if (k > 1.0) {
      // the size cv::resize gives for scale k (it keeps a destination of that size)
      cv::Mat& scaled = scaled_.Resize(
          cv::Size(cv::saturate_cast<int>(grey.cols * k), cv::saturate_cast<int>(grey.rows * k)), CV_8UC1);
      cv::resize(grey, scaled, cv::Size(), k, k, cv::INTER_LINEAR);
      image = &scaled;
    }
    template_.SetImage(*image);
    return image->size();
  };
  const auto search = [&](const cv::Size& image, double above, double accept_score) {
    const cv::Rect inside = inside_box(above);
    TemplateMatch m = template_.Search(cv::Rect(0, 0, image.width, image.height), min_width, &inside,
                                       cc.min_window_inside, max_width);
    m.accepted = m.score >= std::max(accept_score, min_score);
    return m;
  };
  const cv::Size image = prepare(t.black_level_percentile);
  c->match = search(image, 0.0, t.accept_score);
  const double first_look_score = c->match.score;
  // a face whose forehead lies above its skin region (hair over it, a print cropped at the
  // brows): once more with the region grown upwards, under a stricter score
  if (!c->match.accepted && t.above_fraction > 0) {
    const TemplateMatch taller = search(image, t.above_fraction, t.above_accept_score);
    if (taller.accepted) c->match = taller;
  }
  // a small face the blur has washed out, which the first look nearly took: once more with its
  // black level taken off (clutter that levelling lifts from far below is not rescued), and
  // then grown upwards as well, under the taller look's score
  if (!c->match.accepted && t.small_black_level_percentile > 0 && r.width_px() < t.small_below_px &&
      first_look_score >= t.small_first_look_score) {
    const cv::Size levelled_image = prepare(t.small_black_level_percentile);
    TemplateMatch levelled = search(levelled_image, 0.0, t.small_accept_score);
    if (!levelled.accepted && t.above_fraction > 0) {
      levelled = search(levelled_image, t.above_fraction, t.above_accept_score);
    }
    if (levelled.accepted) c->match = levelled;
  }
  c->match.x_px = c->match.x_px / k + c->search_roi.x;
  c->match.y_px = c->match.y_px / k + c->search_roi.y;
  c->match.cell_px /= k;
}

// light scattered over the whole cut-out (the scene's ambient, a camera's flare) adds to bright
// and dark alike and pulls every ratio towards 1; the darkest pixels (hair, pupils, the
// background) show how much was added
void FaceDetector::SubtractBlackLevel(double percentile, cv::Mat* grey) {
  if (percentile <= 0 || grey->empty()) return;
  std::array<int, 256> histogram{};
  for (int y = 0; y < grey->rows; ++y) {
    const std::uint8_t* row = grey->ptr<std::uint8_t>(y);
    for (int x = 0; x < grey->cols; ++x) ++histogram[row[x]];
  }
  const double below = percentile / 100.0 * grey->total();
  int level = 0;
  for (double seen = histogram[0]; level < 255 && seen <= below; seen += histogram[++level]) {
  }
  if (level == 0) return;
  for (int y = 0; y < grey->rows; ++y) {
    std::uint8_t* row = grey->ptr<std::uint8_t>(y);
    for (int x = 0; x < grey->cols; ++x) row[x] = row[x] > level ? static_cast<std::uint8_t>(row[x] - level) : 0;
  }
}

bool FaceDetector::SearchRefused(const Region& r, CandidateVerdict verdict) const {
  const auto& v = config_.verifier;
  return verifier_ && v.search_refused_min_px > 0 && r.width_px() >= v.search_refused_min_px &&
         (verdict == CandidateVerdict::kBadShape || verdict == CandidateVerdict::kAtBorder);
}

void FaceDetector::Verify(const cv::Mat& bgr, double min_score, double relocate_min_score, FaceCandidate* c) {
  if (!verifier_ || !c->match.accepted || c->match.width_px() < config_.verifier.min_window_px) return;
  const cv::Rect2d window(c->match.x_px, c->match.y_px, c->match.width_px(), c->match.height_px());
  c->verifier_score = verifier_->Score(bgr, window);
  if (*c->verifier_score >= min_score) return;
  cv::Rect2d moved;
  const double score = config_.verifier.relocate ? verifier_->BestNearby(bgr, window, &moved) : -1e9;
  if (score >= relocate_min_score) {
    // the window moves; match.score stays the template's score of the window it found
    c->verifier_score = score;
    c->match.x_px = moved.x;
    c->match.y_px = moved.y;
    c->match.cell_px = moved.width / kTemplateCols;
    return;
  }
  c->match.accepted = false;
}

const SkinSearchConfig& FaceDetector::SkinSearch() const {
  if (haar_) return config_.skin_haar;
  return config_.skin_hog;
}

int FaceDetector::SmallestFacePx(const Region& r) const {
  const SkinSearchConfig& s = SkinSearch();
  return std::max(s.min_face_px, static_cast<int>(s.min_face_fraction * std::min(r.width_px(), r.height_px())));
}

void FaceDetector::FindSkinFaces(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                                 std::vector<FaceCandidate>* candidates) {
  const SkinSearchConfig& s = SkinSearch();
  const auto& cc = config_.candidate;
  if (haar_) haar_->SetImage(bgr);
  if (hog_) hog_->SetImage(bgr);
  // one candidate per skin region, rejected until a face is found in it
  std::vector<FaceCandidate>& looked = looked_;
  looked.clear();
  for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
    const Region& r = regions[i];
    if (r.color != skin_id) continue;
    FaceCandidate c;
    c.region_index = i;
    c.region_box = r.box();
    const bool small = r.area_px < cc.min_area_px || r.width_px() < std::max(cc.min_width_px, s.min_region_px);
    c.verdict = small ? CandidateVerdict::kTooSmall : CandidateVerdict::kRejected;
    if (!small) c.search_roi = GrownBox(r, s.slack, bgr.size());
    looked.push_back(c);
  }
  GroupSearchBoxes(looked);
  found_in_.assign(looked.size(), 0);
  for (const SearchGroup& g : groups_) {
    int min_face_px = std::numeric_limits<int>::max();
    for (int k : g.members) min_face_px = std::min(min_face_px, SmallestFacePx(regions[looked[k].region_index]));
    if (haar_) {
      haar_->DetectIn(g.box, min_face_px, config_.skin_haar.min_neighbours, &found_faces_, &haar_detections_);
      found_scores_.assign(haar_detections_.begin(), haar_detections_.end());
    } else {
      const SkinHogConfig& h = config_.skin_hog;
      hog_->DetectIn(g.box, min_face_px, h.min_score, h.max_search_px, &found_faces_, &found_scores_);
    }
    for (std::size_t f = 0; f < found_faces_.size(); ++f) {
      for (int k : g.members) {
        const Region& r = regions[looked[k].region_index];
        // a region that asks for bigger faces than its group was searched for takes only those
        const int smallest = SmallestFacePx(r);
        if (!Holds(r, found_faces_[f]) || (smallest > min_face_px && found_faces_[f].width < smallest)) continue;
        candidates->push_back(FaceOf(looked[k], found_faces_[f], found_scores_[f], r, bgr.size(), focal_px));
        ++found_in_[k];
      }
    }
  }
  // and the regions without a face; all in the regions' order, as the template's
  for (std::size_t k = 0; k < looked.size(); ++k) {
    if (found_in_[k] == 0) candidates->push_back(looked[k]);
  }
  std::stable_sort(candidates->begin(), candidates->end(),
                   [](const FaceCandidate& a, const FaceCandidate& b) { return a.region_index < b.region_index; });
}

// skin_hog: overlapping search boxes are searched once, as their union's box: dlib's detector
// looks for every face size in each box, its cost grows with the pixels, and a face's skin is
// often several regions. The cascade searches each region alone, for faces from a share of
// the region's size (its figures were measured so; merged, it found one face fewer)
void FaceDetector::GroupSearchBoxes(const std::vector<FaceCandidate>& looked) {
  groups_.clear();
  for (int k = 0; k < static_cast<int>(looked.size()); ++k) {
    if (looked[k].verdict == CandidateVerdict::kTooSmall) continue;
    groups_.push_back({looked[k].search_roi, {k}});
  }
  for (bool merged = hog_.has_value(); merged;) {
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

// a face is a region's when the region's box holds the face's centre
bool FaceDetector::Holds(const Region& r, const cv::Rect& face) {
  const double cx = face.x + 0.5 * face.width, cy = face.y + 0.5 * face.height;
  return cx >= r.x_min && cx <= r.x_max + 1 && cy >= r.y_min && cy <= r.y_max + 1;
}

FaceCandidate FaceDetector::FaceOf(const FaceCandidate& region, const cv::Rect& box, double score, const Region& r,
                                   const cv::Size& image, double focal_px) const {
  // the template's window on a face the search boxes: window_fraction of its width (either box
  // spans a face's width), centred, from this share of the width below the box's top (the
  // cascade's box begins higher on the forehead than dlib's)
  const double window_top = haar_ ? 0.15 : 0.0;
  FaceCandidate f = region;
  const double w = config_.window_fraction * box.width;
  f.match.valid = f.match.accepted = true;
  f.match.score = score;
  f.match.x_px = box.x + 0.5 * (box.width - w);
  f.match.y_px = box.y + window_top * box.width;
  f.match.cell_px = w / kTemplateCols;
  Judge(r, image, focal_px, &f);
  return f;
}

void FaceDetector::Judge(const Region& r, const cv::Size& image, double focal_px, FaceCandidate* c) const {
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

// overlapping faces are one face: keep the better score; then at most max_faces
void FaceDetector::DropOverlappingFaces(std::vector<FaceCandidate>* candidates) {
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
// of) a face at least min_width_ratio as wide is a part of it
void FaceDetector::DropPartsOfBiggerFaces(std::vector<FaceCandidate>* candidates) const {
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
