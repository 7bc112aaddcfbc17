#pragma once
// face.detector blazeface: MediaPipe's BlazeFace (blazeface_detector.h) on the whole image, an
// optional detector for hardware mode; no skin step, the distance from the box's width.

#include <vector>

#include <opencv2/core.hpp>

#include "perception/faces/blazeface_detector.h"
#include "perception/faces/face_finder.h"
#include "perception/faces/face_judge.h"
#include "perception/perception_config.h"

namespace mexi {

class BlazeFaceFinder : public FaceFinder {
 public:
  /// @throws InputError when config.blazeface_model cannot be loaded.
  explicit BlazeFaceFinder(const FaceConfig& config);

  /// Its boxes in its order; a box among the first max_faces within max_distance_m is a face.
  void Find(const cv::Mat& bgr, const std::vector<Region>& regions, int skin_id, double focal_px,
            std::vector<FaceCandidate>* candidates) override;

 private:
  // the candidate of a box found, its distance from the box's width (no off-axis correction)
  FaceCandidate FaceOf(const BlazeFaceDetection& d, const cv::Size& image, double focal_px, int boxes_before) const;

  FaceJudge judge_;
  BlazeFaceDetector detector_;
};

}  // namespace mexi
