#pragma once
// The video observer (SPEC §8): per tick, the head filmed from outside at the tick's start,
// both eyes with what perception made of them, the time, and the state panel below.

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "outputs/state_panel.h"
#include "loop/tick_observer.h"
#include "outputs/video_recorder.h"
#include "sim/mujoco_world.h"
#include "sim/renderer.h"

namespace mexi {

class RunVideo final : public TickObserver {
 public:
  /// `view_camera`: the model camera that films the head. @throws WriteError when the file
  /// cannot be written.
  RunVideo(const std::string& path, const std::string& caption, const TickSignals& signals, const MujocoWorld& world,
           OffscreenRenderer& renderer, int view_camera, const RenderSettings& render, double fps);

  void OnTick(const TickRecord& record) override;

  VideoRecorder& recorder() { return recorder_; }

 private:
  std::string caption_;
  const TickSignals& signals_;
  const MujocoWorld& world_;
  OffscreenRenderer& renderer_;
  int view_camera_;
  VideoRecorder recorder_;
  StatePanel panel_;
  cv::Mat view_, left_, right_, top_, panel_image_, frame_;
};

}  // namespace mexi
