#pragma once
// OpenCV's Haar cascade: the peer our ratio-template detector is measured against, and the
// search inside skin regions of face.detector skin_haar (skin_haar_finder.h).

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

  /// The image that DetectIn searches, equalised grey as Detect's.
  void SetImage(const cv::Mat& image);
  /// Faces within `roi` of the last SetImage (image pixels), each with the number of the
  /// cascade's detections it merges (its confidence).
  void DetectIn(const cv::Rect& roi, int min_size_px, int min_neighbours, std::vector<cv::Rect>* faces,
                std::vector<int>* detections);

 private:
  cv::CascadeClassifier cascade_;
  bool loaded_ = false;
  cv::Mat grey_;
};

}  // namespace mexi
