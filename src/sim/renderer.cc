#include "sim/renderer.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace mexi {

OffscreenRenderer::OffscreenRenderer(mjModel* model, const RenderSettings& settings, std::unique_ptr<GlContext> gl)
    : model_(model), settings_(settings), gl_(gl ? std::move(gl) : MakeOsMesaContext()) {
  if (settings.eye_width_px < 16 || settings.eye_height_px < 16 || settings.eye_width_px > 4096 ||
      settings.eye_height_px > 4096) {
    throw std::runtime_error("eye image size must be between 16 and 4096 pixels");
  }
  // the buffer must be sized before mjr_makeContext: 2.2.2 has no mjr_resizeOffscreen
  model->vis.global.offwidth = std::max(2 * settings.eye_width_px, settings.view_width_px);
  model->vis.global.offheight = std::max(settings.eye_height_px, settings.view_height_px);
  model->vis.quality.offsamples = settings.multisamples;

  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, 2000);
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  // under OSMesa the user buffer counts as a window: select the FBO explicitly
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: off-screen buffer unavailable");
  scene_.flags[mjRND_SHADOW] = settings.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = settings.reflections ? 1 : 0;
  camera_.type = mjCAMERA_FIXED;
  gl_renderer_ = CurrentGlRenderer();
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::Render(const mjData* data, int camera_id, const mjrRect& viewport) {
  camera_.fixedcamid = camera_id;
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
}

void OffscreenRenderer::ReadBack(const mjrRect& rect, cv::Mat* bgr) {
  rgb_.create(rect.height, rect.width, CV_8UC3);
  mjr_readPixels(rgb_.data, nullptr, rect, &context_);
  // GL rows are bottom-up and RGB
  cv::flip(rgb_, rgb_, 0);
  cv::cvtColor(rgb_, *bgr, cv::COLOR_RGB2BGR);
}

void OffscreenRenderer::RenderEyes(const mjData* data, int left_camera_id, int right_camera_id, cv::Mat* left,
                                   cv::Mat* right) {
  const int w = settings_.eye_width_px, h = settings_.eye_height_px;
  // one buffer, two viewports: mjr_render clears only its own viewport
  Render(data, left_camera_id, mjrRect{0, 0, w, h});
  Render(data, right_camera_id, mjrRect{w, 0, w, h});
  ReadBack(mjrRect{0, 0, 2 * w, h}, &eyes_);
  *left = eyes_(cv::Rect(0, 0, w, h));
  *right = eyes_(cv::Rect(w, 0, w, h));
}

void OffscreenRenderer::RenderView(const mjData* data, int camera_id, cv::Mat* out) {
  const mjrRect rect{0, 0, settings_.view_width_px, settings_.view_height_px};
  Render(data, camera_id, rect);
  ReadBack(rect, out);
}

void OffscreenRenderer::UploadTexture(int texture_id) { mjr_uploadTexture(model_, &context_, texture_id); }

}  // namespace mexi
