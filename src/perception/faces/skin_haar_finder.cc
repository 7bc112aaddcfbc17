#include "perception/faces/skin_haar_finder.h"

#include "common/input_error.h"

namespace mexi {

namespace {

// the cascade searches each region alone, for faces from a share of the region's size (its
// figures were measured so; merged, it found one face fewer); its box begins higher on the
// forehead than dlib's
constexpr SkinSearchFinder::Style kHaarStyle{.merge_overlapping_boxes = false, .window_top = 0.15};

}  // namespace

SkinHaarFinder::SkinHaarFinder(const FaceConfig& config)
    : SkinSearchFinder(config, config.skin_haar, kHaarStyle), settings_(config.skin_haar), haar_(settings_.cascade) {
  if (!haar_.loaded()) {
    throw InputError(settings_.cascade, 0, "face.skin_haar: cannot load the cascade (Debian's opencv-data)");
  }
}

void SkinHaarFinder::SetImage(const cv::Mat& bgr) { haar_.SetImage(bgr); }

void SkinHaarFinder::DetectIn(const cv::Rect& box, int min_face_px, std::vector<cv::Rect>* faces,
                              std::vector<double>* scores) {
  haar_.DetectIn(box, min_face_px, settings_.min_neighbours, faces, &detections_);
  scores->assign(detections_.begin(), detections_.end());
}

}  // namespace mexi
