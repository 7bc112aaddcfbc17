#pragma once
// A camera clip for `mexi live --camera FILE` in tests: `seconds` at 25 fps of a light bar
// moving over a dark grey frame, 320 x 240, written with FFmpeg.

#include <filesystem>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace mexi::testing {

inline std::filesystem::path WriteCameraClip(const std::filesystem::path& path, double seconds) {
  cv::VideoWriter clip(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 25.0,
                       cv::Size(320, 240));
  for (int i = 0; i < static_cast<int>(seconds * 25); ++i) {
    cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(40, 40, 40));
    cv::rectangle(frame, cv::Rect((i * 4) % 320, 60, 40, 120), cv::Scalar(200, 180, 160), cv::FILLED);
    clip.write(frame);
  }
  return path;
}

}  // namespace mexi::testing
