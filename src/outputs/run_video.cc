#include "outputs/run_video.h"

#include <fmt/format.h>

namespace mexi {

namespace {
constexpr int kPanelHeightPx = 150;

cv::Size FrameSize(const RenderSettings& r) {
  const cv::Size top = ComposedFrameSize({r.view_width_px, r.view_height_px}, {r.eye_width_px, r.eye_height_px});
  return {top.width, top.height + kPanelHeightPx};
}
}  // namespace

RunVideo::RunVideo(const std::string& path, const std::string& caption, const TickSignals& signals,
                   const MujocoWorld& world, OffscreenRenderer& renderer, int view_camera, const RenderSettings& render,
                   double fps)
    : caption_(caption),
      signals_(signals),
      world_(world),
      renderer_(renderer),
      view_camera_(view_camera),
      recorder_(path, FrameSize(render), fps) {}

void RunVideo::OnTick(const TickRecord& record) {
  CopyEyesWithOverlay(record, true, &left_, &right_);
  // the outside view as the world stands after the tick (the eyes saw its start)
  renderer_.RenderView(world_.data(), view_camera_, &view_);
  ComposeFrame(view_, left_, right_, fmt::format("MEXI twin  {}  t = {:6.2f} s", caption_, record.t_s), &top_);
  ReadStatePanel(signals_, record, &panel_);
  DrawStatePanel(panel_, top_.cols, &panel_image_);
  cv::vconcat(top_, panel_image_, frame_);
  recorder_.Write(frame_);
}

}  // namespace mexi
