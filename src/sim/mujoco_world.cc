#include "sim/mujoco_world.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "common/input_error.h"

namespace mexi {

namespace {
std::atomic<int> g_warning_count{0};

void OnMujocoWarning(const char* msg) {
  ++g_warning_count;
  spdlog::warn("MuJoCo: {}", msg);
}
void OnMujocoError(const char* msg) {
  // mju_error must not return; throwing through MuJoCo's C frames is not safe
  spdlog::critical("MuJoCo error: {}", msg);
  spdlog::shutdown();
  std::abort();
}

// MuJoCo's message in one line: its lines (tinyxml's dump, the element) joined by "; "
std::string OneLine(const std::string& text) {
  std::istringstream in(text);
  std::string line, joined;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t'\r");
    const auto last = line.find_last_not_of(" \t'\r");
    if (first == std::string::npos) continue;
    joined += (joined.empty() ? "" : "; ") + line.substr(first, last - first + 1);
  }
  return joined;
}

// the file the scene includes (the head model, scene_builder.cc), resolved from the scene's folder
std::string IncludedFile(const std::string& scene_path) {
  std::string xml;
  try {
    xml = ReadInputFile(scene_path);
  } catch (const InputError&) {
    return "";
  }
  std::smatch m;
  if (!std::regex_search(xml, m, std::regex("<include file=\"([^\"]+)\""))) return "";
  const std::filesystem::path file = std::filesystem::path(scene_path).parent_path() / m[1].str();
  return std::filesystem::absolute(file).lexically_normal().string();
}

// an error inside the included model (an include error, or an element at line 0: copied from
// it) names that file, and tinyxml's line in it; any other names the scene
InputError ModelError(const std::string& path, const std::string& error) {
  const std::string included = IncludedFile(path);
  const bool in_include =
      error.find("Include error") != std::string::npos || error.find(", line 0") != std::string::npos;
  if (included.empty() || !in_include) return InputError(path, 0, "MuJoCo cannot load the model: " + OneLine(error));
  std::smatch m;
  if (std::regex_search(error, m,
                        std::regex("Error=(\\w+) ErrorID=\\d+ \\(0x[0-9a-f]+\\) Line number=(\\d+):? ?([^\\n]*)"))) {
    const std::string detail = m[3].str().empty() ? "" : " (" + m[3].str() + ")";
    return InputError(included, std::stoi(m[2].str()), "MuJoCo cannot parse the model: " + m[1].str() + detail);
  }
  return InputError(included, 0, "MuJoCo cannot load the model: " + OneLine(error));
}

int RequireId(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw InputError("model", 0, fmt::format("the model has no {} named '{}' (see docs/model.md)", what, name));
  return id;
}
}  // namespace

void InstallMujocoHandlers() {
  mju_user_warning = OnMujocoWarning;
  mju_user_error = OnMujocoError;
}

int MujocoWarningCount() { return g_warning_count.load(); }

MjModelPtr LoadModel(const std::string& path) {
  InstallMujocoHandlers();
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) throw ModelError(path, error);
  if (error[0] != '\0') spdlog::warn("{}: {}", path, error);
  return MjModelPtr(m);
}

