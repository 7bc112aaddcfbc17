#pragma once
// dlib's frontal face detector (HOG features, a linear classifier, an image pyramid): the
// search inside skin regions of face.detector skin_hog (skin_hog_finder.h). dlib stays behind
// this class; nothing else includes it.

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

namespace mexi {

class HogFaceDetector {
 public:
  HogFaceDetector();
  ~HogFaceDetector();
  HogFaceDetector(const HogFaceDetector&) = delete;
  HogFaceDetector& operator=(const HogFaceDetector&) = delete;

  /// The image that DetectIn searches (grey).
  void SetImage(const cv::Mat& image);
  /// Faces at least min_face_px wide within `roi` of the last SetImage (image pixels; dlib's
  /// square box, which spans a face's width from the eyebrows down), each with the
  /// classifier's score, those scoring min_score or more. The box is scaled so that the
  /// detector's window holds a face min_face_px wide, to at most max_search_px pixels: a larger
  /// box is searched for bigger faces only (0: no limit).
  void DetectIn(const cv::Rect& roi, int min_face_px, double min_score, double max_search_px,
                std::vector<cv::Rect>* faces, std::vector<double>* scores);

 private:
  struct Model;
  std::unique_ptr<Model> model_;
  cv::Mat grey_, scaled_;
};

}  // namespace mexi
