#pragma once
// Off-screen rendering of the two eye cameras (for Perception) and of an outside camera
// (for videos), through MuJoCo's renderer on a headless GL context.

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "sim/gl_context.h"

namespace mexi {

/// How the eyes and the outside view are rendered (config/run.yaml's `render`). What each
/// setting costs and changes, measured: docs/performance.md, "Render settings".
struct RenderSettings {
  int eye_width_px = 320;
  int eye_height_px = 240;
  int view_width_px = 640;  // outside camera, for videos
  int view_height_px = 480;
  bool shadows = false;  // several times slower in software rendering
  bool reflections = false;
  int multisamples = 0;  // MSAA: the eyes do not need it
  // geoms whose bounding sphere lies outside a camera's view are not sent to GL (the same
  // image pixel for pixel); off with shadows or reflections, which can reach into the view
  bool frustum_culling = true;
  // planes (the floor) are drawn as grids of quads lit per vertex; their spacing is raised to
  // at least this (0: the model's)
  double plane_grid_m = 0.5;
  // false: the planes' 2D textures are sampled from the nearest mipmap level
  // (GL_LINEAR_MIPMAP_NEAREST) instead of MuJoCo's trilinear filtering; the actors' textures
  // (the faces) always stay trilinear
  bool plane_textures_trilinear = false;
  // the eyes' tessellation of spheres, ellipsoids, cylinders and capsules (0: the model's);
  // the outside view keeps the model's, in a context of its own
  int eye_geom_slices = 14;
  int eye_geom_stacks = 8;
};

/// Drops from `scene` the geoms whose bounding sphere lies wholly outside the view volume that
/// mjr_render sets up for scene->camera[0] in `viewport` (planes, height fields and decorations
/// stay). Call between mjv_updateScene and mjr_render, without shadows or reflections.
void CullGeomsOutsideView(const mjModel* model, mjvScene* scene, const mjrRect& viewport);

/// Makes the GL context the eyes are rendered in, once the model is loaded (the live viewer
/// opens its window here and shares its context); none: a headless OSMesa context.
using GlContextFactory = std::function<std::unique_ptr<GlContext>(mjModel* model)>;

class OffscreenRenderer {
 public:
  /// Creates MuJoCo's GL resources for the eyes (an off-screen buffer of both eyes side by
  /// side); those of the outside view are made at the first RenderView.
  /// @throws std::runtime_error when the GL context or the framebuffer cannot be made.
  /// `gl`: a context that is already current (a viewer's window); none: a headless OSMesa one.
  OffscreenRenderer(mjModel* model, const RenderSettings& settings, std::unique_ptr<GlContext> gl = nullptr);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders both eye cameras side by side in one pass and one read-back. `left` and `right`
  /// become views (BGR, upright) into the renderer's buffer, valid until the next call.
  void RenderEyes(const mjData* data, int left_camera_id, int right_camera_id, cv::Mat* left, cv::Mat* right);
  /// Renders a model camera at the view size into `out` (BGR, upright; reused buffer).
  void RenderView(const mjData* data, int camera_id, cv::Mat* out);
  /// Re-uploads a texture after its pixels changed in the model.
  void UploadTexture(int texture_id);

  const RenderSettings& settings() const { return settings_; }
  const std::string& gl_renderer() const { return gl_renderer_; }
  /// Geoms sent to GL by the last render (after frustum culling).
  int geoms_drawn() const { return scene_.ngeom; }

 private:
  void MakeCurrent();
  // one of MuJoCo's contexts: an off-screen buffer of width x height, the geoms tessellated
  // with slices x stacks (0: the model's)
  void MakeContext(mjrContext* context, int width, int height, int slices, int stacks);
  void Render(mjrContext* context, const mjData* data, int camera_id, const mjrRect& viewport);
  void ReadBack(mjrContext* context, const mjrRect& rect, cv::Mat* bgr);
  void SetTextureFilter(const mjrContext& context, int texture_id);
  void UploadTexture(const mjrContext& context, int texture_id);
  // whether a texture's mipmaps are made here (MipChain) instead of by glGenerateMipmap: the
  // same levels, without the blit shader llvmpipe compiles for it in every process
  bool OwnMipmaps(int texture_id) const;
  // uploads a 2D texture's image and every level below it into `context`'s texture
  void UploadMipmaps(const mjrContext& context, int texture_id);

  mjModel* model_;
  RenderSettings settings_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjrContext context_;       // the eyes
  mjrContext view_context_;  // the outside view, once RenderView was called
  bool view_context_made_ = false;
  mjvOption option_;
  mjvCamera camera_;
  std::string gl_renderer_;
  cv::Mat rgb_;   // read-back buffer, rows bottom-up
  cv::Mat eyes_;  // both eyes, BGR upright
};

}  // namespace mexi
