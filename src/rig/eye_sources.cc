#include "rig/eye_sources.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"

namespace mexi {

bool RenderedEyes::Capture(cv::Mat* left, cv::Mat* right) {
  renderer_.RenderEyes(world_.data(), world_.eye_camera_id(0), world_.eye_camera_id(1), left, right);
  return true;
}

CameraEyes::CameraEyes(const std::string& camera, cv::Size eye_size) : eye_size_(eye_size) {
  const bool index =
      !camera.empty() && std::all_of(camera.begin(), camera.end(), [](char c) { return c >= '0' && c <= '9'; });
  // an explicit backend: CAP_ANY probes GStreamer and libgphoto2 (their own lines, a leak)
  if (index)
    capture_.open(std::stoi(camera), cv::CAP_V4L2);
  else
    capture_.open(camera, camera.rfind("/dev/", 0) == 0 ? cv::CAP_V4L2 : cv::CAP_FFMPEG);
  if (!capture_.isOpened()) throw InputError(camera, 0, "cannot open the camera or video");
}

bool CameraEyes::Capture(cv::Mat* left, cv::Mat* right) {
  if (capture_.read(frame_) && !frame_.empty()) {
    cv::resize(frame_, eye_, eye_size_);
  } else {
    ended_ = true;
    if (eye_.empty()) eye_ = cv::Mat::zeros(eye_size_, CV_8UC3);
  }
  *left = eye_;
  *right = eye_;
  return !ended_;
}

}  // namespace mexi