MujocoWorld::MujocoWorld(MjModelPtr model) : model_(std::move(model)) {
  const mjModel* m = model_.get();
  for (std::size_t s = 0; s < kServoCount; ++s) {
    const std::string name(kServoNames[s]);
    actuator_id_[s] = RequireId(m, mjOBJ_ACTUATOR, name, "actuator");
    const int joint = RequireId(m, mjOBJ_JOINT, name, "joint");
    if (m->jnt_type[joint] != mjJNT_HINGE)
      throw InputError("model", 0, fmt::format("joint '{}' must be a hinge", name));
    joint_qpos_[s] = m->jnt_qposadr[joint];
    joint_dof_[s] = m->jnt_dofadr[joint];
  }
  for (std::size_t i = 0; i < kLedBlockCount; ++i) {
    const bool left = i < kBrowBlocks;
    const std::string name = fmt::format("brow_{}_{}", left ? "left" : "right", i % kBrowBlocks);
    led_geom_id_[i] = RequireId(m, mjOBJ_GEOM, name, "LED geom");
  }
  eye_camera_id_ = {RequireId(m, mjOBJ_CAMERA, "eye_left", "camera"),
                    RequireId(m, mjOBJ_CAMERA, "eye_right", "camera")};
  mic_site_id_ = {RequireId(m, mjOBJ_SITE, "mic_left", "site"), RequireId(m, mjOBJ_SITE, "mic_right", "site")};
  RequireId(m, mjOBJ_SITE, "speaker", "site");
  data_ = MjDataPtr(mj_makeData(model_.get()));
  SetLedLevels(LedLevels{});
  mj_forward(model_.get(), data_.get());
}

void MujocoWorld::SetServoTarget(std::size_t servo, double angle_rad) {
  const int a = actuator_id_[servo];
  const double lo = model_->actuator_ctrlrange[2 * a], hi = model_->actuator_ctrlrange[2 * a + 1];
  data_->ctrl[a] = std::clamp(angle_rad, lo, hi);
}

double MujocoWorld::ServoPosition(std::size_t servo) const { return data_->qpos[joint_qpos_[servo]]; }
double MujocoWorld::ServoVelocity(std::size_t servo) const { return data_->qvel[joint_dof_[servo]]; }

std::array<double, 2> MujocoWorld::ServoRange(std::size_t servo) const {
  const int a = actuator_id_[servo];
  return {model_->actuator_ctrlrange[2 * a], model_->actuator_ctrlrange[2 * a + 1]};
}

void MujocoWorld::SetLedLevels(const LedLevels& levels) {
  led_levels_ = levels;
  for (std::size_t i = 0; i < kLedBlockCount; ++i) {
    const float u = levels[i] / 255.0f;
    float* rgba = model_->geom_rgba + 4 * led_geom_id_[i];
    for (int c = 0; c < 3; ++c) rgba[c] = kLedOffRgb[c] + u * (kLedOnRgb[c] - kLedOffRgb[c]);
    rgba[3] = 1.0f;
  }
}

int MujocoWorld::MocapIndex(const std::string& body_name) const {
  const int body = mj_name2id(model_.get(), mjOBJ_BODY, body_name.c_str());
  return body < 0 ? -1 : model_->body_mocapid[body];
}

void MujocoWorld::SetMocapPose(int mocap_index, const Eigen::Vector3d& pos_m, double yaw_rad) {
  double* p = data_->mocap_pos + 3 * mocap_index;
  double* q = data_->mocap_quat + 4 * mocap_index;
  p[0] = pos_m.x();
  p[1] = pos_m.y();
  p[2] = pos_m.z();
  q[0] = std::cos(0.5 * yaw_rad);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(0.5 * yaw_rad);
}

int MujocoWorld::camera_id(const std::string& name) const {
  return mj_name2id(model_.get(), mjOBJ_CAMERA, name.c_str());
}

Eigen::Vector3d MujocoWorld::HeadCentre() const {
  const double* l = data_->cam_xpos + 3 * eye_camera_id_[0];
  const double* r = data_->cam_xpos + 3 * eye_camera_id_[1];
  return 0.5 * (Eigen::Vector3d(l[0], l[1], l[2]) + Eigen::Vector3d(r[0], r[1], r[2]));
}

Eigen::Vector3d MujocoWorld::SitePosition(int site_id) const {
  const double* p = data_->site_xpos + 3 * site_id;
  return {p[0], p[1], p[2]};
}

void MujocoWorld::Step(int n) {
  for (int i = 0; i < n; ++i) mj_step(model_.get(), data_.get());
}

}  // namespace mexi
