#pragma once
// The run's video (SPEC §8): the head seen from outside beside the two eye views, with the
// simulated time stamped. H.264 in MP4 through OpenCV's FFmpeg backend, written to a
// temporary name (video.partial.mp4) and renamed only when it is complete and plays.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "common/whole_file.h"
#include "sim/media_io.h"

namespace mexi {

class VideoRecorder {
 public:
  /// @throws WriteError when the file cannot be opened for writing with an H.264 encoder.
  VideoRecorder(const std::string& path, cv::Size frame_size, double fps);
  ~VideoRecorder();  // closes the file (a failure leaves no file)
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  void Write(const cv::Mat& frame_bgr);
  /// Finishes the file under its temporary name and checks that it plays with every frame
  /// written (OpenCV does not report a failed write: a full disk shows here). Safe to call
  /// twice. @throws WriteError when it does not play; the file is removed then.
  void Finish();
  /// Finish, then the final name (flushed first). @throws WriteError.
  void Close();
  /// Removes the temporary file (a video that is not complete).
  void Discard();
  int frames() const { return frames_; }
  const std::string& partial_path() const { return partial_path_; }

 private:
  std::string path_, partial_path_;
  PendingFile pending_;
  media::VideoWriter writer_;  // OpenCV's, loaded with the first video (sim/media_io.h)
  cv::Size size_;
  int frames_ = 0;
};

/// Lays out one video frame: `view` on the left, the eyes stacked on the right, a text line on
/// top of the view. `out` is reused.
void ComposeFrame(const cv::Mat& view, const cv::Mat& left_eye, const cv::Mat& right_eye, const std::string& caption,
                  cv::Mat* out);
cv::Size ComposedFrameSize(cv::Size view, cv::Size eye);

}  // namespace mexi
