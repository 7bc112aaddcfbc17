#include "perception/faces/haar_face_detector.h"

#include <opencv2/imgproc.hpp>

namespace mexi {

HaarFaceDetector::HaarFaceDetector(const std::string& cascade_path) { loaded_ = cascade_.load(cascade_path); }

std::vector<cv::Rect> HaarFaceDetector::Detect(const cv::Mat& image, int min_size_px) {
  std::vector<cv::Rect> faces;
  if (!loaded_ || image.empty()) return faces;
  SetImage(image);
  cascade_.detectMultiScale(grey_, faces, 1.1, 5, 0, cv::Size(min_size_px, min_size_px));
  return faces;
}

void HaarFaceDetector::SetImage(const cv::Mat& image) {
  if (image.channels() == 3) {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
  } else {
    image.copyTo(grey_);
  }
  cv::equalizeHist(grey_, grey_);
}

void HaarFaceDetector::DetectIn(const cv::Rect& roi, int min_size_px, int min_neighbours, std::vector<cv::Rect>* faces,
                                std::vector<int>* detections) {
  faces->clear();
  detections->clear();
  const cv::Rect inside = roi & cv::Rect(0, 0, grey_.cols, grey_.rows);
  if (!loaded_ || inside.width < min_size_px || inside.height < min_size_px) return;
  cascade_.detectMultiScale(grey_(inside), *faces, *detections, 1.1, min_neighbours, 0,
                            cv::Size(min_size_px, min_size_px));
  for (cv::Rect& f : *faces) f += inside.tl();
}

}  // namespace mexi
