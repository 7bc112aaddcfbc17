#pragma once
// OpenCV's Haar cascade, only as the peer our ratio-template detector is measured against;
// the pipeline never uses it.

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

namespace mexi {

inline constexpr const char* kDefaultHaarCascadePath =
    "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

class HaarFaceDetector {
 public:
  /// Loads the cascade; loaded() tells whether that worked.
  explicit HaarFaceDetector(const std::string& cascade_path = kDefaultHaarCascadePath);

  bool loaded() const { return loaded_; }

  /// Faces in a BGR or grey image: equalised grey, scale 1.1, 5 neighbours, min_size_px.
  std::vector<cv::Rect> Detect(const cv::Mat& image, int min_size_px = 24);

 private:
  cv::CascadeClassifier cascade_;
  bool loaded_ = false;
  cv::Mat grey_;
};

}  // namespace mexi
