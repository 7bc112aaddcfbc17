#pragma once
// The MuJoCo world: owns mjModel/mjData and knows where the head's servos, LEDs, cameras and
// the scene's actors live in them. Plain accessors; the loop owner decides when to step.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "common/servo_names.h"
#include "common/servo_types.h"

namespace mexi {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Routes MuJoCo's warnings to the log (and counts them) and its fatal errors to the log
/// before aborting, instead of the default handler that waits for Enter. Idempotent.
void InstallMujocoHandlers();
/// Warnings MuJoCo has raised in this process so far.
int MujocoWarningCount();

/// Loads an MJCF file. @throws InputError with MuJoCo's message (it names the element and line).
MjModelPtr LoadModel(const std::string& path);

// colours of an eyebrow LED block, off and fully on (rgb 0..1); the LED material is emissive
inline constexpr std::array<float, 3> kLedOffRgb = {0.05f, 0.05f, 0.08f};
inline constexpr std::array<float, 3> kLedOnRgb = {0.25f, 0.75f, 1.0f};

class MujocoWorld {
 public:
  /// @throws InputError when the model lacks a servo, LED, camera or site of docs/model.md.
  explicit MujocoWorld(MjModelPtr model);

  mjModel* model() { return model_.get(); }
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  double time_s() const { return data_->time; }
  double timestep_s() const { return model_->opt.timestep; }

  // servos, in SPEC §2 order
  void SetServoTarget(std::size_t servo, double angle_rad);
  double ServoPosition(std::size_t servo) const;
  double ServoVelocity(std::size_t servo) const;
  double ServoTarget(std::size_t servo) const { return data_->ctrl[actuator_id_[servo]]; }
  std::array<double, 2> ServoRange(std::size_t servo) const;

  // eyebrow LEDs: colour follows the level between kLedOffRgb and kLedOnRgb
  void SetLedLevels(const LedLevels& levels);
  const LedLevels& led_levels() const { return led_levels_; }

  // mocap actors by body name; returns -1 when there is none
  int MocapIndex(const std::string& body_name) const;
  void SetMocapPose(int mocap_index, const Eigen::Vector3d& pos_m, double yaw_rad);

  int camera_id(const std::string& name) const;
  int eye_camera_id(int eye) const { return eye_camera_id_[eye]; }
  // the head's reference point: midway between the two eye cameras (world frame)
  Eigen::Vector3d HeadCentre() const;
  Eigen::Vector3d SitePosition(int site_id) const;
  int mic_site_id(int side) const { return mic_site_id_[side]; }

  /// Advances physics by n steps.
  void Step(int n);
  /// Recomputes positions without advancing time (after moving actors before a render).
  void Forward() { mj_forward(model_.get(), data_.get()); }

 private:
  MjModelPtr model_;
  MjDataPtr data_;
  std::array<int, kServoCount> actuator_id_{};
  std::array<int, kServoCount> joint_qpos_{};
  std::array<int, kServoCount> joint_dof_{};
  std::array<int, kLedBlockCount> led_geom_id_{};
  std::array<int, 2> eye_camera_id_{};
  std::array<int, 2> mic_site_id_{};
  LedLevels led_levels_{};
};

}  // namespace mexi
