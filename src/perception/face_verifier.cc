#include "perception/face_verifier.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace mexi {

FaceVerifierModel LoadFaceVerifierModel(const std::string& path) {
  const YAML::Node root = yaml::LoadFile(path);
  yaml::CheckKeys(path, root, "face verifier",
                  {"side_fraction", "centre_y", "size_px", "block_px", "stride_px", "cell_px", "bins", "bias",
                   "weights", "trained_on"});
  FaceVerifierModel m;
  m.side_fraction =
      yaml::NumberIn(path, yaml::Require(path, root, "side_fraction", "face verifier"), "side_fraction", 0.1, 10.0);
  m.centre_y = yaml::NumberIn(path, yaml::Require(path, root, "centre_y", "face verifier"), "centre_y", -2.0, 3.0);
  const auto whole = [&](const char* key, long long lo, long long hi) {
    return static_cast<int>(yaml::Integer(path, yaml::Require(path, root, key, "face verifier"), key, lo, hi));
  };
  m.size_px = whole("size_px", 8, 256);
  m.block_px = whole("block_px", 2, 256);
  m.stride_px = whole("stride_px", 1, 256);
  m.cell_px = whole("cell_px", 1, 256);
  m.bins = whole("bins", 1, 64);
  m.bias = yaml::Number(path, yaml::Require(path, root, "bias", "face verifier"), "bias");
  const YAML::Node w = yaml::List(path, yaml::Require(path, root, "weights", "face verifier"), "weights", 1);
  m.weights.reserve(w.size());
  for (const YAML::Node& v : w) m.weights.push_back(static_cast<float>(yaml::Number(path, v, "weights")));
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
