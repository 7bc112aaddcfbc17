#include "outputs/video_recorder.h"

#include <fmt/format.h>

#include <cerrno>
#include <filesystem>
#include <opencv2/imgproc.hpp>

namespace mexi {

namespace {
// keep the .mp4 ending: OpenCV picks the container from it
std::string PartialPath(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + ".partial.mp4")).string();
}
}  // namespace

VideoRecorder::VideoRecorder(const std::string& path, cv::Size frame_size, double fps)
    : path_(path), partial_path_(PartialPath(path)), pending_(path, partial_path_), size_(frame_size) {
  // avc1 = H.264 (libx264 through FFmpeg), which browsers play
  writer_.open(partial_path_, cv::CAP_FFMPEG, media::Fourcc('a', 'v', 'c', '1'), fps, frame_size, true);
  if (!writer_.isOpened()) {
    // the output folder was checked: what is left is a full disk or a missing encoder, and
    // either way the run cannot be completed (not bad input)
    throw WriteError(EIO, fmt::format("cannot write {}: cannot open the video for writing (H.264 via FFmpeg)", path_));
  }
}

VideoRecorder::~VideoRecorder() {
  try {
    Close();
  } catch (const WriteError&) {
  }
}

void VideoRecorder::Write(const cv::Mat& frame_bgr) {
  if (!writer_.isOpened()) return;
  writer_.write(frame_bgr);
  ++frames_;
}

void VideoRecorder::Finish() {
  if (!writer_.isOpened()) return;
  writer_.release();
  if (pending_.done()) return;
  if (frames_ == 0) {
    pending_.Discard();  // nothing to play: no file
    return;
  }
  // a write that failed (ENOSPC, EFBIG) leaves no index ("moov atom not found") or fewer frames
  media::VideoReader check(partial_path_, cv::CAP_FFMPEG);
  const int readable = check.isOpened() ? static_cast<int>(check.get(cv::CAP_PROP_FRAME_COUNT)) : -1;
  if (readable != frames_) {
    pending_.Discard();
    throw WriteError(EIO, fmt::format("cannot write {}: the video does not play ({} of {} frames readable)", path_,
                                      std::max(readable, 0), frames_));
  }
}

void VideoRecorder::Close() {
  Finish();
  pending_.Commit();
}

void VideoRecorder::Discard() {
  if (writer_.isOpened()) writer_.release();
  pending_.Discard();
}

cv::Size ComposedFrameSize(cv::Size view, cv::Size eye) {
  // H.264 wants even sizes
  const int w = view.width + eye.width, h = std::max(view.height, 2 * eye.height);
  return {w + (w & 1), h + (h & 1)};
}

void ComposeFrame(const cv::Mat& view, const cv::Mat& left_eye, const cv::Mat& right_eye, const std::string& caption,
                  cv::Mat* out) {
  const cv::Size size = ComposedFrameSize(view.size(), left_eye.size());
  out->create(size, CV_8UC3);
  out->setTo(cv::Scalar(30, 30, 30));
  view.copyTo((*out)(cv::Rect(0, 0, view.cols, view.rows)));
  left_eye.copyTo((*out)(cv::Rect(view.cols, 0, left_eye.cols, left_eye.rows)));
  right_eye.copyTo((*out)(cv::Rect(view.cols, left_eye.rows, right_eye.cols, right_eye.rows)));
  const auto label = [&](const std::string& text, cv::Point at) {
    cv::putText(*out, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(*out, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  };
  label(caption, {10, 22});
  label("left eye", {view.cols + 8, left_eye.rows - 8});
  label("right eye", {view.cols + 8, left_eye.rows + right_eye.rows - 8});
}

}  // namespace mexi
