#pragma once
// face.detector skin_haar: skin regions searched by OpenCV's Haar cascade (haar_face_detector.h).

#include <vector>

#include <opencv2/core.hpp>

#include "perception/faces/haar_face_detector.h"
#include "perception/perception_config.h"
#include "perception/faces/skin_search_finder.h"

namespace mexi {

class SkinHaarFinder : public SkinSearchFinder {
 public:
  /// @throws InputError when config.skin_haar's cascade cannot be loaded.
  explicit SkinHaarFinder(const FaceConfig& config);

 private:
  void SetImage(const cv::Mat& bgr) override;
  // the score of a face: the cascade's detections it merges
  void DetectIn(const cv::Rect& box, int min_face_px, std::vector<cv::Rect>* faces,
                std::vector<double>* scores) override;

  SkinHaarConfig settings_;
  HaarFaceDetector haar_;
  std::vector<int> detections_;
};

}  // namespace mexi
