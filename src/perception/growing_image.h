#pragma once
// An image buffer that is reused whatever size a frame asks of it: cv::Mat::create reallocates
// whenever the size changes, which a moving face's cut-out does every frame. The image is a view
// into a buffer that only grows, so after the first frames nothing is allocated.

#include <algorithm>

#include <opencv2/core.hpp>

namespace mexi {

class GrowingImage {
 public:
  /// A view of `size` and `type` (contents undefined); OpenCV functions writing into it find
  /// it already of the size they want and keep it.
  cv::Mat& Resize(cv::Size size, int type) {
    if (size.width <= 0 || size.height <= 0) {
      view_ = cv::Mat();
      return view_;
    }
    if (buffer_.type() != type || buffer_.cols < size.width || buffer_.rows < size.height) {
      buffer_.create(std::max(buffer_.rows, size.height), std::max(buffer_.cols, size.width), type);
    }
    view_ = buffer_(cv::Rect(0, 0, size.width, size.height));
    return view_;
  }
  const cv::Mat& view() const { return view_; }

 private:
  cv::Mat buffer_, view_;
};

}  // namespace mexi
