#include "rig/run_config.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <tuple>
#include <utility>

#include "common/yaml_fields.h"

namespace mexi {

namespace y = mexi::yaml;

namespace {
std::string UnderRoot(const std::string& p) {
  return std::filesystem::path(p).is_absolute() ? p : (std::filesystem::path(ProjectRoot()) / p).string();
}
void MakeAbsolute(RunConfig* c) {
  for (std::string* p :
       {&c->servo_config, &c->perception_config, &c->behavior_config, &c->emotion_config, &c->speech_config}) {
    *p = UnderRoot(*p);
  }
}
}  // namespace

std::string ProjectRoot() {
  if (const char* root = std::getenv("MEXI_ROOT"); root != nullptr && *root != '\0') return root;
  return MEXI_SOURCE_DIR;
}

RunConfig DefaultRunConfig() {
  RunConfig c;
  MakeAbsolute(&c);
  return c;
}

RunConfig LoadRunConfig(const std::string& path) {
  const YAML::Node root = y::LoadFile(path);
  y::CheckKeys(path, root, "run config",
               {"tick_rate_hz", "pwm_frame_s", "render", "video_camera", "servo_config", "perception_config",
                "behavior_config", "emotion_config", "speech_config", "speech", "parallel_eyes", "gl"});
  RunConfig c;
  for (auto [key, value] : {std::pair{"servo_config", &c.servo_config},
                            {"perception_config", &c.perception_config},
                            {"behavior_config", &c.behavior_config},
                            {"emotion_config", &c.emotion_config},
                            {"speech_config", &c.speech_config}}) {
    y::Get(path, root, key, value);
  }
  y::Get(path, root, "speech", &c.speech);
  y::Get(path, root, "parallel_eyes", &c.parallel_eyes);
  if (const YAML::Node gl = y::Field(root, "gl"); gl.IsDefined()) {
    std::string platform;
    y::Get(path, root, "gl", &platform);
    if (platform != "osmesa" && platform != "egl")
      throw InputError(path, y::LineOf(gl), "gl must be 'osmesa' or 'egl'");
    c.gl = platform == "egl" ? GlPlatform::kEgl : GlPlatform::kOsMesa;
  }
  MakeAbsolute(&c);
  y::Get(path, root, "tick_rate_hz", &c.tick_rate_hz, 1, 1000);
  y::Get(path, root, "pwm_frame_s", &c.pwm_frame_s, 0.002, 0.1);
  y::Get(path, root, "video_camera", &c.video_camera);
  if (auto r = y::Field(root, "render"); r.IsDefined()) {
    y::CheckKeys(
        path, r, "render",
        {"eye_width_px", "eye_height_px", "view_width_px", "view_height_px", "shadows", "reflections", "multisamples",
         "frustum_culling", "plane_grid_m", "plane_textures_trilinear", "eye_geom_slices", "eye_geom_stacks"});
    auto& s = c.render;
    for (auto [key, value] : {std::pair{"eye_width_px", &s.eye_width_px},
                              {"eye_height_px", &s.eye_height_px},
                              {"view_width_px", &s.view_width_px},
                              {"view_height_px", &s.view_height_px}}) {
      y::Get(path, r, key, value, 16, 4096);
    }
    y::Get(path, r, "shadows", &s.shadows);
    y::Get(path, r, "reflections", &s.reflections);
    y::Get(path, r, "multisamples", &s.multisamples, 0, 16);
    y::Get(path, r, "frustum_culling", &s.frustum_culling);
    y::Get(path, r, "plane_grid_m", &s.plane_grid_m, 0.0, 100.0);
    y::Get(path, r, "plane_textures_trilinear", &s.plane_textures_trilinear);
    // the eyes' tessellation of round geoms; 0 keeps the model's
    for (auto [key, value, least] :
         {std::tuple{"eye_geom_slices", &s.eye_geom_slices, 3}, {"eye_geom_stacks", &s.eye_geom_stacks, 2}}) {
      if (y::Get(path, r, key, value, 0, 256) && *value != 0 && *value < least) {
        throw InputError(path, y::LineOf(y::Field(r, key)),
                         std::string(key) + ": 0 (the model's) or at least " + std::to_string(least));
      }
    }
  }
  // the PWM frames must tile a tick, so that every tick sees the same number of them
  const double frames = 1.0 / (c.tick_rate_hz * c.pwm_frame_s);
  if (std::abs(frames - std::round(frames)) > 1e-9 || frames < 1) {
    throw InputError(path, 0, "tick_rate_hz and pwm_frame_s: a tick must hold a whole number of PWM frames");
  }
  return c;
}

}  // namespace mexi
