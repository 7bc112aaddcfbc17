#pragma once
// Off-screen rendering of the two eye cameras (for Perception) and of an outside camera
// (for videos), through MuJoCo's renderer on a headless GL context.

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "sim/gl_context.h"

namespace mexi {

struct RenderSettings {
  int eye_width_px = 320;
  int eye_height_px = 240;
  int view_width_px = 640;   // outside camera, for videos
  int view_height_px = 480;
  bool shadows = false;      // about 2.3x slower in software (notes/mujoco-2.2.2.md §3)
  bool reflections = false;
  int multisamples = 0;      // MSAA costs about 1.8x and the eyes do not need it
  // Geoms whose bounding sphere lies outside a camera's view are not sent to GL. The image is
  // the same pixel for pixel; without it every geom of the head is transformed and lit for
  // each eye although the eye cameras see almost none of them. Off with shadows or reflections
  // (a geom out of view can cast a shadow or a reflection into it).
  bool frustum_culling = true;
  // Planes (the floor) are drawn as a grid of quads with per-vertex lighting; MuJoCo makes
  // the quads 2 x the plane's third size (0.1 m in models/mexi.xml: 62 x 62 quads, most of
  // the vertex work of a frame). The grid spacing is raised to at least this (0: the model's).
  // 0.5 m changes pixel values by at most 7 of 255 in the lighting gradient.
  double plane_grid_m = 0.5;
  // MuJoCo samples 2D textures trilinearly (GL_LINEAR_MIPMAP_LINEAR: two mipmap levels per
  // pixel). false: the planes' textures (the floor's checker, a third of the eyes' pixels)
  // are sampled bilinearly from the nearest level (GL_LINEAR_MIPMAP_NEAREST), 10-25 % less CPU
  // per frame in llvmpipe; only the far checker edges change. The actors' textures (the faces)
  // stay trilinear: bilinear faces cost a drawn face at 1.2 m 1 % of its recall.
  bool plane_textures_trilinear = false;
  // Spheres, ellipsoids, cylinders and capsules are display lists of numslices x numstacks
  // (the model's: 28 x 16, about 840 triangles a sphere, each lit per vertex). The eyes use
  // this coarser tessellation (0: the model's); at 320x240 a 14-sided ball 30 px across
  // changes by a few pixels on its rim (mean 0.04 of 255), while each actor's cost halves.
  // The outside view (videos, the gallery) keeps the model's, in a context of its own.
  int eye_geom_slices = 14;
  int eye_geom_stacks = 8;
};

/// Drops from `scene` the geoms whose bounding sphere lies wholly outside the view volume that
/// mjr_render sets up for scene->camera[0] in `viewport` (planes, height fields and decorations
/// stay). Call between mjv_updateScene and mjr_render, without shadows or reflections.
void CullGeomsOutsideView(const mjModel* model, mjvScene* scene, const mjrRect& viewport);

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
