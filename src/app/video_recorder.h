#pragma once
// The run's video (SPEC §8): the head seen from outside beside the two eye views, with the
// simulated time stamped. H.264 in MP4 through OpenCV's FFmpeg backend, written to a
// temporary name and renamed when complete.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace mexi {

class VideoRecorder {
 public:
  /// @throws InputError when the file cannot be opened for writing with an H.264 encoder.
  VideoRecorder(const std::string& path, cv::Size frame_size, double fps);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  void Write(const cv::Mat& frame_bgr);
  /// Finishes the file and gives it its final name. Safe to call twice.
  void Close();
  int frames() const { return frames_; }

 private:
  std::string path_, partial_path_;
  cv::VideoWriter writer_;
  cv::Size size_;
  int frames_ = 0;
};

/// Lays out one video frame: `view` on the left, the eyes stacked on the right, a text line on
/// top of the view. `out` is reused.
void ComposeFrame(const cv::Mat& view, const cv::Mat& left_eye, const cv::Mat& right_eye, const std::string& caption,
                  cv::Mat* out);
cv::Size ComposedFrameSize(cv::Size view, cv::Size eye);

}  // namespace mexi
