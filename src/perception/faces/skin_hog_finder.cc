#include "perception/faces/skin_hog_finder.h"

namespace mexi {

namespace {

// dlib's detector looks for every face size in each box and its cost grows with the pixels,
// and a face's skin is often several regions: overlapping boxes are searched once, as their
// union; its square box begins at the eyebrows
constexpr SkinSearchFinder::Style kHogStyle{.merge_overlapping_boxes = true, .window_top = 0.0};

}  // namespace

SkinHogFinder::SkinHogFinder(const FaceConfig& config)
    : SkinSearchFinder(config, config.skin_hog, kHogStyle), settings_(config.skin_hog) {}

void SkinHogFinder::SetImage(const cv::Mat& bgr) { hog_.SetImage(bgr); }

void SkinHogFinder::DetectIn(const cv::Rect& box, int min_face_px, std::vector<cv::Rect>* faces,
                             std::vector<double>* scores) {
  hog_.DetectIn(box, min_face_px, settings_.min_score, settings_.max_search_px, faces, scores);
}

}  // namespace mexi
