#pragma once
// The EyeSource seam's implementations: the model's eye cameras rendered offscreen, or one real
// camera (a device or a video file) that both eyes see (hardware mode).

#include <memory>
#include <string>

#include <opencv2/videoio.hpp>

#include "loop/seams.h"
#include "sim/media_io.h"
#include "sim/mujoco_world.h"
#include "sim/renderer.h"

namespace mexi {

/// Both eyes rendered from the model's eye cameras at the world's current state.
class RenderedEyes final : public EyeSource {
 public:
  RenderedEyes(const MujocoWorld& world, OffscreenRenderer& renderer) : world_(world), renderer_(renderer) {}
  bool Capture(cv::Mat* left, cv::Mat* right) override;

 private:
  const MujocoWorld& world_;
  OffscreenRenderer& renderer_;
};

/// One real camera for both eyes, each frame resized to the eye's size. A video file that runs
/// out ends the source; its last frame (or black) stays.
class CameraEyes final : public EyeSource {
 public:
  /// `camera`: a device number, a device path or a video file. @throws InputError when it
  /// cannot be opened.
  CameraEyes(const std::string& camera, cv::Size eye_size);
  bool Capture(cv::Mat* left, cv::Mat* right) override;

 private:
  media::VideoReader capture_;
  cv::Size eye_size_;
  cv::Mat frame_, eye_;
  bool ended_ = false;
};

}  // namespace mexi
