#include "sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "sim/texture_mipmaps.h"

namespace mexi {

namespace {

// radius of a sphere about a scene geom's centre that holds all of it; < 0 when unknown
// (planes, height fields, decorations): such geoms are always drawn
float BoundingRadius(const mjModel* m, const mjvGeom& g) {
  const float* s = g.size;
  switch (g.type) {
    case mjGEOM_SPHERE: return s[0];
    case mjGEOM_ELLIPSOID: return std::max({s[0], s[1], s[2]});
    case mjGEOM_CAPSULE: return s[0] + s[2];
    case mjGEOM_CYLINDER: return std::hypot(s[0], s[2]);
    case mjGEOM_BOX: return std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    case mjGEOM_MESH:
      return g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < m->ngeom ? static_cast<float>(m->geom_rbound[g.objid])
                                                                           : -1.0f;
    default: return -1.0f;
  }
}

// the GL calls MuJoCo does not make: set a 2D texture's minification filter, upload its levels
constexpr unsigned kGlTexture2d = 0x0DE1, kGlTextureBinding2d = 0x8069, kGlTextureMinFilter = 0x2801;
constexpr unsigned kGlUnpackAlignment = 0x0CF5, kGlRgb = 0x1907, kGlUnsignedByte = 0x1401;
constexpr int kGlLinearMipmapNearest = 0x2701;

bool CanUploadMipmaps(const GlFunctions& gl) {
  return gl.get_integerv && gl.bind_texture && gl.pixel_storei && gl.tex_image_2d;
}

// the model's drawing fields that MuJoCo's context build and texture upload read, changed for
// one call and put back when it returns or throws (none of them matters to physics)
class DrawingFieldsChange {
 public:
  explicit DrawingFieldsChange(mjModel* model) : model_(model), visual_(model->vis) {}
  ~DrawingFieldsChange() {
    model_->vis = visual_;
    for (const auto& [g, spacing] : plane_spacing_) model_->geom_size[3 * g + 2] = spacing;
    for (const auto& [t, size] : texture_size_) std::tie(model_->tex_width[t], model_->tex_height[t]) = size;
  }
  DrawingFieldsChange(const DrawingFieldsChange&) = delete;
  DrawingFieldsChange& operator=(const DrawingFieldsChange&) = delete;
  mjVisual& vis() { return model_->vis; }
  // a plane's third size is its grid spacing
  void SetPlaneSpacing(int geom, mjtNum spacing) {
    plane_spacing_.emplace_back(geom, model_->geom_size[3 * geom + 2]);
    model_->geom_size[3 * geom + 2] = spacing;
  }
  // a texture's size for the upload: 1 x 1 gives glGenerateMipmap nothing to make
  void SetTextureSizeOne(int texture) {
    texture_size_.emplace_back(texture, std::pair{model_->tex_width[texture], model_->tex_height[texture]});
    model_->tex_width[texture] = model_->tex_height[texture] = 1;
  }

