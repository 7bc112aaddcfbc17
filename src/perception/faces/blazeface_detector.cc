#include "perception/faces/blazeface_detector.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <opencv2/imgproc.hpp>

namespace mexi {

namespace {

// MediaPipe's front-model anchors: 16 x 16 cells x 2 at stride 8, then 8 x 8 cells x 6 at
// stride 16, centres at (cell + 0.5) / cells, row by row
std::vector<cv::Point2d> FrontAnchors() {
  std::vector<cv::Point2d> a;
  a.reserve(BlazeFaceDetector::kAnchors);
  for (const auto& [cells, per_cell] : {std::pair{16, 2}, std::pair{8, 6}}) {
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        for (int k = 0; k < per_cell; ++k) a.emplace_back((x + 0.5) / cells, (y + 0.5) / cells);
      }
    }
  }
  return a;
}

}  // namespace

BlazeFaceDetector::BlazeFaceDetector(const std::string& model_path, double min_score, double nms_iou)
    : min_score_(min_score), nms_iou_(nms_iou), anchors_(FrontAnchors()) {
  if (!std::filesystem::exists(model_path)) {
    error_ = "no model at " + model_path + " (tools/setup.sh fetches it with npm)";
    return;
  }
  try {
    net_ = cv::dnn::readNetFromONNX(model_path);
    output_names_ = net_.getUnconnectedOutLayersNames();
    loaded_ = !net_.empty() && output_names_.size() == 4;
    if (!loaded_) error_ = "unexpected model: " + std::to_string(output_names_.size()) + " outputs";
  } catch (const cv::Exception& e) {
    error_ = e.what();
  }
}

void BlazeFaceDetector::Decode(const cv::Mat& scores, const cv::Mat& boxes, int first_anchor, double scale_px,
                               cv::Point2d pad_px) {
  const int n = scores.size[1];
  const float* s = scores.ptr<float>();
  const float* b = boxes.ptr<float>();
  const double min_logit = std::log(min_score_ / (1 - min_score_));
  for (int i = 0; i < n; ++i) {
    if (s[i] < min_logit) continue;
    const cv::Point2d& a = anchors_[first_anchor + i];
    const float* r = b + 16 * i;  // centre offset, width, height (pixels of the 128 input), keypoints
    const double cx = a.x * kInputPx + r[0], cy = a.y * kInputPx + r[1];
    const double w = r[2], h = r[3];
    boxes_.emplace_back((cx - 0.5 * w) * scale_px - pad_px.x, (cy - 0.5 * h) * scale_px - pad_px.y, w * scale_px,
                        h * scale_px);
    scores_.push_back(static_cast<float>(1.0 / (1.0 + std::exp(-std::clamp<double>(s[i], -80, 80)))));
  }
}

const std::vector<BlazeFaceDetection>& BlazeFaceDetector::Detect(const cv::Mat& bgr) {
  faces_.clear();
  if (!loaded_ || bgr.empty()) return faces_;
  // letterbox to a square, as MediaPipe does, so faces keep their proportions
  const int side = std::max(bgr.cols, bgr.rows);
  const cv::Point pad((side - bgr.cols) / 2, (side - bgr.rows) / 2);
  cv::copyMakeBorder(bgr, square_, pad.y, side - bgr.rows - pad.y, pad.x, side - bgr.cols - pad.x, cv::BORDER_CONSTANT,
                     cv::Scalar::all(0));
  cv::resize(square_, resized_, cv::Size(kInputPx, kInputPx), 0, 0, cv::INTER_AREA);
  cv::cvtColor(resized_, rgb_, cv::COLOR_BGR2RGB);
  // NHWC [1, 128, 128, 3]: the same bytes as the continuous HWC image
  const int dims[] = {1, kInputPx, kInputPx, 3};
  input_.create(4, dims, CV_32F);
  cv::Mat hwc(kInputPx, kInputPx, CV_32FC3, input_.ptr<float>());
  rgb_.convertTo(hwc, CV_32FC3, 1.0 / 127.5, -1.0);
  net_.setInput(input_);
  net_.forward(outputs_, output_names_);

  boxes_.clear();
  scores_.clear();
  // outputs by shape: scores 1 x N x 1, boxes 1 x N x 16; N = 512 (stride 8) or 384 (stride 16)
  const cv::Mat* score[2] = {nullptr, nullptr};
  const cv::Mat* box[2] = {nullptr, nullptr};
  for (const cv::Mat& o : outputs_) {
    if (o.dims != 3) continue;
    const int which = o.size[1] == 512 ? 0 : 1;
    (o.size[2] == 1 ? score : box)[which] = &o;
  }
  if (!score[0] || !score[1] || !box[0] || !box[1]) return faces_;
  const double scale = static_cast<double>(side) / kInputPx;
  Decode(*score[0], *box[0], 0, scale, pad);
  Decode(*score[1], *box[1], 512, scale, pad);
  std::vector<cv::Rect> int_boxes;
  int_boxes.reserve(boxes_.size());
  for (const auto& b : boxes_) int_boxes.emplace_back(b);
  cv::dnn::NMSBoxes(int_boxes, scores_, static_cast<float>(min_score_), static_cast<float>(nms_iou_), keep_);
  for (int k : keep_) faces_.push_back({boxes_[k], scores_[k]});
  return faces_;
}

}  // namespace mexi
