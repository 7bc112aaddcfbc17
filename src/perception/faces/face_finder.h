#pragma once
// A face detector behind one interface: it looks at an eye image and its colour regions and
// gives face candidates. Each detector has one line in the registry (face_finder_registry.cc).

#include <optional>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/faces/ratio_template.h"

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

/// A skin region (or a detector's box) looked at as a face candidate.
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

class FaceFinder {
 public:
  virtual ~FaceFinder() = default;
  FaceFinder(const FaceFinder&) = delete;
  FaceFinder& operator=(const FaceFinder&) = delete;

  /// Fills `candidates` (cleared first) from a BGR image whose regions of class `skin_id` are
  /// skin. Faces are those with verdict kFace, at most max_faces. Holds its buffers: one
  /// finder per eye.
  virtual void Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
                    std::vector<FaceCandidate>* candidates) = 0;

 protected:
  FaceFinder() = default;
};

}  // namespace mexi
