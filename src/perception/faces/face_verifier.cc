#include "perception/faces/face_verifier.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/yaml_keys.h"

namespace mexi {

namespace {

namespace y = mexi::yaml;

void ReadWeights(const y::Slot& s, FaceVerifierModel* m) {
  const YAML::Node w = y::List(s.file, s.value, s.what, 1);
  m->weights.reserve(w.size());
  for (const YAML::Node& v : w) m->weights.push_back(static_cast<float>(y::Number(s.file, v, s.what)));
}

}  // namespace

FaceVerifierModel LoadFaceVerifierModel(const std::string& path) {
  const YAML::Node root = y::LoadFile(path);
  const y::Key<FaceVerifierModel> keys[] = {
      y::Required("side_fraction", &FaceVerifierModel::side_fraction, 0.1, 10.0),
      y::Required("centre_y", &FaceVerifierModel::centre_y, -2.0, 3.0),
      y::Required("size_px", &FaceVerifierModel::size_px, 8, 256),
      y::Required("block_px", &FaceVerifierModel::block_px, 2, 256),
      y::Required("stride_px", &FaceVerifierModel::stride_px, 1, 256),
      y::Required("cell_px", &FaceVerifierModel::cell_px, 1, 256), y::Required("bins", &FaceVerifierModel::bins, 1, 64),
      // any finite number: no range
      y::Required<FaceVerifierModel>(
          "bias", [](const y::Slot& s, FaceVerifierModel* m) { m->bias = y::Number(s.file, s.value, s.what); }),
      y::Required<FaceVerifierModel>("weights", ReadWeights),
      // provenance for people: allowed, not read
      y::Optional<FaceVerifierModel>("trained_on", [](const y::Slot&, FaceVerifierModel*) {})};
  FaceVerifierModel m;
  y::Read({path, root, "face verifier"}, keys, &m);
  return m;
}

FaceVerifier::FaceVerifier(FaceVerifierModel model, const std::string& path)
    : model_(std::move(model)),
      hog_(cv::Size(model_.size_px, model_.size_px), cv::Size(model_.block_px, model_.block_px),
           cv::Size(model_.stride_px, model_.stride_px), cv::Size(model_.cell_px, model_.cell_px), model_.bins) {
  const bool tiles = model_.block_px <= model_.size_px && model_.block_px % model_.cell_px == 0 &&
                     (model_.size_px - model_.block_px) % model_.stride_px == 0;
  if (!tiles) throw InputError(path, 0, "face verifier: blocks, cells and stride do not tile the crop");
  if (hog_.getDescriptorSize() != model_.weights.size()) {
    throw InputError(path, 0,
                     "face verifier: " + std::to_string(model_.weights.size()) + " weights for " +
                         std::to_string(hog_.getDescriptorSize()) + " HOG features");
  }
}

cv::Rect FaceVerifier::CropRect(const cv::Rect2d& window) const {
  const double side = model_.side_fraction * window.width;
  const double cx = window.x + 0.5 * window.width;
  const double cy = window.y + model_.centre_y * window.height;
  const int s = std::max(1, static_cast<int>(std::floor(side + 0.5)));
  return {static_cast<int>(std::floor(cx - 0.5 * side + 0.5)), static_cast<int>(std::floor(cy - 0.5 * side + 0.5)), s,
          s};
}

double FaceVerifier::Score(const cv::Mat& bgr, const cv::Rect2d& window) {
  const cv::Rect crop = CropRect(window);
  const cv::Rect inside = crop & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (inside.empty()) return -1e9;
  // the part beyond the image repeats its edge, as the training crops did
  cv::copyMakeBorder(bgr(inside), patch_, inside.y - crop.y, crop.br().y - inside.br().y, inside.x - crop.x,
                     crop.br().x - inside.br().x, cv::BORDER_REPLICATE);
  cv::cvtColor(patch_, grey_, cv::COLOR_BGR2GRAY);
  const cv::Size size(model_.size_px, model_.size_px);
  cv::resize(grey_, scaled_, size, 0, 0, crop.width > model_.size_px ? cv::INTER_AREA : cv::INTER_LINEAR);
  hog_.compute(scaled_, features_);
  double score = model_.bias;
  for (std::size_t i = 0; i < features_.size(); ++i) score += static_cast<double>(model_.weights[i]) * features_[i];
  return score;
}

double FaceVerifier::BestNearby(const cv::Mat& bgr, const cv::Rect2d& window, cv::Rect2d* best) {
  constexpr double kScales[] = {0.8, 0.9, 1.0, 1.15, 1.3};
  constexpr int kSide = 3, kUp = 6, kDown = 2;  // steps of a sixth of the width
  double best_score = -1e9;
  const cv::Point2d centre(window.x + 0.5 * window.width, window.y + 0.5 * window.height);
  for (const double k : kScales) {
    const double w = k * window.width, h = k * window.height;
    for (int dy = -kUp; dy <= kDown; ++dy) {
      for (int dx = -kSide; dx <= kSide; ++dx) {
        const cv::Rect2d moved(centre.x + dx * window.width / 6 - 0.5 * w, centre.y + dy * window.width / 6 - 0.5 * h,
                               w, h);
        const double score = Score(bgr, moved);
        if (score > best_score) {
          best_score = score;
          *best = moved;
        }
      }
    }
  }
  return best_score;
}

}  // namespace mexi
