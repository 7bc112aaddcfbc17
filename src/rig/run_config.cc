#include "rig/run_config.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "common/yaml_keys.h"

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

void ReadGl(const y::Slot& s, RunConfig* c) {
  const std::string platform = y::String(s.file, s.value, s.what);
  if (platform != "osmesa" && platform != "egl") y::Fail(s.file, s.value, "gl must be 'osmesa' or 'egl'");
  c->gl = platform == "egl" ? GlPlatform::kEgl : GlPlatform::kOsMesa;
}

// the eyes' tessellation of round geoms; 0 keeps the model's
y::Key<RenderSettings> Tessellation(std::string_view key, int RenderSettings::*member, int least) {
  return y::Optional<RenderSettings>(key, [member, least](const y::Slot& s, RenderSettings* r) {
    r->*member = static_cast<int>(y::Integer(s.file, s.value, s.what, 0, 256));
    if (r->*member != 0 && r->*member < least) {
      y::Fail(s.file, s.value, std::string(s.key) + ": 0 (the model's) or at least " + std::to_string(least));
    }
  });
}

void ReadRender(const y::Slot& s, RenderSettings* r) {
  const y::Key<RenderSettings> keys[] = {
      y::Optional("eye_width_px", &RenderSettings::eye_width_px, 16, 4096),
      y::Optional("eye_height_px", &RenderSettings::eye_height_px, 16, 4096),
      y::Optional("view_width_px", &RenderSettings::view_width_px, 16, 4096),
      y::Optional("view_height_px", &RenderSettings::view_height_px, 16, 4096),
      y::Optional("shadows", &RenderSettings::shadows),
      y::Optional("reflections", &RenderSettings::reflections),
      y::Optional("multisamples", &RenderSettings::multisamples, 0, 16),
      y::Optional("frustum_culling", &RenderSettings::frustum_culling),
      y::Optional("plane_grid_m", &RenderSettings::plane_grid_m, 0.0, 100.0),
      y::Optional("plane_textures_trilinear", &RenderSettings::plane_textures_trilinear),
      Tessellation("eye_geom_slices", &RenderSettings::eye_geom_slices, 3),
      Tessellation("eye_geom_stacks", &RenderSettings::eye_geom_stacks, 2)};
  y::Read({s.file, s.value, "render"}, keys, r);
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
  const y::Key<RunConfig> keys[] = {
      y::Optional("tick_rate_hz", &RunConfig::tick_rate_hz, 1, 1000),
      y::Optional("pwm_frame_s", &RunConfig::pwm_frame_s, 0.002, 0.1),
      // after its siblings, as its faults were reported
      y::Last(y::Optional<RunConfig>("render", [](const y::Slot& s, RunConfig* c) { ReadRender(s, &c->render); })),
      y::Optional("video_camera", &RunConfig::video_camera), y::Optional("servo_config", &RunConfig::servo_config),
      y::Optional("perception_config", &RunConfig::perception_config),
      y::Optional("behavior_config", &RunConfig::behavior_config),
      y::Optional("emotion_config", &RunConfig::emotion_config),
      y::Optional("speech_config", &RunConfig::speech_config), y::Optional("speech", &RunConfig::speech),
      y::Optional("parallel_eyes", &RunConfig::parallel_eyes), y::Optional<RunConfig>("gl", ReadGl)};
  RunConfig c;
  y::Read({path, root, "run config"}, keys, &c);
  MakeAbsolute(&c);
  // the PWM frames must tile a tick, so that every tick sees the same number of them
  const double frames = 1.0 / (c.tick_rate_hz * c.pwm_frame_s);
  if (std::abs(frames - std::round(frames)) > 1e-9 || frames < 1) {
    throw InputError(path, 0, "tick_rate_hz and pwm_frame_s: a tick must hold a whole number of PWM frames");
  }
  return c;
}

}  // namespace mexi
