#pragma once
// face.detector skin_hog: skin regions searched by dlib's HOG face detector
// (hog_face_detector.h, which alone sees dlib).

#include <vector>

#include <opencv2/core.hpp>

#include "perception/faces/hog_face_detector.h"
#include "perception/perception_config.h"
#include "perception/faces/skin_search_finder.h"

namespace mexi {

class SkinHogFinder : public SkinSearchFinder {
 public:
  explicit SkinHogFinder(const FaceConfig& config);

 private:
  void SetImage(const cv::Mat& bgr) override;
  // the score of a face: the classifier's
  void DetectIn(const cv::Rect& box, int min_face_px, std::vector<cv::Rect>* faces,
                std::vector<double>* scores) override;

  SkinHogConfig settings_;
  HogFaceDetector hog_;
};

}  // namespace mexi
