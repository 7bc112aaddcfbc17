#pragma once
// The ratio template's windows given a second opinion by the face verifier (face_verifier.h),
// where face.verifier names a model: a window it refuses moves to the best one nearby or is no
// face, and skin regions the shape checks or the border refused are searched too, for the
// verifier, not the region's shape, tells a face joined to its neck or a neighbour from clutter.

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/faces/face_finder.h"
#include "perception/faces/face_judge.h"
#include "perception/faces/face_verifier.h"
#include "perception/perception_config.h"
#include "perception/faces/ratio_template_finder.h"

namespace mexi {

class VerifiedFaceFinder : public FaceFinder {
 public:
  /// @throws InputError when config.verifier.model cannot be read.
  VerifiedFaceFinder(std::unique_ptr<RatioTemplateFinder> finder, const FaceConfig& config);

  void Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
            std::vector<FaceCandidate>* candidates) override;

 private:
  // a region refused for its shape or the border, wide enough to be searched all the same
  bool SearchRefused(const Region& r, CandidateVerdict verdict) const;
  // searched and verified; judged only where the verifier took it, else the verdict stays
  void SearchRefusedRegion(const cv::Mat& bgr, const Region& r, double focal_px, FaceCandidate* c);
  // the verifier's opinion of an accepted window wide enough for it: below min_score, the
  // best window nearby takes its place if it scores relocate_min_score; else not accepted.
  // False where it did not look
  bool Verify(const cv::Mat& bgr, double min_score, double relocate_min_score, FaceCandidate* c);

  std::unique_ptr<RatioTemplateFinder> finder_;
  FaceJudge judge_;
  FaceVerifierConfig settings_;
  FaceVerifier verifier_;
};

}  // namespace mexi
