#include "perception/faces/hog_face_detector.h"

#include <cmath>

#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>
#include <opencv2/imgproc.hpp>

namespace mexi {
namespace {
// the detector's window: the narrowest face it finds in the image it is given
constexpr double kWindowPx = 80;

// dlib's model is read from text once (a quarter of a second), and copied for each detector:
// a detector keeps its image pyramid while it searches, so one is not shared between eyes
const dlib::frontal_face_detector& TheModel() {
  static const dlib::frontal_face_detector model = dlib::get_frontal_face_detector();
  return model;
}
}  // namespace

struct HogFaceDetector::Model {
  dlib::frontal_face_detector detector = TheModel();
  std::vector<dlib::rect_detection> found;
};

HogFaceDetector::HogFaceDetector() : model_(std::make_unique<Model>()) {}
HogFaceDetector::~HogFaceDetector() = default;

void HogFaceDetector::SetImage(const cv::Mat& image) {
  if (image.channels() == 3) {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
  } else {
    image.copyTo(grey_);
  }
}

void HogFaceDetector::DetectIn(const cv::Rect& roi, int min_face_px, double min_score, double max_search_px,
                               std::vector<cv::Rect>* faces, std::vector<double>* scores) {
  faces->clear();
  scores->clear();
  const cv::Rect inside = roi & cv::Rect(0, 0, grey_.cols, grey_.rows);
  if (min_face_px <= 0 || inside.width < min_face_px || inside.height < min_face_px) return;
  // scaled so that a face min_face_px wide fills the window; the pyramid finds the bigger ones
  double scale = kWindowPx / min_face_px;
  if (max_search_px > 0 && scale * scale * inside.area() > max_search_px) {
    scale = std::sqrt(max_search_px / inside.area());  // a large photograph's large skin regions
  }
  cv::resize(grey_(inside), scaled_, cv::Size(), scale, scale, scale > 1 ? cv::INTER_LINEAR : cv::INTER_AREA);
  if (scaled_.cols < kWindowPx || scaled_.rows < kWindowPx) return;
  model_->found.clear();
  model_->detector(dlib::cv_image<unsigned char>(scaled_), model_->found, min_score);
  for (const dlib::rect_detection& d : model_->found) {
    const auto at = [&](long v, int origin) { return origin + static_cast<int>(std::lround(v / scale)); };
    const int x = at(d.rect.left(), inside.x), y = at(d.rect.top(), inside.y);
    faces->emplace_back(x, y, at(d.rect.right() + 1, inside.x) - x, at(d.rect.bottom() + 1, inside.y) - y);
    scores->push_back(d.detection_confidence);
  }
}

}  // namespace mexi
