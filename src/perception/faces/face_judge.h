#pragma once
// What the skin-region finders share: which skin regions may be faces, how far a found face
// is and how strong, and which faces are one face seen twice.

#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/faces/face_finder.h"
#include "perception/perception_config.h"

namespace mexi {

class FaceJudge {
 public:
  explicit FaceJudge(const FaceConfig& config);

  /// The region's size, shape and place: kFace when it may be one, else why not.
  CandidateVerdict Screen(const Region& r, const cv::Size& image) const;
  /// Below the candidates' least area, or narrower than their least width and `min_width_px`.
  bool TooSmall(const Region& r, int min_width_px) const;
  /// Shape checks only.
  bool ShapeOk(const Region& r) const;
  /// The region comes within border_margin_px of the image edge.
  bool TouchesEdge(const Region& r, const cv::Size& image) const;
  /// The region's box grown by `slack` of its size on each side, within the image.
  static cv::Rect GrownBox(const Region& r, double slack, const cv::Size& image);

  /// Pinhole distance of a face whose template window is `width_px` wide; the window spans
  /// `window_fraction` (by default the config's) of the face's width_m.
  double DistanceM(double width_px, double focal_px) const {
    return DistanceM(width_px, focal_px, config_.window_fraction);
  }
  double DistanceM(double width_px, double focal_px, double window_fraction) const {
    return focal_px * config_.width_m * window_fraction / width_px;
  }
  /// The template window width of a face `distance_m` away on the optical axis (DistanceM's
  /// inverse: the same pinhole).
  double WindowPx(double distance_m, double focal_px) const { return DistanceM(distance_m, focal_px); }
  /// Distance of a face whose skin region is `skin_width_px` wide (skin_fraction of width_m).
  double DistanceFromSkinM(double skin_width_px, double focal_px) const {
    return focal_px * config_.width_m * config_.skin_fraction / skin_width_px;
  }
  /// Depth (on the optical axis) of a face found in a skin region `skin_width_px` wide with a
  /// window `window_px` wide, by the config's distance_from.
  double DepthM(double skin_width_px, double window_px, double focal_px) const;
  /// Size-based depth of a face centred at (u, v) -> range along its ray, for a face turned
  /// towards the eye: its width shrinks by cos^2 of the horizontal angle and cos of the vertical.
  static double OffAxisRange(double depth_m, double u_px, double v_px, const cv::Size& size, double focal_px);
  /// The window width, at region r's centre, of a face max_distance_m away (0 where the
  /// distance comes from the skin region): no narrower window can be reported.
  double FarthestWindowPx(const Region& r, const cv::Size& image, double focal_px) const;

  /// Distance, verdict and strength from the candidate's match.
  void Judge(const Region& r, const cv::Size& image, double focal_px, FaceCandidate* c) const;

  /// DropOverlappingFaces, then DropPartsOfBiggerFaces.
  void DropDuplicates(std::vector<FaceCandidate>* candidates);
  /// Overlapping faces are one face: the lower score becomes kDuplicate; of the rest, those
  /// beyond the max_faces best become kOverMaxFaces.
  void DropOverlappingFaces(std::vector<FaceCandidate>* candidates);
  /// Two eyes are not two faces: a face whose centre lies inside or beside (within half a
  /// width of) a face at least candidate.part_width_ratio as wide becomes kDuplicate.
  void DropPartsOfBiggerFaces(std::vector<FaceCandidate>* candidates) const;

  const FaceConfig& config() const { return config_; }

 private:
  // tall and centred enough to be a close-up's face: searched at the edges too
  bool CloseUp(const Region& r, const cv::Size& image) const;
  // touches the edge and is no close-up: no candidate
  bool AtBorder(const Region& r, const cv::Size& image) const;

  FaceConfig config_;
  std::vector<int> faces_;  // candidates that are faces, best first
};

}  // namespace mexi
