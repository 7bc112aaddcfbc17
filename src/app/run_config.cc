#include "app/run_config.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "common/yaml_fields.h"

namespace mexi {

namespace y = mexi::yaml;

namespace {
std::string UnderRoot(const std::string& p) {
  return std::filesystem::path(p).is_absolute() ? p : (std::filesystem::path(ProjectRoot()) / p).string();
}
void MakeAbsolute(RunConfig* c) {
  for (std::string* p : {&c->servo_config, &c->perception_config, &c->behavior_config, &c->emotion_config,
                         &c->speech_config}) {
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
  y::CheckKeys(path, root, "run config", {"tick_rate_hz", "pwm_frame_s", "render", "video_camera", "servo_config",
                                          "perception_config", "behavior_config", "emotion_config",
                                          "speech_config", "speech"});
  RunConfig c;
  const auto file = [&](const char* key, std::string* v) {
    if (auto n = y::Field(root, key); n.IsDefined()) *v = y::String(path, n, key);
  };
  file("servo_config", &c.servo_config);
  file("perception_config", &c.perception_config);
  file("behavior_config", &c.behavior_config);
  file("emotion_config", &c.emotion_config);
  file("speech_config", &c.speech_config);
  if (auto n = y::Field(root, "speech"); n.IsDefined()) c.speech = y::Bool(path, n, "speech");
  MakeAbsolute(&c);
  if (auto n = y::Field(root, "tick_rate_hz"); n.IsDefined()) c.tick_rate_hz = y::NumberIn(path, n, "tick_rate_hz", 1, 1000);
  if (auto n = y::Field(root, "pwm_frame_s"); n.IsDefined()) c.pwm_frame_s = y::NumberIn(path, n, "pwm_frame_s", 0.002, 0.1);
  if (auto n = y::Field(root, "video_camera"); n.IsDefined()) c.video_camera = y::String(path, n, "video_camera");
  if (auto r = y::Field(root, "render"); r.IsDefined()) {
    y::CheckKeys(path, r, "render", {"eye_width_px", "eye_height_px", "view_width_px", "view_height_px", "shadows",
                                     "reflections", "multisamples"});
    auto& s = c.render;
    const auto size = [&](const char* key, int* v) {
      if (auto n = y::Field(r, key); n.IsDefined()) *v = static_cast<int>(y::Integer(path, n, key, 16, 4096));
    };
    size("eye_width_px", &s.eye_width_px);
    size("eye_height_px", &s.eye_height_px);
    size("view_width_px", &s.view_width_px);
    size("view_height_px", &s.view_height_px);
    if (auto n = y::Field(r, "shadows"); n.IsDefined()) s.shadows = y::Bool(path, n, "shadows");
    if (auto n = y::Field(r, "reflections"); n.IsDefined()) s.reflections = y::Bool(path, n, "reflections");
    if (auto n = y::Field(r, "multisamples"); n.IsDefined()) s.multisamples = static_cast<int>(y::Integer(path, n, "multisamples", 0, 16));
  }
  // the PWM frames must tile a tick, so that every tick sees the same number of them
  const double frames = 1.0 / (c.tick_rate_hz * c.pwm_frame_s);
  if (std::abs(frames - std::round(frames)) > 1e-9 || frames < 1) {
    throw InputError(path, 0, "tick_rate_hz and pwm_frame_s: a tick must hold a whole number of PWM frames");
  }
  return c;
}

}  // namespace mexi
