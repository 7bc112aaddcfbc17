#pragma once
// Faces: skin regions that pass shape checks are candidates; the ratio template searches the
// cut-out around each (bbox + slack) at several scales; the window width gives the distance.

#include <optional>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/face_verifier.h"
#include "perception/growing_image.h"
#include "perception/haar_face_detector.h"
#include "perception/hog_face_detector.h"
#include "perception/perception_config.h"
#include "perception/ratio_template.h"

namespace mexi {

/// Why a skin region is or is not a face.
enum class CandidateVerdict {
  kTooSmall,
  kBadShape,
  kRejected,
  kFace,
  kDuplicate,
  kAtBorder,
  kOverMaxFaces,
  kUnverified,  // the template accepted it, the verifier did not
};
std::string_view Name(CandidateVerdict verdict);

/// A skin region looked at as a face candidate.
struct FaceCandidate {
  int region_index = -1;  // into the segmenter's regions
  cv::Rect region_box;    // the skin region's bbox
  cv::Rect search_roi;    // where the template was scanned (image pixels)
  CandidateVerdict verdict = CandidateVerdict::kTooSmall;
  TemplateMatch match;                   // best window, image coordinates
  double distance_m = 0;                 // from the window width (pinhole)
  double strength = 0;                   // StrengthMapping of distance_m
  std::optional<double> verifier_score;  // where the verifier looked at the window
};

class FaceDetector {
 public:
  /// @throws InputError when config.verifier names a model that cannot be read, or
  /// config.detector is skin_haar and its cascade cannot be loaded.
  explicit FaceDetector(const FaceConfig& config);

  /// Examines every region of class `skin_id` with the ratio template, or (detectors
  /// skin_haar, skin_hog) the Haar cascade or dlib's HOG detector; fills `candidates` (cleared
  /// first). Faces are those with verdict kFace, at most max_faces, best score first.
  void Detect(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
              std::vector<FaceCandidate>* candidates);

  /// Searches a grey image inside `roi` (no skin step): the best template window.
  TemplateMatch SearchGrey(const cv::Mat& grey, const cv::Rect& roi, double min_width_px);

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

  /// Two eyes are not two faces: a face whose centre lies inside or beside (within half a
  /// width of) a face at least candidate.part_width_ratio as wide becomes kDuplicate.
  void DropPartsOfBiggerFaces(std::vector<FaceCandidate>* candidates) const;

  /// Overlapping faces are one face: the lower score becomes kDuplicate; of the rest, those
  /// beyond the max_faces best become kOverMaxFaces.
  void DropOverlappingFaces(std::vector<FaceCandidate>* candidates);

  /// Shape checks only.
  bool ShapeOk(const Region& r) const;

  /// Subtracts the grey level below which `percentile` % of the pixels lie (0: nothing).
  static void SubtractBlackLevel(double percentile, cv::Mat* grey);

  const FaceConfig& config() const { return config_; }
  const RatioTemplate& ratio_template() const { return template_; }

 private:
  // the paper's detector on skin region `index`: screened, searched by the ratio template
  FaceCandidate LookWithTheTemplate(const cv::Mat& bgr, const Region& r, int index, double focal_px);
  // the region's size, shape and place: kFace when it may be one, else why not
  CandidateVerdict Screen(const Region& r, const cv::Size& image) const;
  // the region comes within border_margin_px of the image edge
  bool TouchesEdge(const Region& r, const cv::Size& image) const;
  // tall and centred enough to be a close-up's face: searched at the edges too
  bool CloseUp(const Region& r, const cv::Size& image) const;
  // touches the edge and is no close-up: no candidate
  bool AtBorder(const Region& r, const cv::Size& image) const;
  // the window width, at region r's centre, of a face max_distance_m away (0 where the
  // distance comes from the skin region): no narrower window can be reported
  double FarthestWindowPx(const Region& r, const cv::Size& image, double focal_px) const;
  // the region's box grown by `slack` of its size on each side, within the image: what is searched
  static cv::Rect GrownBox(const Region& r, double slack, const cv::Size& image);
  // the best ratio-template window over the region's cut-out (image coordinates); every look
  // accepts at min_score at least
  void MatchTemplate(const cv::Mat& bgr, const Region& r, double min_score, double focal_px, FaceCandidate* c);
  // a region refused for its shape or the border is searched all the same (verifier on)
  bool SearchRefused(const Region& r, CandidateVerdict verdict) const;
  // the verifier's opinion of an accepted window wide enough for it: below min_score, the
  // best window nearby takes its place if it scores relocate_min_score; else not accepted
  void Verify(const cv::Mat& bgr, double min_score, double relocate_min_score, FaceCandidate* c);
  // skin_haar and skin_hog: each skin region big enough searched over its box grown by the
  // slack; a face is a candidate of each region whose box holds its centre, its window as the
  // template's would lie; a region without one is one rejected candidate
  void FindSkinFaces(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                     std::vector<FaceCandidate>* candidates);
  // the settings of the skin search in use (skin_haar's or skin_hog's)
  const SkinSearchConfig& SkinSearch() const;
  // the narrowest face looked for in region r
  int SmallestFacePx(const Region& r) const;
  // the search boxes of `looked` into groups_, overlapping ones together (skin_hog only)
  void GroupSearchBoxes(const std::vector<FaceCandidate>& looked);
  static bool Holds(const Region& r, const cv::Rect& face);
  // region's candidate with the face `box` found in it, its window as the template's would lie
  FaceCandidate FaceOf(const FaceCandidate& region, const cv::Rect& box, double score, const Region& r,
                       const cv::Size& image, double focal_px) const;
  // distance, verdict and strength from the match
  void Judge(const Region& r, const cv::Size& image, double focal_px, FaceCandidate* c) const;

  FaceConfig config_;
  RatioTemplate template_;
  std::optional<FaceVerifier> verifier_;
  std::optional<HaarFaceDetector> haar_;  // detector skin_haar
  std::optional<HogFaceDetector> hog_;    // detector skin_hog
  struct SearchGroup {
    cv::Rect box;              // the union of its members' search boxes
    std::vector<int> members;  // into looked_
  };
  std::vector<FaceCandidate> looked_;  // the skin search's regions
  std::vector<SearchGroup> groups_;
  std::vector<int> found_in_;          // per looked_: the faces found in it
  std::vector<cv::Rect> found_faces_;  // by either detector, in one group
  std::vector<double> found_scores_;
  std::vector<int> haar_detections_;
  GrowingImage grey_, scaled_;  // the cut-out, and scaled up
  std::vector<int> faces_;      // candidates that are faces, best first
};

}  // namespace mexi
