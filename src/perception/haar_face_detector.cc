#include "perception/haar_face_detector.h"

#include <opencv2/imgproc.hpp>

namespace mexi {

HaarFaceDetector::HaarFaceDetector(const std::string& cascade_path) { loaded_ = cascade_.load(cascade_path); }

std::vector<cv::Rect> HaarFaceDetector::Detect(const cv::Mat& image, int min_size_px) {
  std::vector<cv::Rect> faces;
  if (!loaded_ || image.empty()) return faces;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
  } else {
    image.copyTo(grey_);
  }
  cv::equalizeHist(grey_, grey_);
  cascade_.detectMultiScale(grey_, faces, 1.1, 5, 0, cv::Size(min_size_px, min_size_px));
  return faces;
}

}  // namespace mexi