 private:
  mjModel* model_;
  mjVisual visual_;
  std::vector<std::pair<int, mjtNum>> plane_spacing_;
  std::vector<std::pair<int, std::pair<int, int>>> texture_size_;
};

// the renderer whose GL context this thread made current last: several renderers may live in
// one process (mexi bench keeps a loop per pass), each with its own context
thread_local const OffscreenRenderer* t_current = nullptr;

}  // namespace

OffscreenRenderer::OffscreenRenderer(mjModel* model, const RenderSettings& settings, std::unique_ptr<GlContext> gl)
    : model_(model), settings_(settings), gl_(gl ? std::move(gl) : MakeOsMesaContext()) {
  if (settings.eye_width_px < 16 || settings.eye_height_px < 16 || settings.eye_width_px > 4096 ||
      settings.eye_height_px > 4096) {
    throw std::runtime_error("eye image size must be between 16 and 4096 pixels");
  }
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  mjr_defaultContext(&view_context_);
  mjv_makeScene(model, &scene_, 2000);
  t_current = this;
  MakeContext(&context_, 2 * settings.eye_width_px, settings.eye_height_px, settings.eye_geom_slices,
              settings.eye_geom_stacks);
  scene_.flags[mjRND_SHADOW] = settings.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = settings.reflections ? 1 : 0;
  camera_.type = mjCAMERA_FIXED;
  gl_renderer_ = CurrentGlRenderer();
}

void OffscreenRenderer::MakeContext(mjrContext* context, int width, int height, int slices, int stacks) {
  // mjr_makeContext reads the buffer size, the samples, the tessellation and the planes' grid
  // from the model (2.2.2 has no mjr_resizeOffscreen); they are set for the build only
  {
    DrawingFieldsChange build(model_);
    build.vis().global.offwidth = width;
    build.vis().global.offheight = height;
    build.vis().quality.offsamples = settings_.multisamples;
    // no shadows: no shadow map (its depth texture and FBO) in the context
    if (!settings_.shadows) build.vis().quality.shadowsize = 0;
    if (slices > 0) build.vis().quality.numslices = slices;
    if (stacks > 0) build.vis().quality.numstacks = stacks;
    for (int g = 0; g < model_->ngeom; ++g) {
      if (model_->geom_type[g] == mjGEOM_PLANE && model_->geom_size[3 * g + 2] < settings_.plane_grid_m) {
        build.SetPlaneSpacing(g, settings_.plane_grid_m);
      }
    }
    // 2D textures: MuJoCo uploads 1 x 1 stand-ins, UploadMipmaps the images and their levels
    for (int t = 0; t < model_->ntex; ++t) {
      if (OwnMipmaps(t)) build.SetTextureSizeOne(t);
    }
    mjr_makeContext(model_, context, mjFONTSCALE_100);
  }
  // under OSMesa the user buffer counts as a window: select the FBO explicitly
  mjr_setBuffer(mjFB_OFFSCREEN, context);
  if (context->currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: off-screen buffer unavailable");
  for (int t = 0; t < model_->ntex; ++t) {
    if (OwnMipmaps(t)) UploadMipmaps(*context, t);
    SetTextureFilter(*context, t);
  }
}

bool OffscreenRenderer::OwnMipmaps(int texture_id) const {
  return model_->tex_type[texture_id] == mjTEXTURE_2D && CanUploadMipmaps(Gl());
}

void OffscreenRenderer::UploadMipmaps(const mjrContext& context, int texture_id) {
  const GlFunctions& gl = Gl();
  int bound = 0, alignment = 4;
  gl.get_integerv(kGlTextureBinding2d, &bound);
  gl.get_integerv(kGlUnpackAlignment, &alignment);
  gl.bind_texture(kGlTexture2d, context.texture[texture_id]);
  gl.pixel_storei(kGlUnpackAlignment, 1);
  const int width = model_->tex_width[texture_id], height = model_->tex_height[texture_id];
  const mjtByte* rgb = model_->tex_rgb + model_->tex_adr[texture_id];
  gl.tex_image_2d(kGlTexture2d, 0, kGlRgb, width, height, 0, kGlRgb, kGlUnsignedByte, rgb);
  int level = 1;
  for (const RgbLevel& below : MipChain(rgb, width, height)) {
    gl.tex_image_2d(kGlTexture2d, level++, kGlRgb, below.width, below.height, 0, kGlRgb, kGlUnsignedByte,
                    below.rgb.data());
  }
  gl.pixel_storei(kGlUnpackAlignment, alignment);
  gl.bind_texture(kGlTexture2d, static_cast<unsigned>(bound));
}

void OffscreenRenderer::SetTextureFilter(const mjrContext& context, int texture_id) {
  if (settings_.plane_textures_trilinear || model_->tex_type[texture_id] != mjTEXTURE_2D) return;
  bool on_a_plane = false;
  for (int g = 0; g < model_->ngeom && !on_a_plane; ++g) {
    const int material = model_->geom_matid[g];
    on_a_plane = model_->geom_type[g] == mjGEOM_PLANE && material >= 0 && model_->mat_texid[material] == texture_id;
  }
  if (!on_a_plane) return;
  const GlFunctions& gl = Gl();
  if (!gl.get_integerv || !gl.bind_texture || !gl.tex_parameteri) return;  // MuJoCo's trilinear filtering stays
  int bound = 0;
  gl.get_integerv(kGlTextureBinding2d, &bound);
  gl.bind_texture(kGlTexture2d, context.texture[texture_id]);
  gl.tex_parameteri(kGlTexture2d, kGlTextureMinFilter, kGlLinearMipmapNearest);
  gl.bind_texture(kGlTexture2d, static_cast<unsigned>(bound));
}

OffscreenRenderer::~OffscreenRenderer() {
  try {
    MakeCurrent();
    if (view_context_made_) mjr_freeContext(&view_context_);
    mjr_freeContext(&context_);
  } catch (const std::exception&) {
    // the context is gone: its GL objects went with it
  }
  mjv_freeScene(&scene_);
  t_current = nullptr;
}

void OffscreenRenderer::MakeCurrent() {
  if (t_current == this) return;
  gl_->MakeCurrent();
  t_current = this;
}

void OffscreenRenderer::Render(mjrContext* context, const mjData* data, int camera_id, const mjrRect& viewport) {
  // the eyes' and the view's buffers live in one GL context: bind this one's
  if (context->currentBuffer != mjFB_OFFSCREEN || view_context_made_) mjr_setBuffer(mjFB_OFFSCREEN, context);
  camera_.fixedcamid = camera_id;
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (settings_.frustum_culling && !settings_.shadows && !settings_.reflections && !scene_.enabletransform) {
    CullGeomsOutsideView(model_, &scene_, viewport);
  }
  mjr_render(viewport, &scene_, context);
}

void CullGeomsOutsideView(const mjModel* model, mjvScene* scene, const mjrRect& viewport) {
  // the view volume as mjr_render sets it up: glFrustum(centre -/+ half width, bottom, top,
  // near, far) with the half width from the viewport's aspect, looking along `forward`
  const mjvGLCamera& c = scene->camera[0];
  const float* f = c.forward;
  const float* u = c.up;
  const float r[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0]};
  const float near = c.frustum_near, far = c.frustum_far;
  const float half_width = 0.5f * (c.frustum_top - c.frustum_bottom) * static_cast<float>(viewport.width) /
                           static_cast<float>(viewport.height);
  const float left = c.frustum_center - half_width, right = c.frustum_center + half_width;
  const float bottom = c.frustum_bottom, top = c.frustum_top;
  // distance of a point (along an image axis `a`, depth z) outside the side plane through the
  // eye and the frustum edge at `edge` (on the near plane); `sign` +1 for right/top, -1 for left/bottom
  const auto outside = [near](float a, float z, float edge, float sign) {
    return sign * (a * near - edge * z) / std::sqrt(near * near + edge * edge);
  };
  int kept = 0;
  for (int i = 0; i < scene->ngeom; ++i) {
    const mjvGeom& g = scene->geoms[i];
    const float radius = BoundingRadius(model, g);
    bool visible = true;
    if (radius >= 0) {
      const float margin = 1.01f * radius + 1e-4f;
      const float d[3] = {g.pos[0] - c.pos[0], g.pos[1] - c.pos[1], g.pos[2] - c.pos[2]};
      const float x = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
      const float y = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
      const float z = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
      visible = z > near - margin && z < far + margin && outside(x, z, right, 1) < margin &&
                outside(x, z, left, -1) < margin && outside(y, z, top, 1) < margin &&
                outside(y, z, bottom, -1) < margin;
    }
    if (visible) scene->geoms[kept++] = g;
  }
  scene->ngeom = kept;
}

void OffscreenRenderer::ReadBack(mjrContext* context, const mjrRect& rect, cv::Mat* bgr) {
  rgb_.create(rect.height, rect.width, CV_8UC3);
  mjr_readPixels(rgb_.data, nullptr, rect, context);
  // GL rows are bottom-up and RGB
  cv::flip(rgb_, rgb_, 0);
  cv::cvtColor(rgb_, *bgr, cv::COLOR_RGB2BGR);
}

void OffscreenRenderer::RenderEyes(const mjData* data, int left_camera_id, int right_camera_id, cv::Mat* left,
                                   cv::Mat* right) {
  MakeCurrent();
  const int w = settings_.eye_width_px, h = settings_.eye_height_px;
  // one buffer, two viewports: mjr_render clears only its own viewport
  Render(&context_, data, left_camera_id, mjrRect{0, 0, w, h});
  Render(&context_, data, right_camera_id, mjrRect{w, 0, w, h});
  ReadBack(&context_, mjrRect{0, 0, 2 * w, h}, &eyes_);
  *left = eyes_(cv::Rect(0, 0, w, h));
  *right = eyes_(cv::Rect(w, 0, w, h));
}

void OffscreenRenderer::RenderView(const mjData* data, int camera_id, cv::Mat* out) {
  MakeCurrent();
  if (!view_context_made_) {
    // the model's tessellation: the view films the head from close by
    MakeContext(&view_context_, settings_.view_width_px, settings_.view_height_px, 0, 0);
    view_context_made_ = true;
  }
  const mjrRect rect{0, 0, settings_.view_width_px, settings_.view_height_px};
  Render(&view_context_, data, camera_id, rect);
  ReadBack(&view_context_, rect, out);
}

void OffscreenRenderer::UploadTexture(int texture_id) {
  MakeCurrent();
  UploadTexture(context_, texture_id);
  if (view_context_made_) UploadTexture(view_context_, texture_id);
}

void OffscreenRenderer::UploadTexture(const mjrContext& context, int texture_id) {
  if (!OwnMipmaps(texture_id)) {
    mjr_uploadTexture(model_, &context, texture_id);
  } else {
    {
      // MuJoCo's upload sets the texture's parameters, of a 1 x 1 stand-in
      DrawingFieldsChange upload(model_);
      upload.SetTextureSizeOne(texture_id);
      mjr_uploadTexture(model_, &context, texture_id);
    }
    UploadMipmaps(context, texture_id);
  }
  // mjr_uploadTexture sets MuJoCo's filter again
  SetTextureFilter(context, texture_id);
}

}  // namespace mexi
